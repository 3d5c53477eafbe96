// New nodes at the centres of node sets (edge midpoints, face and cell centres), one per distinct
// set, so that elements sharing an edge or a face share its new node: the 1 -> 4 / 1 -> 8
// refinement (core/refine.cpp) and the split of tets into hexes (front3d/tet_split.cpp).
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include "ila/mesh.hpp"

namespace ila::geom {

/// Appends to `nodes` the centre of each distinct node set asked for, once.
class Centres {
 public:
  /// New nodes are appended to `nodes` (which must outlive this object).
  explicit Centres(std::vector<Vec3>& nodes) : nodes_(nodes) {}
  /// The node at the centre (mean) of these nodes, created on the first request for the set.
  template <std::size_t N>
  Index at(std::array<Index, N> ids) {
    std::array<Index, N> key = ids;
    std::sort(key.begin(), key.end());
    auto& table = tables_[N];
    std::vector<Index> k(key.begin(), key.end());
    auto it = table.find(k);
    if (it != table.end()) return it->second;
    Vec3 c{0, 0, 0};
    for (Index i : ids) c = c + (1.0 / double(N)) * nodes_[std::size_t(i)];
    nodes_.push_back(c);
    const Index id = Index(nodes_.size() - 1);
    table.emplace(std::move(k), id);
    return id;
  }

 private:
  std::vector<Vec3>& nodes_;                                           ///< receives the nodes
  std::map<std::size_t, std::map<std::vector<Index>, Index>> tables_;  ///< per set size
};

}  // namespace ila::geom
