// The front recomputed from scratch: the boundary of the unmeshed region, given the domain's
// boundary loops and the quads made so far. Used after regeneration removes elements.
#pragma once
#include <utility>
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front2d {

/// A directed edge between two nodes (for region boundaries: the region on its left).
using Edge = std::pair<Index, Index>;

/// The directed edges bounding the unmeshed region (sorted, each once): boundary edges that no
/// quad owns and reversed quad edges whose other side is neither a quad nor outside the domain.
std::vector<Edge> unmeshed_edges(const std::vector<Vec2>& nodes,
                                 const std::vector<std::vector<Index>>& boundary,
                                 const std::vector<Quad>& quads);

/// The same edges after the quads `removed` leave the mesh, from the region's edges before (the
/// front's segments) and those quads alone: local, where unmeshed_edges reads every quad (a
/// regeneration of a big mesh must not cost a pass over it). Equal to unmeshed_edges of the
/// remaining quads when `front` was that of all of them.
std::vector<Edge> grown_region_edges(std::vector<Edge> front, const std::vector<Quad>& removed);

/// The loops the edges (sorted, each once) form; see unmeshed_loops for pinches.
std::vector<std::vector<Index>> trace_loops(const std::vector<Vec2>& nodes,
                                            const std::vector<Edge>& edges);

/// Loops (node ids, unmeshed region on the left) bounding the part of the domain no quad covers.
/// At a pinch node (two loops touching) the loops are separated by taking, after each incoming
/// segment, the outgoing one that turns most to the right, i.e. the tightest wedge of the region.
std::vector<std::vector<Index>> unmeshed_loops(const std::vector<Vec2>& nodes,
                                               const std::vector<std::vector<Index>>& boundary,
                                               const std::vector<Quad>& quads);

}  // namespace ila::front2d
