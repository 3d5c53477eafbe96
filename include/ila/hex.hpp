// 3-D ILA: all-hex meshing of the volume bounded by a closed all-quad surface (paper sections
// 3.1-3.5, 3-D). Prismatic surfaces are finished by a directional sweep (the creation priority
// "as water fills a vase", section 3.5 (2)) and two-shell surfaces (a cavity whose surface has
// the quad topology of the outer one) by layers between the shells; one-shell surfaces no sweep
// fits by the general front: inward ILA layers (boundary-inward priority) closed by a mapped
// core once the front is a logical cube, or the element-by-element front (docs/algorithm.md).
// The input quads are kept unchanged as the boundary faces of the hex mesh, unless the caller
// allows the boundary-changing last resort (HexOptions::allow_boundary_change).
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "ila/fields.hpp"
#include "ila/io.hpp"
#include "ila/mesh.hpp"
#include "ila/quad.hpp"

namespace ila {

/// One hex made, as reported to a trace callback (`--trace`).
struct HexTraceStep {
  std::size_t step = 0;  ///< running hex number
  Index face = kNone;    ///< front face (index into the input quads) the hex was built on
  int layer = 0;         ///< sweep layer of the hex (0 = on the source cap / inner shell)
  std::string pattern;   ///< 3-D pattern name (docs/algorithm.md): "0", "1", "2", "2a", ... "7"
  int front_faces = 0;   ///< faces of the hex that were on the front when it was made
  int new_nodes = 0;     ///< nodes of the hex that were not on the front before it
  Hex hex{};             ///< the hex (node ids of the output mesh)
  std::size_t front_size = 0;  ///< front faces after the step
};

/// Parameters of a 3-D run (no global state: everything the mesher reads is here).
struct HexOptions {
  int neighbourhood = 2;  ///< rings of front faces collected around a face (section 3.2)
  int threads = 0;        ///< worker threads (0 = all); the output does not depend on it
  /// Last resort (`--allow-boundary-change`, paper section 4): a body no strategy can mesh
  /// keeping its quads is tetrahedralised and its tets split into hexes, each of its quads
  /// becoming six on the same surface (HexStats::changed_quads says how many were replaced).
  bool allow_boundary_change = false;
  int smooth_iterations = 0;  ///< quality-guarded smoothing passes over the new nodes (0 = off)
  int inward_layers = 2;      ///< general front: inward ILA layers tried before the mapped core
  bool relax_general = true;  ///< general front: relax + min-SJ ascent of its new nodes
  /// Tag of the input quads known to be a sweep's source cap (CAD input; 0 = none): their flat
  /// patch is tried first as the source of a prismatic sweep, before the largest patches (the
  /// side walls of a revolved star-shaped profile are many larger flat patches).
  int source_tag = 0;
  /// Debug: replay the finished mesh hex by hex against the front (front3d/overlap.hpp: every
  /// hex touches the front only where it shares nodes, no front node inside it); a conflict is
  /// a MeshingError. Slow (about the cost of the meshing itself on sweeps).
  bool validate = false;
  std::function<void(const HexTraceStep&)> trace;  ///< called after every hex when set
  std::function<void(double fraction)> progress;   ///< called now and then with hexes done
  std::function<void(const std::string&)> warn;    ///< one-line warnings (an inward surface)
  /// Called before a MeshingError is thrown with the hexes made so far (volume mesh) and the
  /// front (quad surface, faces tagged by category of their smallest dihedral angle).
  std::function<void(const Mesh& partial, const Mesh& front)> on_failure;
};

/// What happened during a run.
struct HexStats {
  std::string strategy;                  ///< e.g. "directional sweep along +z, 12 layers"
  int layers = 0;                        ///< hex layers made
  std::size_t source_faces = 0;          ///< faces of the source cap / inner shell
  std::size_t flipped_faces = 0;         ///< input quads re-oriented to face outwards
  std::array<std::size_t, 9> pattern{};  ///< hexes per pattern 0,1,2,2a,3,4,5,6,7 (that order)
  std::size_t smoothed_nodes = 0;        ///< node moves accepted by smoothing
  std::size_t changed_quads = 0;  ///< input quads the last resort replaced (0: the input kept)
};

/// Result of a run: the volume mesh (hexes tagged 1, boundary quads = the input quads with their
/// tags, or tag 1 when the input had none; a quad the last resort replaced gives its six quads
/// its tag) and statistics.
struct HexResult {
  Mesh mesh;       ///< the all-hex mesh (MeshKind::Volume)
  HexStats stats;  ///< what was done
};

/// Names of the nine patterns in HexStats::pattern order.
inline constexpr const char* kHexPatternNames[9] = {"0", "1", "2", "2a", "3", "4", "5", "6", "7"};

/// Check that `surface` can bound a hex mesh: closed, edge- and vertex-manifold, orientable, no
/// degenerate quad, an even number of quads, not self-intersecting. Quads whose orientation
/// disagrees with their sheet's (patches meshed one by one, as Gmsh writes them) and shells
/// facing inwards are flipped in place, and warn() says so. Throws InputError with
/// a one-line reason (no file name: the caller adds it). Returns the number of flipped quads.
std::size_t prepare_hex_surface(Mesh& surface, const std::function<void(const std::string&)>& warn);

/// Mesh the volume bounded by `surface` with hexes. `fields` gives the target size (layers of
/// the two-shell sweep, heights of the general front's layers) and aspect (height/width of the
/// general front's first layer). Throws InputError for an invalid surface and MeshingError (with
/// the reason) when no implemented strategy applies or the result would be invalid.
HexResult mesh_hex(const Mesh& surface, const Fields& fields, const HexOptions& options);

/// Quality-guarded Laplacian smoothing of the nodes >= first_free of a hex mesh: a move to the
/// mean of the edge neighbours is kept only when the worst scaled Jacobian of the node's hexes
/// does not drop. Returns the number of accepted moves.
std::size_t smooth_hexes(Mesh& mesh, Index first_free, int iterations);

/// A closed quad surface made from a planar quad mesh: bottom cap = the mesh at z = 0 (tag 1),
/// top cap = a copy at z = height (tag 2), sides = boundary edges x `layers` (tag 3). Throws
/// InputError for a mesh that is not planar with quads, height <= 0 or layers < 1.
Mesh extrude_surface(const Mesh& planar, double height, int layers);

/// The closed quad surface of a CAD sweep (read_swept_solid) from a 2-D quad mesh of its source
/// cap in the cap's plane coordinates: the mesh at levels[0] = 0 is the source cap (its CAD
/// tag), at levels.back() = 1 the target cap, and each boundary segment swept through the
/// levels (fractions of the sweep, swept_point) is tagged with the side face of its curve. Node
/// positions are exact on the sides (translated or rotated). Throws InputError for levels that
/// do not run 0 -> 1.
Mesh swept_surface(const Mesh& planar, const SweptSolid& prism, const std::vector<double>& levels);

/// Levels of a sweep (0 < ... < 1): as many layers as the size integral along the path of the
/// cap's centre says (at least 1; a revolution at least one per 15 degrees), spaced by equal
/// integrals, so that a size field graded along the sweep grades the layers. `size` empty or
/// invalid: default_size everywhere.
std::vector<double> sweep_levels(const SweptSolid& prism, const std::function<double(Vec3)>& size,
                                 double default_size);

/// What cad_quad_surface did with the planar faces.
struct CadRemesh {
  std::size_t ila_faces = 0;     ///< planar faces whose quads are now ours (ILA or mapped)
  std::size_t mapped_faces = 0;  ///< of those, faces of four matching sides mapped (TFI)
  std::size_t kept_faces = 0;    ///< planar faces that kept Gmsh's quads (ILA failed, or parity)
  std::size_t curved_faces = 0;  ///< faces that are not planar (Gmsh's quads)
  /// Spherical shells whose quads are the projection of the solid's other shell (an O-grid).
  std::size_t projected_spheres = 0;
  /// Faces meshed on the solid's one grid (a polycube: every face planar and axis-aligned).
  std::size_t grid_faces = 0;
  std::array<std::size_t, 3> grid{};  ///< that grid's cells per axis (0: none)
};
/// The closed quad surface of a CAD solid that is no sweep (read_cad_surface): Gmsh's quads on
/// the curved faces and, on every planar face, a mesh of the same boundary (nodes kept): mapped
/// (transfinite interpolation, structured) when the face has four sides with opposite sides of
/// equal counts, else 2-D ILA under `fields(face)`. A face whose ILA mesh fails or does not keep
/// its boundary keeps Gmsh's quads, as does one face whose change would make the total odd. The
/// surface is made coherent and outward (prepare_hex_surface, silently). A spherical shell
/// (CadSurface::spheres) of a solid of two shells gets the central projection of the other
/// shell's quads onto it, when that shell is star-shaped about its centre. A polycube (every
/// face planar, along three orthogonal axes) has all its faces meshed on one grid instead, the
/// planes through its vertices cut at the step of Gmsh's 1-D mesh. Deterministic.
Mesh cad_quad_surface(const CadSurface& cad,
                      const std::function<Fields(const CadPlanarFace&)>& fields,
                      const QuadOptions& options, CadRemesh* stats = nullptr);
/// The volumes of a CAD file of several polycubes (CadSurface::volumes; every face planar and
/// along three orthogonal axes): every face meshed on the model's one grid, one closed surface
/// per volume in their order, coherent and outward, an interface in both. Empty when the model
/// is no polycube or its faces do not close on the grid. Deterministic.
std::vector<Mesh> cad_polycube_volumes(const CadSurface& cad, CadRemesh* stats);

/// One core of a solid of revolution: the part of it about a segment of the axis within radius
/// r0, a stack of disks (a prismatic body), in the profile's meridian half-plane (x = radius).
struct AxisCore {
  double r0 = 0;                 ///< radius of the cut
  int layers = 0;                ///< segments of its cut: the core's layers
  std::vector<double> heights;   ///< the cut's nodes as fractions from its lower end (0) to its
                                 ///< upper end (1), layers + 1 of them
  std::vector<Vec2> bottom;      ///< lower boundary from the axis to the cut (x increasing)
  std::vector<Vec2> top;         ///< upper boundary, likewise
  std::vector<int> bottom_tags;  ///< curve tag of each segment of `bottom`
  std::vector<int> top_tags;     ///< curve tag of each segment of `top`
};
/// A solid of revolution (SweptSolid::axis_curve != 0) cut at radius r0 about its axis into a
/// core about each segment where the profile runs along the axis (one for a shaft or a sphere,
/// two for a closed vessel) and the ring around them (the rest of the profile turned a full
/// turn), so that no hex has an edge on the axis (core/axis_core.cpp).
struct AxisCut {
  Domain2D outer;               ///< the ring's profile (x >= r0), its cut segments tagged cut_tag
  double r0 = 0;                ///< radius of the cut
  int cut_tag = -1;             ///< curve tag of the cut's segments (no CAD curve, so no face)
  std::vector<AxisCore> cores;  ///< one per segment of the profile on the axis, in loop order
};
/// Largest core radius the profile allows: below it the profile is, about each of its segments on
/// the axis, one band between a lower and an upper boundary that are functions of the radius (a
/// shaft's first step, a sphere's equator, the nearest hole). Throws MeshingError when the
/// profile does not run along the axis, or touches it at a point.
double axis_core_limit(const Domain2D& profile);
/// Cut the profile at radius r0 (0 < r0 < axis_core_limit), each core's cut in segments of about
/// h, or of `size` (plane coordinates) along it when given (spaced by equal integrals of
/// 1 / size); the last one more or less so that the ring's profile stays even.
AxisCut cut_about_axis(const Domain2D& profile, double r0, double h,
                       const std::function<double(Vec2)>& size = {});
/// The core's disk: radius r0 about the origin, one rim point per level (at angle solid.angle
/// levels[j]; a full turn's last level is its first); for a partial turn a sector, its two radii
/// in segments of about h. The number of slices (levels.size() - 1) must be even.
Domain2D axis_core_disk(const SweptSolid& solid, double r0, const std::vector<double>& levels,
                        double h);
/// A core's hex mesh from a quad mesh of its disk: the disk swept along the axis through its
/// cut's layers, each level between the lower and upper boundaries in the ratio of the cut's
/// node (straight columns; nodes turned as swept_surface turns the ring's, so the rims meet
/// node for node). Its boundary quads: the disk on the lower and upper boundaries (tagged with
/// their CAD faces) and the cylinder (tag 0: shared with the ring, inside the solid), outward.
/// The core is built, not searched for: a sweep's column walk would run on over a steep cap.
Mesh axis_core_mesh(const Mesh& disk, const AxisCore& core, const SweptSolid& solid,
                    const std::vector<double>& levels);

/// The parts of a solid of revolution made ready for mesh_hex: cut, meshed in 2-D, levels.
struct AxisSweep {
  AxisCut cut;                 ///< the profile cut at the core's radius
  std::vector<double> levels;  ///< the full turn's levels (an even number of slices)
  Mesh ring_profile;           ///< 2-D ILA mesh of cut.outer
  Mesh disk;                   ///< 2-D ILA mesh of the core's disk (axis_core_disk)
};
/// Cut a solid of revolution (SweptSolid::axis_curve != 0) and mesh its parts in 2-D: slices as
/// sweep_levels gives them for `size` (made even), the core's radius so that its rim segments
/// are about the profile's mean segment h (r0 = slices h / 2 pi) but at most 0.6 of
/// axis_core_limit, the cut in segments of about h. fields(domain, is_disk) gives the fields of
/// each 2-D mesh. The cores are then axis_core_mesh(disk, cut.cores[i], ...), the ring's surface
/// swept_surface(ring_profile, ...). Throws MeshingError (why the profile cannot be cut, or a 2-D
/// failure).
AxisSweep axis_sweep_surfaces(const SweptSolid& solid, const std::function<double(Vec3)>& size,
                              const std::function<Fields(const Domain2D&, bool)>& fields,
                              const QuadOptions& options);

/// A closed quad surface made by revolving a planar quad mesh (in the x-y plane) about the line
/// x = axis_x: the 2-D point (x, y) at angle t goes to ((x - axis_x) cos t, (x - axis_x) sin t,
/// y), i.e. the axis becomes the z axis. The boundary edges are swept through `angle_deg` in
/// `slices` slices (tag 3). angle_deg = 360 closes the ring: no caps, a torus-like surface
/// (genus 1 per boundary loop); below 360 the mesh itself is the start cap at t = 0 (tag 1) and
/// the end cap at t = angle_deg (tag 2). Throws InputError for a mesh that is not planar with
/// quads, a node on or across the axis, an angle outside (0, 360] or slices < 1 (< 3 for 360).
Mesh revolve_surface(const Mesh& planar, double axis_x, double angle_deg, int slices);

}  // namespace ila
