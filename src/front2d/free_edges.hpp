// The nodes a planar-mesh pass must not move: boundary segments' nodes and the nodes of free quad
// edges (a boundary the segments do not list). Shared by the cleanup and smooth.cpp.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front2d {

/// Set fixed[v] = 1 (fixed has one entry per node) for every node of mesh.segs and for both ends
/// of every free quad edge: an undirected edge (smaller node in the high half of a 64-bit key)
/// that occurs once in the sorted keys of all quad edges. Sorting keys needs 8 bytes an edge
/// where a std::map of edges needed ~48.
inline void mark_fixed_nodes(const Mesh& mesh, std::vector<char>& fixed) {
  for (const Seg& s : mesh.segs) fixed[std::size_t(s[0])] = fixed[std::size_t(s[1])] = 1;
  std::vector<std::uint64_t> edges;
  edges.reserve(4 * mesh.quads.size());
  for (const Quad& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      const auto a = std::uint32_t(q[i]), b = std::uint32_t(q[(i + 1) % 4]);
      edges.push_back(std::uint64_t(std::min(a, b)) << 32 | std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1)
      fixed[std::size_t(edges[i] >> 32)] = fixed[std::size_t(edges[i] & 0xffffffffu)] = 1;
    i = j;
  }
}

}  // namespace ila::front2d
