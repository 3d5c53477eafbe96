#include "front2d/rebuild.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace ila::front2d {

std::vector<std::vector<Index>> unmeshed_loops(const std::vector<Vec2>& nodes,
                                               const std::vector<std::vector<Index>>& boundary,
                                               const std::vector<Quad>& quads) {
  // Directed edges of quads (counter-clockwise: the quad is on their left).
  std::set<std::pair<Index, Index>> qe;
  for (const Quad& q : quads)
    for (int i = 0; i < 4; ++i) qe.insert({q[i], q[(i + 1) % 4]});
  std::set<std::pair<Index, Index>> be;
  for (const auto& l : boundary)
    for (std::size_t i = 0; i < l.size(); ++i) be.insert({l[i], l[(i + 1) % l.size()]});
  // Region edges (region on the left): boundary edges no quad owns, and reversed quad edges
  // whose other side is neither a quad nor outside the domain.
  std::multimap<Index, Index> out;
  std::vector<std::pair<Index, Index>> edges;
  for (const auto& e : be)
    if (!qe.count(e)) edges.push_back(e);
  for (const auto& [a, b] : qe)
    if (!qe.count({b, a}) && !be.count({a, b}) && !be.count({b, a})) edges.push_back({b, a});
  std::sort(edges.begin(), edges.end());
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

}  // namespace ila::front2d
