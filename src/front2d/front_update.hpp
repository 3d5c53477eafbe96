// Front update after a step (paper section 3.1: "the front boundary is then updated by erasing the
// segments covered by newly generated elements"). Each function relinks the loops for one plan
// kind and returns the front vertices whose angles changed.
#pragma once
#include <vector>

#include "front2d/patterns.hpp"

namespace ila::front2d {

/// Nodes a plan created (kNone where unused).
struct NewNodes {
  Index x = kNone;  ///< node of plan.x
  Index y = kNone;  ///< node of plan.y
};

/// Apply `plan` made at li.v. `touched` receives the front vertices to re-queue.
/// Returns the quad (node ids, counter-clockwise).
Quad apply_plan(Front& front, const LocalInfo& li, const Plan& plan, NewNodes nodes,
                std::vector<Index>& touched);

/// Remove a whole loop of 2 segments over the same two nodes (the two sides of one edge).
void remove_loop(Front& front, Index f);

/// Remove the spikes at and next to the front vertices `around`: a vertex v inside a longer loop
/// with prev(v) and next(v) on the same node (x -> v -> x) runs along one edge out and back, so
/// both sides of that edge are already meshed (a sub-loop of 4 sewn shut inside a pinched loop
/// leaves one). Left in, v reads as a 0 degree notch and its ends as 360 degree C4 corners, and
/// a pattern 3 there builds outside the region. Appends the vertices whose angles changed to
/// `touched`; returns the number of spikes removed.
int remove_spikes(Front& front, const std::vector<Index>& around, std::vector<Index>& touched);

}  // namespace ila::front2d
