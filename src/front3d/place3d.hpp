// Fuzzy placement of one new 3-D node on three mapped planes (paper section 3.5 (3b)): the
// faces of the node's hexes at it are sorted into the three planes spanned by pairs of its frame
// (t1, t2, n), each plane's faces are mapped to 2-D and the 2-D grid search (fuzzy/grid_search)
// maximises the product of their shape memberships there; each coordinate is the mean of the two
// planes holding its axis. Shared by the inward layers (layer3d) and the element-by-element
// front (advance3d), so the 3-D placement is written once over the 2-D machinery.
#pragma once
#include <vector>

#include "fuzzy/grid_search.hpp"
#include "ila/fields.hpp"
#include "ila/mesh.hpp"

namespace ila::front3d {

/// Local frame of a new node: two tangent directions and the inward normal.
struct NodeFrame {
  Vec3 t1, t2, n;  ///< orthonormal, n towards the interior
  /// Axis a (0: t1, 1: t2, 2: n).
  Vec3 axis(int a) const { return a == 0 ? t1 : a == 1 ? t2 : n; }
};

/// Resolution and limits of the placement.
struct PlaneSearch {
  fuzzy::GridOptions grid;     ///< resolution of the 2-D search in each mapped plane
  double search_extent = 0.6;  ///< half-size of the search grid / the node's mean hex edge
  double min_sj = 0.05;        ///< grid points making a hex below this scaled Jacobian score 0
};

/// Scaled Jacobian of hex h over nodes x.
double hex_sj(const std::vector<Vec3>& x, const Hex& h);

/// Smallest scaled Jacobian of `hexes` (2 for none).
double worst_sj(const std::vector<Vec3>& x, const std::vector<const Hex*>& hexes);

/// Move node `id` to its fuzzy placement among `hexes` (the hexes holding it). Nodes below
/// `first_new` are on the old front: a face's width side S1 is an edge of two of them, and side
/// faces (not in the tangent plane) aim at height / width = the aspect field. The move is undone
/// when it would leave a hex below min(before, min_sj). Sequential: deterministic.
void place_on_planes(std::vector<Vec3>& nodes, Index id, const NodeFrame& frame,
                     const std::vector<const Hex*>& hexes, const Fields& fields,
                     std::size_t first_new, const PlaneSearch& options);

}  // namespace ila::front3d
