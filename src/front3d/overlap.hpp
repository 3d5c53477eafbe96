// The front guard (issue 4, part 7): intersection and overlap checks of every new hex against
// the current 3-D front (paper section 3.1: the front is the boundary between the meshed and the
// unmeshed region; a new element may touch it only where it shares nodes with it, section 4's
// "intersection check" of the generated element against the front). The front's quads, each as
// the two triangles (0, 1, 2), (0, 2, 3), and its nodes are kept in a 3-D bucket grid (the
// authors' Bucketing method, section 1); the decisive tests use the exact orient3d /
// orient2d of geometry/predicates.hpp, so a hex is never accepted or refused by a rounding error.
//
// The sweeps (sweep.cpp, ring_sweep.cpp) do not use the guard while building: their hexes are
// prismatic between matched layers, checked by construction and by check_mesh at the end; the
// inward layers (layer3d.cpp) check every hex, and mesh_hex replays the whole mesh through the
// guard when HexOptions::validate is on.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "front3d/patterns.hpp"
#include "ila/mesh.hpp"

namespace ila::front3d {

/// Closed triangles (a0, a1, a2) and (b0, b1, b2) share at least one point. Exact; degenerate
/// (zero-area) triangles never intersect (they are reported elsewhere).
bool triangles_meet_exact(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b);

/// Triangles a and b (with node ids ia, ib; kNone never matches) meet beyond what their common
/// nodes allow: with no common node, anywhere; with one, anywhere but at that node; with two
/// (an edge), when they are coplanar on the same side of it (folded onto each other); with
/// three, always (a doubled triangle). Exact.
bool triangles_conflict(const std::array<Vec3, 3>& a, const std::array<Index, 3>& ia,
                        const std::array<Vec3, 3>& b, const std::array<Index, 3>& ib);

/// Point p is strictly inside the hex with corners x (VTK order, faces split into the same
/// triangles as the front's): winding number of its 12 outward boundary triangles, counted
/// exactly by cones from an inner point. A point on the boundary is not strictly inside.
bool strictly_inside_hex(Vec3 p, const std::array<Vec3, 8>& x);

/// Why a candidate hex may not join the front.
struct HexConflict {
  /// What is wrong.
  enum class Kind {
    Crosses,  ///< a hex face meets a front face beyond the nodes they share
    Contains  ///< a front node lies strictly inside the hex
  };
  Kind kind = Kind::Crosses;  ///< which test failed
  Quad face{};                ///< the front face met (Crosses)
  Index node = kNone;         ///< the front node inside (Contains)
};

/// The current front with a bucket grid over its faces and nodes: is a candidate hex compatible
/// with it, and the front after the hex. Node positions are read from `nodes` (kept by
/// reference: it may grow, but the nodes of faces on the guard's front must not move).
class FrontGuard {
 public:
  /// The guard of the closed front `faces` over `nodes`.
  FrontGuard(const std::vector<Vec3>& nodes, const std::vector<Quad>& faces);

  /// Does the hex with corners x and node ids `ids` (kNone: a node not in `nodes`, shared with
  /// nothing) conflict with the front? Faces of the hex equal to front faces (by corner ids) are
  /// the ones it closes and are not tested; faces sharing nodes or edges with it may touch it
  /// there only. Deterministic: the conflict reported is the one with the lowest face slot /
  /// node id.
  std::optional<HexConflict> hex_conflicts(const std::array<Vec3, 8>& x, const Hex& ids) const;
  /// The same for a hex over `nodes`; with `both_splits` its faces are also tested split along
  /// their other diagonal, the split they get on the front after add_hex (a warped face split
  /// one way may cross what the other split does not: the element-by-element front, whose
  /// hexes are less regular than a layer's, asks for both).
  std::optional<HexConflict> hex_conflicts(const Hex& h, bool both_splits = false) const;

  /// Make hex h (over `nodes`): its faces on the front leave it, the others join it.
  void add_hex(const Hex& h);

  /// Take back hex h, the last one made among those touching its faces: the faces it closed
  /// return (with their old orientation), the ones it opened leave.
  void remove_hex(const Hex& h);

  /// Node v of the front has moved: the boxes of its faces and its cell are brought up to date.
  void node_moved(Index v);

  /// The faces on the front now, by slot (the initial front first, in its order).
  std::vector<Quad> faces() const;
  /// Number of faces on the front now.
  std::size_t size() const { return by_key_.size(); }

 private:
  /// Uniform 3-D bucket grid of ids by bounding box; items outside are clamped into border cells.
  class Grid {
   public:
    Grid() = default;
    /// Grid over [lo, hi] with cubic cells of side `cell`.
    Grid(Vec3 lo, Vec3 hi, double cell);
    /// Store item id (>= 0) with box [lo, hi].
    void insert(std::int32_t id, Vec3 lo, Vec3 hi);
    /// Remove item id (no-op when absent).
    void remove(std::int32_t id);
    /// Ids of items in cells overlapping [lo, hi], sorted and unique (out is cleared first).
    void query(Vec3 lo, Vec3 hi, std::vector<std::int32_t>& out) const;

   private:
    /// Cell range of a stored item (inclusive; i0 < 0 when not stored).
    struct Span {
      int i0 = -1, j0 = 0, k0 = 0, i1 = 0, j1 = 0, k1 = 0;  ///< first and last cell per axis
    };
    /// Clamped cell index of coordinate v on axis a.
    int cell_of(double v, int a) const;
    Vec3 origin_;                                   ///< lower corner of the grid
    double inv_cell_ = 1;                           ///< 1 / cell side
    std::array<int, 3> n_{1, 1, 1};                 ///< cells per axis
    std::vector<std::vector<std::int32_t>> cells_;  ///< ids per cell (x fastest)
    std::vector<Span> span_;                        ///< where each id is stored
  };
  /// hex_conflicts with the hex's faces split along diagonal 0-2 (false) or 1-3 (true).
  std::optional<HexConflict> hex_conflicts(const std::array<Vec3, 8>& x, const Hex& ids,
                                           bool other_split) const;
  /// add_hex (false) or remove_hex (true): the hex's faces on the front leave it, the others
  /// join it, facing away from the hex when it is made and towards it when it is taken back.
  void toggle_hex(const Hex& h, bool taking_back);
  /// Put quad q on the front.
  void add_face(const Quad& q);
  /// Take the face in slot s off the front.
  void remove_face(std::int32_t s);

  const std::vector<Vec3>& nodes_;        ///< node positions (the mesh's)
  std::vector<Quad> slot_;                ///< face of each slot
  std::vector<std::array<Vec3, 2>> box_;  ///< bounding box of each slot's face (lo, hi)
  std::vector<char> alive_;               ///< slot holds a face on the front now
  /// Slots freed, reused last-freed first (the same sequence of hexes gives the same slots).
  std::vector<std::int32_t> free_;
  /// Slot of each face on the front, by sorted corners (lookups only: order never read).
  std::unordered_map<std::array<Index, 4>, std::int32_t, FaceHash> by_key_;
  std::unordered_map<Index, int> uses_;  ///< front faces at each front node (lookups only)
  Grid face_grid_;                       ///< slots by bounding box
  Grid node_grid_;                       ///< front node ids by position
};

}  // namespace ila::front3d
