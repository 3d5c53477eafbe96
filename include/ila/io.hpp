// Reading and writing meshes and geometry. Every reader throws InputError("FILE: problem") on bad
// input; every writer writes a temporary file beside the target and renames it (no partial files).
#pragma once
#include <functional>
#include <map>
#include <string>
#include <string_view>

#include "ila/domain.hpp"
#include "ila/mesh.hpp"

namespace ila {

/// Read a mesh by extension: .msh (2.2 / 4.1, ASCII or binary), .vtu (ASCII, base64, appended,
/// zlib), .vtk (ASCII or binary), .obj, .off. Planar quad meshes, quad surfaces and hex meshes are
/// told apart by their elements and z. Tags are physical groups (MSH), the cell field "tag"
/// (VTK/VTU; meshio's "gmsh:physical" too) or OBJ groups "g tag_N"; names come from MSH only.
Mesh read_mesh(const std::string& path);
/// Write a mesh by extension: .msh (4.1; "name.msh22" or option below for 2.2), .vtu, .vtk,
/// .obj, .off (quad surfaces and planar meshes), .inp (Abaqus). Orientation is made consistent.
void write_mesh(const Mesh& mesh, const std::string& path);

/// Choices a writer cannot take from the extension alone.
struct WriteOptions {
  int msh_version = 41;  ///< Gmsh format of .msh output: 41 (4.1) or 22 (2.2); .msh22 forces 22
};
/// write_mesh with explicit options (throws InputError on an unsupported msh_version).
void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options);

/// Size function for boundary discretisation; empty = use the sizes written in the geometry.
using SizeFunction = std::function<double(Vec2)>;
/// Read a planar geometry (.geo, .step/.stp, .iges/.igs, .brep, .json polygon) and discretise its
/// boundary with `size` (or the file's own sizes), making the total segment count even and
/// remembering the curve of each segment.
Domain2D read_geometry_2d(const std::string& path, const SizeFunction& size);

/// Physical groups of a geometry file: (dimension, geometric entity tag) -> the tag of the
/// physical group its elements are written in (Gmsh's physical tag; for a JSON polygon the
/// smallest tag of the edges that share a name). Several entities may share one group.
using PhysicalGroups = std::map<std::pair<int, int>, int>;

/// Retag a mesh made from a geometry file by the file's physical groups, as Gmsh writes them: in
/// each dimension that has groups (segments 1, quads 2, hexes 3), an element of entity t gets the
/// tag of t's group, or 0 when t is in none, and names keyed by (dimension, t) move to the group's
/// tag; dimensions without groups keep their entity tags. So `Physical Surface("wall") = {2, 3}`
/// is one group "wall" in the output, not two groups of one name.
void apply_physical_groups(Mesh& m, const PhysicalGroups& groups);

/// A planar geometry of one or more faces that share curves (Gmsh surfaces, e.g. made by
/// BooleanFragments, or a CAD face split in parts): one domain per face, each with an even
/// number of segments; a curve that bounds two faces is discretised once, so both faces see the
/// same points (in opposite directions) and their meshes join conformingly.
struct PlanarFaces {
  std::vector<Domain2D> faces;            ///< one per face, in ascending tag order
  std::vector<int> tags;                  ///< each face's geometric tag
  std::map<int, std::string> face_names;  ///< face tag -> physical name (may be empty)
  PhysicalGroups groups;                  ///< the file's groups of curves (1) and faces (2)
};
/// read_geometry_2d for any number of faces (a .json polygon is one face, tag 1). Where a face
/// would be odd, a curve is split once more: one the face alone bounds if it has one, else one
/// shared with a face nearer the outside, which then takes the change on.
PlanarFaces read_planar_faces(const std::string& path, const SizeFunction& size);

/// Size function in space for discretising the faces of a solid; empty = the file's own sizes.
using SizeFunction3 = std::function<double(Vec3)>;

/// A CAD solid swept from one planar face, read for `ila hex`: an extrusion (a translation:
/// cylinders, prisms, extruded profiles), a revolution by less than a full turn (a rotation
/// about an axis: elbows, sectors of rings), or by a full turn (rings: flanges, grooved tubes,
/// tori; the profile then is no face of the solid). The source cap is discretised in its plane's
/// frame: the 2-D point (x, y) is origin + x e1 + y e2 in space, e1 x e2 is the cap's normal
/// pointing into the solid, and the target cap is the source cap moved by the sweep
/// (swept_point at 1).
struct SweptSolid {
  Domain2D cap;             ///< the source cap's boundary, discretised (even), in plane coordinates
  Vec3 origin;              ///< plane frame origin (the point of the cap's plane nearest to 0)
  Vec3 e1;                  ///< first unit axis of the plane frame
  Vec3 e2;                  ///< second unit axis (e1 x e2 = the normal into the solid)
  bool revolution = false;  ///< false: translation by `sweep`; true: rotation about the axis
  Vec3 sweep;               ///< extrusions: translation taking the source cap onto the target
  Vec3 axis_point;          ///< revolutions: a point of the axis
  Vec3 axis;                ///< revolutions: unit direction of the axis (right-handed rotation)
  double angle = 0;         ///< revolutions: angle in radians from source to target (0 < angle
                            ///< < 2 pi; exactly 2 pi for a full turn, whose `cap` is the profile
                            ///< in its meridian half-plane and which has no cap faces)
  Vec3 cap_center;          ///< centre of the source cap's bounding box (layers are sized on
                            ///< its path through the sweep)
  int volume_tag = 0;       ///< CAD tag of the solid
  int source_tag = 0;       ///< CAD surface tag of the source cap (0: a full turn, no caps)
  int target_tag = 0;       ///< CAD surface tag of the target cap
  std::map<int, int> side_of_curve;  ///< source cap curve tag -> CAD tag of the side face swept
                                     ///< from it
  std::map<std::pair<int, int>, std::string> names;  ///< (2, surface) / (3, volume) -> physical
                                                     ///< name, from the file's physical groups
  PhysicalGroups groups;  ///< the file's physical groups of surfaces (2) and volumes (3)
  bool stacked = false;   ///< one of several volumes stacked along one sweep direction, each
                          ///< with the same section (its cap), in its own lifted frame
  double cad_volume = 0;  ///< the solid's volume as the CAD kernel computes it (0: unknown)
  std::size_t faces = 0;  ///< number of faces of the solid (caps and sides)
  /// Full turns whose profile runs along the axis (a solid of revolution: a shaft, a sphere, a
  /// cone): the curve tag of the profile's segments on the axis (plane x = 0); 0: the profile
  /// keeps off the axis (a ring).
  int axis_curve = 0;
};
/// Where the sweep takes point p of the source cap at fraction t (0 = p, 1 = on the target).
Vec3 swept_point(const SweptSolid& s, Vec3 p, double t);
/// Read a CAD / .geo file holding one solid swept from one planar face (extruded, or revolved
/// by part of a turn or a full turn) and discretise the source cap's boundary with `size` (or the
/// file's own sizes), even in total. Throws InputError("FILE: ...") naming why a solid is not such
/// a sweep.
SweptSolid read_swept_solid(const std::string& path, const SizeFunction3& size);
/// read_swept_solid for a file of one or more volumes: several are read when each is an
/// extrusion by one translation with its source cap in one plane (a multi-material extruded
/// part), their caps discretised together so that shared curves have the same points; one per
/// volume, in Gmsh's order.
std::vector<SweptSolid> read_swept_solids(const std::string& path, const SizeFunction3& size);
/// A solid made of prisms along one axis (2.5-D: a block with blind holes, pockets, bosses or
/// steps): every face is either planar across the axis (at one of its "levels") or a wall along
/// it. Its plan is the overlay of the level faces' outlines, and each plan face between two
/// successive levels is a prism inside or outside the solid.
struct LayeredSolid {
  Vec3 origin;  ///< plan frame: plan point (x, y) at level 0 is origin + x e1 + y e2
  Vec3 e1;      ///< first unit axis of the plan
  Vec3 e2;      ///< second unit axis; e1 x e2 is the axis the levels rise along
  std::vector<double> heights;  ///< the levels along the axis from origin, ascending, first 0
  std::vector<Domain2D> plan;   ///< the plan's faces, discretised together (shared curves once)
  std::vector<int> plan_tags;   ///< tag of each plan face (the tag of its quads)
  /// [plan face][interval between levels k and k + 1]: whether that prism is in the solid.
  std::vector<std::vector<char>> inside;
  /// [plan face][interval]: CAD tag of the level face under (bottom) or over (top) a prism in
  /// the solid, when that face is on the solid's boundary; 0 when another prism is there.
  std::vector<std::vector<int>> bottom, top;
  /// (plan curve tag, interval) -> CAD tag of the wall a prism in the solid has along that curve
  /// there; absent where the prism beyond the curve is in the solid too.
  std::map<std::pair<int, int>, int> wall;
  int volume_tag = 0;                                ///< CAD tag of the solid
  std::size_t faces = 0;                             ///< its faces
  std::map<std::pair<int, int>, std::string> names;  ///< (2, surface) / (3, volume) -> name
  PhysicalGroups groups;  ///< the file's physical groups of surfaces (2) and volumes (3)
  double cad_volume = 0;  ///< the kernel's volume of the solid (0: unknown)
};
/// Read a CAD / .geo file of one solid made of prisms along one axis: the axis is one of its
/// planar faces' normals along which every face is a level or a wall (tried largest faces
/// first), with at least three levels (two: an extrusion). Its plan is discretised with `size`
/// (or, unset, the step of the file's own 1-D mesh). Throws InputError("FILE: ...") when the
/// solid is no such solid (why), or a polycube (every face planar along three axes: meshed on
/// one grid instead), or the prisms do not add up to the kernel's volume.
LayeredSolid read_layered_solid(const std::string& path, const SizeFunction3& size);

/// A planar face of a CAD solid whose surface mesh is to be made again by 2-D ILA: its boundary
/// as the surface mesh has it, in the face's plane frame.
struct CadPlanarFace {
  int tag = 0;        ///< CAD surface tag
  Vec3 origin;        ///< plane frame origin: (x, y) is origin + x e1 + y e2 in space
  Vec3 e1;            ///< first unit axis of the plane
  Vec3 e2;            ///< second unit axis; e1 x e2 is the normal the face's quads turn about
  Domain2D boundary;  ///< its loops (outer counter-clockwise, holes clockwise), even in total
  /// Node of CadSurface::surface at each point of each loop (same shape as boundary.loops).
  std::vector<std::vector<Index>> loop_nodes;
};

/// A face of a CAD solid that is a whole sphere and the only face of its shell (a spherical
/// cavity, or a ball's skin).
struct CadSphere {
  int tag = 0;        ///< CAD surface tag
  Vec3 centre;        ///< centre of the sphere
  double radius = 0;  ///< its radius
};

/// The boundary of a CAD solid meshed with quads face by face, for `ila hex` when the solid is
/// no sweep: Gmsh's frontal-Delaunay triangles recombined and split into quads, so
/// every face is all-quad and the total is even (3 per triangle, 4 per quad: a closed surface
/// has an even number of triangles); planar faces come with their boundaries so that 2-D ILA
/// can mesh them again.
struct CadSurface {
  Mesh surface;                       ///< the closed quad surface, quads tagged by CAD face
  std::vector<CadPlanarFace> planar;  ///< its planar faces
  std::vector<CadSphere> spheres;     ///< its shells of one spherical face
  int volume_tag = 0;                 ///< CAD tag of the solid (the first one)
  /// Every volume of the file with its faces (one, or several polycubes sharing faces).
  std::vector<std::pair<int, std::vector<int>>> volumes;
  std::size_t faces = 0;  ///< number of faces of the solid
  double cad_volume = 0;  ///< the kernel's volume of the solids (0: unknown)
  std::map<std::pair<int, int>, std::string> names;  ///< (2, face) / (3, volume) -> name
  PhysicalGroups groups;  ///< the file's physical groups of surfaces (2) and volumes (3)
};
/// Gives the size function in space for a model of bounding box [lo, hi] (empty: the file's own
/// sizes).
using SizingForBox = std::function<SizeFunction3(Vec3 lo, Vec3 hi)>;
/// Mesh the boundary of the one solid of a CAD / .geo file with quads, at the sizes `sizing`
/// gives for the model's box (or the faces of several volumes when all are polycubes). Throws
/// InputError("FILE: ...") for a file without exactly one volume (or several polycubes), a bad size
/// or one that would need too many quads, or a face Gmsh cannot mesh.
CadSurface read_cad_surface(const std::string& path, const SizingForBox& sizing);
/// True for the file extensions read through the Gmsh SDK (.geo, .step/.stp, .iges/.igs, .brep).
bool is_cad_file(const std::string& path);

/// Write `text` to `path` atomically (temporary file in the same folder, then rename).
void write_file_atomic(const std::string& path, const std::string& text);
/// Takes the successive pieces of a file being written (each appended to it as it comes).
using ChunkSink = std::function<void(std::string_view)>;
/// write_file_atomic of a text made piece by piece: `produce` is called once with a sink that
/// appends to the temporary file, so the whole text is never held in memory. If `produce`
/// throws, the temporary file is removed and the target left untouched.
void write_file_atomic(const std::string& path,
                       const std::function<void(const ChunkSink&)>& produce);

/// Remove the temporary files of write_file_atomic calls still in progress. Async-signal-safe
/// (only unlink() on names kept in static buffers): for SIGINT / SIGTERM handlers, which then
/// _exit() so that no partial or temporary file is left behind.
void remove_temporary_files() noexcept;

}  // namespace ila
