// Rotational (ring) sweep: directional creation priority (paper section 3.5 (2)) around a hole.
// A one-shell front of genus 1 whose quads form a closed ring of n slices between meridian loops
// (a torus made by revolving a cross-section's boundary, or any ring with the same structure:
// a periodic n x m grid of quads, every node of valence 4) is cut open along one meridian, the
// cross-section disk bounded by it is meshed with the 2-D ILA mesher, and the disk is carried
// slice by slice around the ring; the last slice closes on the first. Ring-shaped cavities (a
// holed profile turned a full turn) are holes of the disk. Every input quad is kept.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "front3d/front.hpp"
#include "ila/hex.hpp"
#include "ila/quad.hpp"

namespace ila::front3d {

/// A ring found on a front: the meridian loops in order around the ring.
struct RingPlan {
  /// meridian[s][j]: node j of meridian loop s (s = 0..n-1 around the ring, j = 0..m-1 around
  /// the tube). Nodes with the same j lie on one longitude line; the input face between
  /// meridians s and s+1 (mod n) at j is (meridian[s][j], meridian[s][j+1], meridian[s+1][j+1],
  /// meridian[s+1][j]) up to orientation.
  std::vector<std::vector<Index>> meridian;
  /// True when the input face between meridians s and s + 1 at j lists (meridian[s][j],
  /// meridian[s][j+1], ...) counter-clockwise from outside, i.e. the loop order j runs with the
  /// outward orientation of slice s.
  bool forward = true;
  /// Ring-shaped cavities (a holed profile turned a full turn): holes[k][s] is cavity shell k's
  /// meridian loop in the plane of meridian[s] (same slices, same direction around the ring);
  /// the cross-section is the disk of meridian[s] with these loops as its holes.
  std::vector<std::vector<std::vector<Index>>> holes;
};

/// Outcome of a search: the candidate plans (both edge families of the grid, the likelier
/// meridian family first), or the reason none was found.
struct RingSearch {
  std::vector<RingPlan> plans;  ///< candidates, tried in order
  std::string reason;           ///< why not, or why a family is no candidate (may be empty)
  bool structured = false;      ///< the front is a periodic quad grid (a ring) at all
  bool genus_one = false;       ///< Euler characteristic 0: a ring solid, structured or not
};

/// Look for a ring of slices on a front (see the file comment): one shell, or an outer ring
/// shell with ring-shaped cavities whose meridians lie in the outer meridians' planes (every
/// shell a ring of the same number of slices).
RingSearch find_ring_sweep(const Front& front);

/// Parameters of a ring sweep (no global state).
struct RingSweepOptions {
  QuadOptions quad;  ///< 2-D ILA options for the cross-section disk
  /// Interior sizes tried for the cross-section, as factors of the meridian's mean edge (a
  /// finer interior gives every boundary node an interior edge more often).
  std::vector<double> size_factors{1.25, 1.0, 0.8, 0.65};
  /// A coarser sweep whose worst hex scaled Jacobian is within this of the best one is taken.
  double coarser_tolerance = 0.02;
  int min_inside_tests = 8;  ///< disk quads tested to lie inside the solid (the meridian test)
  /// Meridians tried as the cross-section (the flattest, then spread around the ring), each
  /// at every size factor; the sweep is chosen by its hexes' quality (see coarser_tolerance).
  int cross_sections = 4;
};

/// One hex of a ring sweep with its bookkeeping, in creation order.
struct RingHex {
  Hex hex{};           ///< node ids (VTK order: bottom on meridian s, top on meridian s + 1)
  int slice = 0;       ///< slice s, counted from the cross-section's meridian
  Index face = kNone;  ///< front face the hex lies on (boundary hexes), else kNone
};

/// Result of building the hexes of one plan.
struct RingHexes {
  std::vector<Vec3> nodes;     ///< new nodes (appended after the front's nodes, in this order)
  std::vector<RingHex> hexes;  ///< the hexes
  std::size_t disk_quads = 0;  ///< quads of the cross-section mesh
  std::string why;             ///< non-empty when the plan cannot be swept (the reason)
  bool not_meridians = false;  ///< the loops bound no disk inside the solid (no cut can help)
};

/// Mesh the cross-section disk of a meridian (2-D ILA on its best-fit plane, the loop's nodes
/// kept as the boundary; options.cross_sections meridians x options.size_factors tried, chosen
/// by the hexes' scaled Jacobian) and carry its interior nodes to
/// every meridian by the similarity transform fitted to the loops (Umeyama) plus an
/// inverse-distance blend of the loops' residuals (exact for a revolved or scaled cross-section);
/// build the hexes slice by slice. New nodes get the ids first_new, first_new + 1, ... (first_new
/// >= the front's node count).
RingHexes ring_sweep_hexes(const Front& front, const RingPlan& plan,
                           const RingSweepOptions& options, Index first_new);

}  // namespace ila::front3d
