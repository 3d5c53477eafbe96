// Validation of the input of hex meshing (issue 4, priority 1): the closed quad surface that will
// be the initial 3-D front (paper section 3.1). The combinatorial part reuses
// quality's surface_topology(); this adds degeneracy, nesting/orientation of shells and a
// self-intersection test (bucket grid + bounding boxes + triangle-triangle test).
#pragma once
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front3d {

/// True when triangles (a0, a1, a2) and (b0, b1, b2) share a point, up to a tolerance `eps`
/// (distances; touching counts as intersecting). Coplanar triangles are tested in 2-D.
bool triangles_intersect(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b, double eps);

/// The first pair (i < j, in index order) of quads whose triangles (0,1,2), (0,2,3) intersect,
/// or nothing. Triangle pairs that share a node are not tested (so quads meeting at a vertex or
/// an edge are tested only on their triangles away from it).
std::optional<std::pair<Index, Index>> find_self_intersection(const std::vector<Vec3>& nodes,
                                                              const std::vector<Quad>& quads);

/// Flip quads (reverse their node order) so that every edge shared by two quads is run in
/// opposite directions by them: each connected sheet takes the orientation of the majority of its
/// quads (a tie: of its lowest-numbered quad). Returns the number of quads flipped; InputError when
/// a sheet is not orientable. The surface must be closed and edge-manifold.
std::size_t make_coherent(std::vector<Quad>& quads);

/// First quad that is degenerate (a repeated node, a zero-length edge or a zero area relative
/// to the model size `scale`), or kNone.
Index find_degenerate_quad(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads,
                           double scale);

}  // namespace ila::front3d
