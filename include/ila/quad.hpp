// 2-D ILA: all-quadrilateral meshing of a planar domain (paper sections 2-3).
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ila/domain.hpp"
#include "ila/fields.hpp"
#include "ila/mesh.hpp"

namespace ila {

/// One generation step, as reported to a trace callback (`--trace`).
struct TraceStep {
  std::size_t step = 0;  ///< running step number
  std::string action;    ///< "pattern0".."pattern3", "closure4", "closure6", "regenerate", ...
  std::string category;  ///< angle division category at the chosen place (C1, C12, ...)
  double angle_deg = 0;  ///< interior angle at the chosen place
  Vec2 place;            ///< position of the chosen front vertex
  int new_nodes = 0;     ///< nodes created by the step
  Vec2 node;             ///< position of the (first) new node, if any
  double score = 0;      ///< superposed membership of the placed node / chosen element
  std::array<Index, 4> quad{kNone, kNone, kNone, kNone};  ///< the quad made (node ids)
  std::size_t front_size = 0;                             ///< front segments after the step
};

/// Parameters of a 2-D run (no global state: everything the mesher reads is here).
struct QuadOptions {
  int neighbourhood = 3;      ///< front vertices collected on each side (section 3.2)
  int grid_points = 11;       ///< xi-eta grid points per axis (section 3.5 (3a))
  int grid_refinements = 2;   ///< zoom-ins of the grid around the best point
  int threads = 0;            ///< TBB threads for placement (0 = all); output does not depend on it
  int smooth_iterations = 0;  ///< quality-guarded smoothing passes after meshing (0 = off)
  int max_regenerations = -1;  ///< regeneration events allowed (-1 = automatic, by size)
  bool fallback = true;        ///< finish stuck runs with the subdivision closure (last resort)
  /// Skip the front's own run and go straight to the last resort (tests of the last resort).
  bool last_resort_only = false;
  bool cleanup = true;  ///< topological cleanup after meshing (doublets, collapses, swaps)
  /// After the cleanup, optimise the free nodes around quads whose scaled Jacobian is below this
  /// (repair_quads; 0 = off). Guarded and targeted, unlike smoothing: only nodes of poor quads
  /// and their neighbourhood move (0.8: docs/algorithm.md "Repair of poor quads").
  double repair_below = 0.8;
  /// After the repair, re-mesh the patch around every quad that holds two consecutive boundary
  /// segments at a nearly straight boundary node (remesh_flat_boundary_corners).
  bool remesh_flat_corners = true;
  bool validate = false;  ///< run front/mesh validators between steps (debug)
  /// Do not try again a place that failed while nothing it reads has changed (the same run,
  /// faster); false retries every failed place, the reference the tests compare against.
  bool skip_unchanged_failures = true;
  /// Set when the size field is the boundary's own (no size given): the fields of another
  /// discretisation of the same domain, built as the caller built `fields`. mesh_quad then
  /// wraps holes far finer than their surroundings in graded rings (grade_small_holes) and
  /// meshes the rest under the fields of the domain so framed, and a domain whose sharp corners
  /// were cut after the front stuck under the fields of the cut boundary; unset, holes stay as
  /// they are and the caller's fields are used throughout.
  std::function<Fields(const Domain2D&)> boundary_fields;
  std::size_t max_elements = 20'000'000;          ///< refuse beyond this estimated element count
  std::function<void(const TraceStep&)> trace;    ///< called after every step when set
  std::function<void(double fraction)> progress;  ///< called now and then with area done
  /// Called before a MeshingError is thrown, with the quads made so far (planar mesh) and the
  /// remaining front loops, so that the state can be dumped for inspection (--dump-on-failure).
  std::function<void(const Mesh& partial, const std::vector<std::vector<Vec2>>& front)> on_failure;
};

/// What happened during a run.
struct QuadStats {
  std::size_t steps = 0;                  ///< generation steps
  std::size_t pattern[4] = {0, 0, 0, 0};  ///< quads made by patterns 0..3
  std::size_t collapses = 0;              ///< sharp front notches sewn shut (our rule below 45 deg)
  std::size_t seams = 0;             ///< steps that joined the front to a non-adjacent front node
  std::size_t closures = 0;          ///< loops closed by templates (4, 6 segments, fallback)
  std::size_t regenerations = 0;     ///< regeneration events (hypothesis 5)
  std::size_t removed = 0;           ///< quads removed by regeneration
  std::size_t smoothed_nodes = 0;    ///< node moves accepted by smoothing
  std::size_t repaired_nodes = 0;    ///< node moves accepted by the repair of poor quads
  double min_sj_before_repair = 1;   ///< worst scaled Jacobian before that repair
  std::size_t refilled_pairs = 0;    ///< poor quad pairs re-filled by hexagon templates
  std::size_t remeshed_patches = 0;  ///< patches around flat boundary corners meshed again
  std::size_t graded_holes = 0;      ///< small holes wrapped in graded rings before the front
  std::size_t graded_rings = 0;      ///< rings of quads made around them
  std::size_t mapped_layers = 0;  ///< layers of the mapped annulus (0: not mapped, the front ran)
  std::size_t interface_segments = 0;  ///< mesh_quad_faces: segments between two faces
  std::size_t cut_tips = 0;  ///< sharp corners cut off by their own quads after the front stuck
  std::size_t cleanup_doublets = 0;   ///< doublets removed by the cleanup
  std::size_t cleanup_collapses = 0;  ///< diamonds (valence 3-3 quads) collapsed by the cleanup
  std::size_t cleanup_swaps = 0;      ///< edge swaps made by the cleanup
  std::size_t cleanup_splits = 0;     ///< valence >= 5 nodes split by the cleanup
  bool subdivision_closure = false;   ///< the run finished by the last resort (coarse ILA + split)
  std::size_t flat_corner_swaps = 0;  ///< last resort: flat split quads at boundary nodes re-split
  int last_resort_attempts = 0;       ///< last resort: attempts made (1: 4-segment holes framed,
                                      ///< 2: 6-segment ones too, 3 and 4: coarse pass at 3 and
                                      ///< 1.6 times the size); 0 when not used
};

/// Result of a run: the mesh (planar, counter-clockwise quads, boundary segments tagged by curve)
/// and statistics.
struct QuadResult {
  Mesh mesh;        ///< the all-quad mesh
  QuadStats stats;  ///< counts of what was done
  /// The fields the mesh followed when they were not the caller's: those of the domain with its
  /// small holes framed or its sharp corners cut (QuadOptions::boundary_fields); else empty.
  std::optional<Fields> framed_fields;
};

/// About how many quads `domain` gets under `fields` with every size scaled by `scale`: the
/// domain's area times the mean of 1 / (h^2 aspect) over a 32 x 32 grid on its bounding box
/// (the budget check of mesh_quad and of the CLI, before the boundary is discretised).
double estimate_quad_count(const Domain2D& domain, const Fields& fields, double scale = 1.0);

/// Mesh `domain` with all quads following `fields`. Throws InputError for an invalid domain (odd
/// segment count, ...) and MeshingError (with place and reason) when it cannot finish.
QuadResult mesh_quad(const Domain2D& domain, const Fields& fields, const QuadOptions& options);

/// Re-mesh, in the planar mesh `m` (mesh_quad_faces of `faces`, quads tagged `tags`), every face
/// that is a disk - one loop of one curve, an even number n >= 8 of points - as an O-grid: an
/// a x b rectangle about its centre (a = n / 4 rounded down, b = n / 2 - a) by transfinite
/// interpolation and rings of quads out to its loop, whose points stay. A face keeps its quads
/// unless the O-grid's worst scaled Jacobian is higher. Returns the faces re-meshed. Deterministic.
std::size_t remesh_disks_as_ogrids(Mesh& m, const std::vector<Domain2D>& faces,
                                   const std::vector<int>& tags);

/// Mesh several faces that share boundary points (read_planar_faces) into one conforming mesh:
/// each face by mesh_quad, its quads tagged with its tag; the nodes of shared curves are merged
/// (they coincide exactly), the segments between two faces are kept once as line elements of
/// their curves after the boundary's (interfaces: their nodes stay fixed under smoothing), and
/// the statistics add up. A face that cannot be meshed throws its MeshingError, naming the face.
QuadResult mesh_quad_faces(const std::vector<Domain2D>& faces, const std::vector<int>& tags,
                           const Fields& fields, const QuadOptions& options);

/// Quads holding two consecutive boundary segments at a boundary node whose angle exceeds 150
/// degrees keep that angle as a corner whatever the nodes do. The patch of quads around such a
/// quad's nodes (then one ring more) is meshed again by mesh_quad on its loop and swapped in when
/// its worst quad beats both the patch's and the bad quad's by more than 0.05. Returns the
/// patches replaced. The mesh must be planar with its boundary segments in `segs`.
std::size_t remesh_flat_boundary_corners(Mesh& mesh, const Fields& fields,
                                         const QuadOptions& options);

/// What cleanup_quads did.
struct CleanupStats {
  std::size_t doublets = 0;          ///< interior nodes in two quads removed (quads merged)
  std::size_t collapses = 0;         ///< quads with two opposite valence-3 nodes collapsed
  std::size_t swaps = 0;             ///< shared edges rotated to another diagonal of the hexagon
  std::size_t splits = 0;            ///< valence >= 5 nodes split in two with a new diamond
  std::size_t deviation_before = 0;  ///< sum of |valence - ideal| before
  std::size_t deviation_after = 0;   ///< and after
};

/// Topological cleanup of a planar quad mesh (counter-clockwise quads, boundary in segs):
/// removes doublets, collapses valence-3-3 diamonds, splits valence >= 5 nodes between valence-3
/// spokes and swaps edges (alone or in short sequences) while that lowers the valence
/// deviation sum (ideal 4 inside, boundary angle / 90 degrees on the boundary) and does not lower
/// the minimum scaled Jacobian of the quads changed. The nodes of a changed patch that are not on
/// the boundary are re-placed (grid search maximising the patch's worst scaled Jacobian) as part
/// of the operation. Boundary nodes never move; segments and tags are kept; unused nodes are
/// removed (node ids are renumbered, boundary order kept). Deterministic.
CleanupStats cleanup_quads(Mesh& mesh, int max_passes = 8);

/// Quality-guarded Laplacian smoothing of the interior nodes of a planar quad mesh: a move is
/// kept only when the minimum scaled Jacobian of the quads around the node does not drop.
/// Returns the number of accepted moves.
std::size_t smooth_quads(Mesh& mesh, int iterations);

/// Repair of poor quads, in stages at thresholds 0.5, 0.6, ... up to `below` (the worst quads
/// first): the free nodes of every quad whose scaled Jacobian is below the stage's threshold
/// (from the second pass on, with the nodes of the quads around them) go to the point of a local
/// grid that maximises the worst scaled Jacobian around the node, a move being kept only when
/// that worst does not drop - so the mesh's minimum never drops. Up to `passes` passes, stopping
/// when no node moves; quads still below then get guarded smoothing passes (at most 40, until
/// one moves nothing) over the nodes within three rings of them (sheared bands). Returns the
/// number of accepted moves.
std::size_t repair_quads(Mesh& mesh, double below, int passes = 4);

/// Re-fill of poor quads that moving nodes cannot mend (all four on the boundary, or held by it):
/// each quad below `below` and one neighbour across an edge form a hexagon, which gets the best
/// template of the 6-segment closure (two quads along another diagonal, or three around a new
/// interior node placed by the grid search) when that raises the pair's worst scaled Jacobian by
/// more than `min_gain`. No node moves, so the mesh's minimum never drops. Up to 3 passes.
/// Returns the number of pairs re-filled.
std::size_t refill_poor_quads(Mesh& mesh, double below, double min_gain = 0.05);

/// Untangle inverted (or nearly inverted) quads: each free node of such a quad goes to the point
/// of a local grid (the fuzzy placement's grid search) that maximises the worst scaled Jacobian
/// of the quads around it. Returns the number of accepted moves.
std::size_t untangle_quads(Mesh& mesh, int passes);

}  // namespace ila
