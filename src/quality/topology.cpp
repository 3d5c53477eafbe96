// Combinatorial checks: quad-surface topology (closed, manifold, oriented, Euler, genus), hex
// boundary faces and irregular vertices. Counting goes through sorted keys, so it is deterministic.
#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <vector>

#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila {

using quality_detail::directed_key;
using quality_detail::edge_key;
using quality_detail::for_each_run;
using quality_detail::key_first;
using quality_detail::key_second;
using quality_detail::kHexFaces;

namespace {

/// Union-find over integer labels 0..n-1 with path halving.
struct DisjointSets {
  std::vector<Index> parent;  ///< parent label; a root is its own parent
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  /// Root of a's set.
  Index find(Index a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  /// Merge the sets of a and b.
  void unite(Index a, Index b) { parent[find(a)] = find(b); }
};

/// One corner of a quad: the vertex and its two neighbours along the quad.
struct Corner {
  Index vertex;  ///< the corner's node
  Index prev;    ///< node before it in the quad
  Index next;    ///< node after it in the quad
};

/// Number of vertices whose corners do not form one connected fan (disc or ring).
std::size_t count_nonmanifold_vertices(const std::vector<Quad>& quads) {
  std::vector<Corner> cs;
  cs.reserve(quads.size() * 4);
  for (const Quad& q : quads)
    for (int i = 0; i < 4; ++i) cs.push_back({q[i], q[(i + 3) % 4], q[(i + 1) % 4]});
  std::sort(cs.begin(), cs.end(), [](const Corner& a, const Corner& b) {
    return a.vertex != b.vertex ? a.vertex < b.vertex
                                : (a.prev != b.prev ? a.prev < b.prev : a.next < b.next);
  });
  std::size_t bad = 0;
  std::vector<Index> labels;
  for (std::size_t i = 0; i < cs.size();) {
    std::size_t j = i;
    while (j < cs.size() && cs[j].vertex == cs[i].vertex) ++j;
    // The link of the vertex: neighbours joined through the corners; one component = manifold.
    labels.clear();
    for (std::size_t k = i; k < j; ++k) {
      labels.push_back(cs[k].prev);
      labels.push_back(cs[k].next);
    }
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    auto id = [&](Index v) {
      return static_cast<Index>(std::lower_bound(labels.begin(), labels.end(), v) - labels.begin());
    };
    DisjointSets link(labels.size());
    for (std::size_t k = i; k < j; ++k) link.unite(id(cs[k].prev), id(cs[k].next));
    std::size_t roots = 0;
    for (std::size_t k = 0; k < labels.size(); ++k)
      if (link.find(static_cast<Index>(k)) == static_cast<Index>(k)) ++roots;
    if (roots > 1) ++bad;
    i = j;
  }
  return bad;
}

}  // namespace

SurfaceTopology surface_topology(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads) {
  SurfaceTopology t;
  t.faces = quads.size();
  std::vector<std::uint64_t> und, dir;
  und.reserve(quads.size() * 4);
  dir.reserve(quads.size() * 4);
  std::vector<Index> used;
  used.reserve(quads.size() * 4);
  for (const Quad& q : quads)
    for (int i = 0; i < 4; ++i) {
      und.push_back(edge_key(q[i], q[(i + 1) % 4]));
      dir.push_back(directed_key(q[i], q[(i + 1) % 4]));
      used.push_back(q[i]);
    }
  std::sort(und.begin(), und.end());
  std::sort(dir.begin(), dir.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  t.vertices = used.size();
  DisjointSets comp(used.size());
  auto id = [&](Index v) {
    return static_cast<Index>(std::lower_bound(used.begin(), used.end(), v) - used.begin());
  };
  for_each_run(und, [&](std::uint64_t k, std::size_t n) {
    ++t.edges;
    if (n == 1) ++t.open_edges;
    if (n > 2) ++t.nonmanifold_edges;
    comp.unite(id(key_first(k)), id(key_second(k)));
  });
  for_each_run(dir, [&](std::uint64_t, std::size_t n) {
    if (n > 1) ++t.misoriented_edges;
  });
  for (std::size_t k = 0; k < used.size(); ++k)
    if (comp.find(static_cast<Index>(k)) == static_cast<Index>(k)) ++t.components;
  t.nonmanifold_vertices = count_nonmanifold_vertices(quads);
  t.euler_characteristic =
      static_cast<long>(t.vertices) - static_cast<long>(t.edges) + static_cast<long>(t.faces);
  if (t.closed() && t.manifold() && t.oriented()) {
    // Each closed orientable component has chi = 2 - 2g.
    const long twice_genus = 2 * static_cast<long>(t.components) - t.euler_characteristic;
    if (twice_genus >= 0 && twice_genus % 2 == 0) t.genus = twice_genus / 2;
  }
  t.enclosed_volume = enclosed_volume(nodes, quads);
  return t;
}

std::vector<Quad> boundary_faces(const std::vector<Hex>& hexes) {
  // Key: the sorted corner indices; value: where the face came from (hex * 6 + local face).
  std::vector<std::pair<std::array<Index, 4>, std::size_t>> faces;
  faces.reserve(hexes.size() * 6);
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) {
      std::array<Index, 4> k;
      for (int i = 0; i < 4; ++i) k[i] = hexes[h][kHexFaces[f][i]];
      std::sort(k.begin(), k.end());
      faces.push_back({k, h * 6 + static_cast<std::size_t>(f)});
    }
  std::sort(faces.begin(), faces.end());
  std::vector<std::size_t> once;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].first == faces[i].first) ++j;
    if (j - i == 1) once.push_back(faces[i].second);
    i = j;
  }
  std::sort(once.begin(), once.end());
  std::vector<Quad> out;
  out.reserve(once.size());
  for (std::size_t w : once) {
    const Hex& h = hexes[w / 6];
    const int* f = kHexFaces[w % 6];
    out.push_back({h[f[0]], h[f[1]], h[f[2]], h[f[3]]});
  }
  return out;
}

std::vector<Index> irregular_vertices(const Mesh& mesh) {
  std::vector<std::uint64_t> edges;
  std::vector<Index> corners_used;
  edges.reserve(mesh.quads.size() * 4);
  corners_used.reserve(mesh.quads.size() * 4);
  for (const Quad& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      edges.push_back(edge_key(q[i], q[(i + 1) % 4]));
      corners_used.push_back(q[i]);
    }
  std::sort(edges.begin(), edges.end());
  std::vector<Index> boundary;
  for_each_run(edges, [&](std::uint64_t k, std::size_t n) {
    if (n == 1) {
      boundary.push_back(key_first(k));
      boundary.push_back(key_second(k));
    }
  });
  std::sort(boundary.begin(), boundary.end());
  std::sort(corners_used.begin(), corners_used.end());
  std::vector<Index> out;
  // Valence as meshcheck counts it: occurrences of the node in the quads.
  for_each_run(corners_used, [&](Index v, std::size_t n) {
    if (n != 4 && !std::binary_search(boundary.begin(), boundary.end(), v)) out.push_back(v);
  });
  return out;
}

}  // namespace ila
