// The front recomputed from scratch: the boundary of the unmeshed region, given the domain's
// boundary loops and the quads made so far. Used after regeneration removes elements.
#pragma once
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front2d {

/// Loops (node ids, unmeshed region on the left) bounding the part of the domain no quad covers.
/// At a pinch node (two loops touching) the loops are separated by taking, after each incoming
/// segment, the outgoing one that turns most to the right, i.e. the tightest wedge of the region.
std::vector<std::vector<Index>> unmeshed_loops(const std::vector<Vec2>& nodes,
                                               const std::vector<std::vector<Index>>& boundary,
                                               const std::vector<Quad>& quads);

}  // namespace ila::front2d
