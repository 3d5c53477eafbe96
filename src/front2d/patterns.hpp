// 2-D generation patterns (paper section 3.4, Figure 5, Table 2) and the fuzzy placement of their
// new nodes (section 3.5). A Plan says which element to make at the chosen place; the front update
// (front_update.hpp) carries it out.
#pragma once
#include <array>

#include "front2d/categories.hpp"
#include "front2d/local_info.hpp"
#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"

namespace ila::front2d {

/// Which element a step makes. Corners are named by the chain around the chosen vertex v:
/// ... p2 p1 v n1 n2 ... (p = previous, n = next along the front).
enum class PlanKind {
  None,    ///< nothing feasible here
  P0,      ///< pattern 0: the loop is p1 v n1 n2 itself
  P1Prev,  ///< pattern 1: quad p2 p1 v n1 (edge n1-p2 added)
  P1Next,  ///< pattern 1: quad p1 v n1 n2 (edge n2-p1 added)
  P2,      ///< pattern 2: quad p1 v n1 X, X new
  P2Seam,  ///< pattern 2 closed on an existing front vertex w: quad p1 v n1 w (splits/merges loops)
  /// Pattern 0 across a gap (ours): quad v n1 a b of the segment v -> n1 and a facing front
  /// segment a -> b (seam = a); two new edges, no new node; splits or merges loops.
  P0Bridge,
  P3Next,  ///< pattern 3: divide v's angle; quad v n1 Y X with X on the dividing ray, Y new
  P3Prev   ///< pattern 3 on the other side: quad p1 v X Y
};

/// The paper's pattern number (Table 2) of a plan kind.
int pattern_number(PlanKind k);

/// A chosen element.
struct Plan {
  PlanKind kind = PlanKind::None;    ///< what to make
  Category category = Category::C1;  ///< category of the angle at v
  std::array<Vec2, 4> quad{};        ///< corner positions, counter-clockwise
  Vec2 x;                            ///< first new node (P2, P3)
  Vec2 y;                            ///< second new node (P3)
  Index seam = kNone;                ///< P2Seam: the front vertex joined; P0Bridge: a
  double score = 0;                  ///< superposed membership of the element
};

/// Tunables of the pattern choice.
struct PlanParams {
  fuzzy::GridOptions grid;         ///< xi-eta grid resolution
  fuzzy::MembershipWidths widths;  ///< membership widths
  double pattern1_guard = 0.5;     ///< pattern 1 wins unless pattern 2 scores 1/guard times more
  double front_angle_good = 75.0;  ///< remaining front angles below this (deg) are penalised
  double clearance_good = 2.0;     ///< gaps beyond this * l0 are fine whatever their size
  bool allow_seams = true;         ///< may join to non-adjacent front vertices
  /// May bridge a narrow gap where nothing else fits (P0Bridge): off until the run would
  /// otherwise fail, so that every run that finishes without bridges is unchanged.
  bool allow_bridges = false;
};

/// Choose and place the element at li.v (Table 2 priority with the fuzzy quality guard).
Plan plan_step(const Front& front, const LocalInfo& li, const PlanParams& params);

}  // namespace ila::front2d
