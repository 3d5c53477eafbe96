// Topological cleanup of a planar all-quad mesh (post-front module, docs/algorithm.md
// "Cleanup"): doublet removal, diamond collapse and edge swaps that lower the valence deviation
// without lowering the patch's minimum scaled Jacobian. Boundary nodes never move, boundary
// segments and their tags are kept.
#pragma once
#include <cstddef>

#include "ila/quad.hpp"

namespace ila::front2d {

/// Ideal valence of a node: 4 inside; on the boundary the boundary angle over 90 degrees
/// (rounded, at least 1).
int ideal_valence(double boundary_angle_rad);

/// Drop the nodes no quad or boundary segment uses, in place; kept nodes keep their order and
/// every index is renumbered (after quads leave a planar mesh).
void drop_unused_nodes(Mesh& mesh);

/// Sum over nodes of |valence - ideal| (interior ideal 4, boundary ideal from the angle).
std::size_t valence_deviation(const Mesh& mesh);

}  // namespace ila::front2d
