#include "geometry/triangulate.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/predicates.hpp"

namespace ila::geom {
namespace {

/// True when segment p-q crosses no segment of the ring `ids` (other than at shared points).
bool visible(const std::vector<Vec2>& pts, const std::vector<int>& ring, int a, int b) {
  const Vec2 p = pts[std::size_t(a)], q = pts[std::size_t(b)];
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 r = pts[std::size_t(ring[i])], s = pts[std::size_t(ring[(i + 1) % n])];
    if (r == p || r == q || s == p || s == q) continue;
    if (segments_intersect(p, q, r, s)) return false;
  }
  return true;
}

double min_angle(Vec2 a, Vec2 b, Vec2 c) {
  double m = M_PI;
  const Vec2 p[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const Vec2 u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
    m = std::min(m, std::atan2(std::fabs(cross(u, v)), dot(u, v)));
  }
  return m;
}

}  // namespace

std::optional<std::vector<std::array<int, 3>>> triangulate(
    const std::vector<Vec2>& outer, const std::vector<std::vector<Vec2>>& holes) {
  std::vector<Vec2> pts = outer;
  std::vector<int> ring(outer.size());
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = int(i);
  // Join holes, rightmost first, each by a bridge from its rightmost vertex to a visible ring
  // vertex (the nearest one to its right that sees it).
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    double xmax = -INFINITY;
    for (const Vec2& p : holes[h]) xmax = std::max(xmax, p.x);
    order.push_back({-xmax, h});
  }
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> first(holes.size());
  for (std::size_t h = 0; h < holes.size(); ++h) {
    first[h] = pts.size();
    pts.insert(pts.end(), holes[h].begin(), holes[h].end());
  }
  for (const auto& [neg, h] : order) {
    (void)neg;
    const auto& hole = holes[h];
    std::size_t m = 0;
    for (std::size_t i = 1; i < hole.size(); ++i)
      if (hole[i].x > hole[m].x) m = i;
    const int hv = int(first[h] + m);
    int best = -1;
    double best_d = INFINITY;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const int r = ring[i];
      const double d = norm(pts[std::size_t(r)] - pts[std::size_t(hv)]);
      if (d >= best_d) continue;
      // The bridge must cross neither the ring nor any hole.
      if (!visible(pts, ring, hv, r)) continue;
      bool ok = true;
      for (std::size_t g = 0; g < holes.size() && ok; ++g) {
        std::vector<int> hr(holes[g].size());
        for (std::size_t k = 0; k < hr.size(); ++k) hr[k] = int(first[g] + k);
        ok = visible(pts, hr, hv, r);
      }
      if (ok) best_d = d, best = int(i);
    }
    if (best < 0) return std::nullopt;
    // ring: ... r, hole from m around back to m, r (duplicated), ...
    std::vector<int> ins;
    for (std::size_t k = 0; k <= hole.size(); ++k)
      ins.push_back(int(first[h] + (m + k) % hole.size()));
    ins.push_back(ring[std::size_t(best)]);
    ring.insert(ring.begin() + best + 1, ins.begin(), ins.end());
  }
  std::vector<std::array<int, 3>> tris;
  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    int best = -1;
    double best_q = -1;
    for (std::size_t i = 0; i < m; ++i) {
      const int a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
      const Vec2 A = pts[std::size_t(a)], B = pts[std::size_t(b)], C = pts[std::size_t(c)];
      if (orient2d(A, B, C) <= 0) continue;
      bool empty = true;
      for (std::size_t k = 0; k < m && empty; ++k) {
        const Vec2 q = pts[std::size_t(ring[k])];
        if (q == A || q == B || q == C) continue;
        if (orient2d(A, B, q) >= 0 && orient2d(B, C, q) >= 0 && orient2d(C, A, q) >= 0)
          empty = false;
      }
      if (!empty) continue;
      const double qv = min_angle(A, B, C);
      if (qv > best_q) best_q = qv, best = int(i);
    }
    if (best < 0) return std::nullopt;
    tris.push_back({ring[(std::size_t(best) + m - 1) % m], ring[std::size_t(best)],
                    ring[(std::size_t(best) + 1) % m]});
    ring.erase(ring.begin() + best);
  }
  if (ring.size() == 3) {
    if (orient2d(pts[std::size_t(ring[0])], pts[std::size_t(ring[1])], pts[std::size_t(ring[2])]) <=
        0)
      return std::nullopt;
    tris.push_back({ring[0], ring[1], ring[2]});
  }
  return tris;
}

}  // namespace ila::geom
