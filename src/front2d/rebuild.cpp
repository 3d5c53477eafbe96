#include "front2d/rebuild.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace ila::front2d {

std::vector<Edge> unmeshed_edges(const std::vector<Vec2>& nodes,
                                 const std::vector<std::vector<Index>>& boundary,
                                 const std::vector<Quad>& quads) {
  // Directed edges of quads (counter-clockwise: the quad is on their left), by start node in a
  // compressed adjacency: this runs after every regeneration over the whole mesh, so it must be
  // linear with small constants (a std::set of all edges was a quarter of a 230k-quad run).
  const std::size_t n = nodes.size();
  std::vector<std::size_t> first(n + 1, 0);
  for (const Quad& q : quads)
    for (Index v : q) ++first[std::size_t(v) + 1];
  for (std::size_t v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<Index> head(first[n]);
  {
    std::vector<std::size_t> at(first.begin(), first.end() - 1);
    for (const Quad& q : quads)
      for (int i = 0; i < 4; ++i) head[at[std::size_t(q[i])]++] = q[(i + 1) % 4];
  }
  auto quad_edge = [&](Index a, Index b) {
    for (std::size_t k = first[std::size_t(a)]; k < first[std::size_t(a) + 1]; ++k)
      if (head[k] == b) return true;
    return false;
  };
  std::vector<std::pair<Index, Index>> be;
  for (const auto& l : boundary)
    for (std::size_t i = 0; i < l.size(); ++i) be.push_back({l[i], l[(i + 1) % l.size()]});
  std::sort(be.begin(), be.end());
  be.erase(std::unique(be.begin(), be.end()), be.end());
  auto boundary_edge = [&](Index a, Index b) {
    return std::binary_search(be.begin(), be.end(), std::pair<Index, Index>{a, b});
  };
  // Region edges (region on the left): boundary edges no quad owns, and reversed quad edges
  // whose other side is neither a quad nor outside the domain.
  std::vector<std::pair<Index, Index>> edges;
  for (const auto& [a, b] : be)
    if (!quad_edge(a, b)) edges.push_back({a, b});
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t k = first[a]; k < first[a + 1]; ++k) {
      const Index b = head[k];
      if (!quad_edge(b, Index(a)) && !boundary_edge(Index(a), b) && !boundary_edge(b, Index(a)))
        edges.push_back({b, Index(a)});
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<Edge> grown_region_edges(std::vector<Edge> front, const std::vector<Quad>& removed) {
  std::vector<Edge> gone;  // the removed quads' edges (each quad on the left of its edges)
  for (const Quad& q : removed)
    for (int i = 0; i < 4; ++i) gone.push_back({q[i], q[(i + 1) % 4]});
  std::sort(gone.begin(), gone.end());
  auto in = [](const std::vector<Edge>& set, Index a, Index b) {
    return std::binary_search(set.begin(), set.end(), Edge{a, b});
  };
  std::sort(front.begin(), front.end());
  front.erase(std::unique(front.begin(), front.end()), front.end());
  {
    // A loop of two (both directions of one edge) has quads on both sides: not region edges.
    std::vector<Edge> kept;
    for (const auto& [a, b] : front)
      if (!in(front, b, a)) kept.push_back({a, b});
    front.swap(kept);
  }
  std::vector<Edge> edges;
  // A front segment facing a removed quad is now inside the region; the others stay.
  for (const auto& [a, b] : front)
    if (!in(gone, b, a)) edges.push_back({a, b});
  // A removed quad's edge bounds the region when its other side is neither another removed quad
  // nor the old region: a kept quad or the outside of the domain.
  for (const auto& [a, b] : gone)
    if (!in(gone, b, a) && !in(front, b, a)) edges.push_back({a, b});
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<std::vector<Index>> trace_loops(const std::vector<Vec2>& nodes,
                                            const std::vector<Edge>& edges) {
  std::multimap<Index, Index> out;
  for (const auto& [a, b] : edges) out.insert({a, b});
  std::set<std::pair<Index, Index>> used;
  std::vector<std::vector<Index>> loops;
  for (const auto& start : edges) {
    if (used.count(start)) continue;
    std::vector<Index> loop;
    std::pair<Index, Index> e = start;
    while (!used.count(e)) {
      used.insert(e);
      loop.push_back(e.first);
      const Index v = e.second;
      const Vec2 back = nodes[e.first] - nodes[v];
      // Outgoing edge whose counter-clockwise angle to the way back is smallest.
      Index best = kNone;
      double best_a = 10;
      auto [lo, hi] = out.equal_range(v);
      for (auto it = lo; it != hi; ++it) {
        if (used.count({v, it->second})) continue;
        const Vec2 d = nodes[it->second] - nodes[v];
        double a = std::atan2(cross(d, back), dot(d, back));
        if (a <= 0) a += 2 * M_PI;
        if (a < best_a) best_a = a, best = it->second;
      }
      if (best == kNone) break;
      e = {v, best};
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<std::vector<Index>> unmeshed_loops(const std::vector<Vec2>& nodes,
                                               const std::vector<std::vector<Index>>& boundary,
                                               const std::vector<Quad>& quads) {
  return trace_loops(nodes, unmeshed_edges(nodes, boundary, quads));
}

}  // namespace ila::front2d
