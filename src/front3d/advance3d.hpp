// The element-by-element 3-D front (paper sections 3.3-3.5, Figure 6): one hex per step at the
// place of strongest restriction. Each step
//   front       -> the faces left (front3d/overlap.hpp's FrontGuard keeps them),
//   local info  -> the dihedral angle at every front edge (front3d/front.hpp),
//   categories  -> an edge below wrap_below (Table 1's C1 and the lower C12) makes the face
//                  across it a side of the hex; the others are left open,
//   patterns    -> every front face proposes the hex on it; its pattern (0, 1, 2, 2a, 3, 4, 5,
//                  6, 7: which of its faces are on the front) is its priority, 0 first,
//   placement   -> a node not given by a wrapped face starts at the parallelepiped completion
//                  (or the inward offset aspect x size) and is either an existing front node
//                  near that point (the closing patterns 0-4, and the semi-surfaces of Figure 7:
//                  a side whose four nodes exist is made by adding its missing edges) or a new
//                  node placed by fuzzy evaluation on three mapped planes (place3d.hpp),
//   front update-> the hex's faces on the front leave it, the others join it,
// with a hex made only when it is not degenerate, keeps the front a closed 2-manifold and
// conflicts with nothing on the front (exact predicates). When no face can make a hex the last
// hexes are taken back one by one and their place is barred (regeneration, hypothesis 5), within
// a budget; a front that becomes a logical cube is closed by the mapped core (mapped.hpp).
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "front3d/place3d.hpp"
#include "ila/fields.hpp"
#include "ila/mesh.hpp"

namespace ila::front3d {

/// Parameters of the element-by-element front.
struct AdvanceOptions {
  /// A front edge whose interior dihedral angle (degrees) is below this is wrapped: the face
  /// across it becomes a side of the hex (C1 is 45-105; up to 135 a side of one element joins).
  double wrap_below = 135;
  /// An existing front node within snap x the base face's mean edge of a node's start point is
  /// used instead of a new node.
  double snap = 0.45;
  double min_sj = 0.1;  ///< no hex below this scaled Jacobian is made
  /// Hexes leaving a front edge of a smaller dihedral angle (degrees) are made only when no
  /// other hex can be.
  double sliver = 30;
  std::size_t max_hexes = 0;  ///< element budget (0: 8 x the front's faces + 64)
  std::size_t max_undo = 32;  ///< hexes taken back one by one at most (regeneration)
  /// Candidates tried per step, best first (a stuck step would otherwise try every face).
  std::size_t max_tries = 100000;
  bool mapped_core = true;  ///< close a front that is a logical cube with the mapped core
  /// A hex too poor only in shape may move the made nodes it holds (never input nodes).
  bool relieve = true;
  PlaneSearch search;  ///< fuzzy placement of new nodes
};

/// What the element-by-element front made (or why it could not finish).
struct AdvanceResult {
  bool ok = false;                ///< the front was closed: the hexes fill its volume
  std::string reason;             ///< why not
  std::vector<Hex> hexes;         ///< hexes in the order made (VTK order), the core's last
  std::vector<int> pattern;       ///< per hex: HexStats::pattern index when it was made
  std::size_t element_hexes = 0;  ///< hexes made one by one (the rest: the mapped core)
  std::array<int, 3> core{};      ///< the mapped core's n1 x n2 x n3 (zeros: none)
  std::size_t undone = 0;         ///< hexes taken back (regeneration)
  std::vector<Quad> left;         ///< on failure: the front that was left
};

/// Fill the volume inside the closed front `faces` (one shell, counter-clockwise seen from
/// outside) over `nodes` hex by hex. New nodes are appended to `nodes` (also on failure, where
/// `hexes` and `left` show how far it came). Sequential apart from the grid search's scores:
/// the result does not depend on the thread count.
AdvanceResult advance_front(std::vector<Vec3>& nodes, const std::vector<Quad>& faces,
                            const Fields& fields, const AdvanceOptions& options);

}  // namespace ila::front3d
