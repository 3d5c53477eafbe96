// Helpers shared by the quality sources: numpy-like unit vectors, model size, edge keys.
#pragma once
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "ila/mesh.hpp"
#include "ila/quality.hpp"

namespace ila::quality_detail {

/// meshcheck's HEX_FACES: the six faces of a hex, each counter-clockwise seen from outside.
inline constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                        {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
/// The 12 hex edges, in meshcheck's order.
inline constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                         {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

/// v / |v|, or the zero vector when |v| = 0 (numpy's `where=n > 0` in meshcheck's unit()).
inline Vec3 unit(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? Vec3{v.x / n, v.y / n, v.z / n} : Vec3{};
}

/// a . (b x c).
inline double det3(Vec3 a, Vec3 b, Vec3 c) {
  return dot(a, cross(b, c));
}

/// An undirected edge as one sortable integer (smaller index in the high half).
inline std::uint64_t edge_key(Index a, Index b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (std::uint64_t{lo} << 32) | hi;
}
/// A directed edge a -> b as one sortable integer.
inline std::uint64_t directed_key(Index a, Index b) {
  return (std::uint64_t{static_cast<std::uint32_t>(a)} << 32) | static_cast<std::uint32_t>(b);
}
/// First node of an edge key.
inline Index key_first(std::uint64_t k) {
  return static_cast<Index>(k >> 32);
}
/// Second node of an edge key.
inline Index key_second(std::uint64_t k) {
  return static_cast<Index>(k & 0xffffffffu);
}

/// Sorted distinct node indices used by the domain elements of mesh (by kind).
std::vector<Index> used_nodes(const Mesh& mesh, MeshKind kind);
/// Largest extent of the bounding box of the given nodes, or 1 when it is 0 (meshcheck's scale).
double model_scale(const Mesh& mesh, const std::vector<Index>& used);
/// Extent of the given nodes along z.
double z_range(const Mesh& mesh, const std::vector<Index>& used);

/// size_conformity from the element sizes measure_elements gave (check_mesh has them already:
/// measuring again held a second copy of every per-element metric).
SizeConformity size_conformity(const Mesh& mesh, const std::vector<double>& size,
                               const std::function<double(Vec3)>& h);

/// Run lengths of a sorted vector: calls f(value, count) for each distinct value.
template <class T, class F>
void for_each_run(const std::vector<T>& sorted, F&& f) {
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i + 1;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    f(sorted[i], j - i);
    i = j;
  }
}

}  // namespace ila::quality_detail
