// Sharp input corners cut off by a quad of their own before the front runs again (outcome.hpp
// cut_sharp_tips): a stage between the front's failure and the last resort.
#include <cmath>

#include "front2d/feasibility.hpp"
#include "front2d/outcome.hpp"
#include "geometry/predicates.hpp"

namespace ila::front2d {

namespace {

/// Input corners sharper than this are cut (a 30-degree corner's quad keeps a scaled Jacobian
/// of 0.5; sharper ones are what the front could not take: star24's tips are 9.9 degrees).
constexpr double kMaxTipDeg = 30.0;
/// The corners the cut leaves at the tip's neighbours must stay wider than this, or the cut
/// only moves the sharp corner next door.
constexpr double kMinLeftDeg = 15.0;
/// The new node keeps this share of its distance to p and q away from every segment not at p
/// or q (those are kept off by the angles left there).
constexpr double kClearance = 0.25;

}  // namespace

CutTips cut_sharp_tips(const Domain2D& domain) {
  CutTips out;
  out.domain = domain;
  // New segments accepted so far (for the crossing test between cuts).
  std::vector<std::pair<Vec2, Vec2>> cuts;
  for (std::size_t l = 0; l < domain.loops.size(); ++l) {
    const auto& pts = domain.loops[l].points;
    const std::size_t n = pts.size();
    if (n < 6) continue;       // a 4-segment loop is one quad: nothing to cut off
    std::size_t last = n + 1;  // the previous cut vertex (never two neighbours)
    bool cut0 = false;         // vertex 0 was cut (then vertex n - 1 is its neighbour)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t ip = (i + n - 1) % n, in = (i + 1) % n;
      if (last == ip || (i + 1 == n && cut0)) continue;
      const Vec2 p = pts[ip], v = pts[i], q = pts[in];
      const double theta = front_angle(p, v, q);  // interior angle (the domain on the left)
      if (theta * 180 / M_PI >= kMaxTipDeg) continue;
      // X on the bisector, so that the quad p v q X has right angles at p and q for equal sides.
      const double side = std::min(norm(p - v), norm(q - v));
      const Vec2 a = (1.0 / norm(q - v)) * (q - v);
      const Vec2 dir{a.x * std::cos(theta / 2) - a.y * std::sin(theta / 2),
                     a.x * std::sin(theta / 2) + a.y * std::cos(theta / 2)};
      const Vec2 x = v + (side / std::cos(theta / 2)) * dir;
      if (!point_in_domain(domain, x)) continue;
      const Vec2 pp = pts[(i + n - 2) % n], qq = pts[(i + 2) % n];
      if (front_angle(pp, p, x) * 180 / M_PI < kMinLeftDeg ||
          front_angle(x, q, qq) * 180 / M_PI < kMinLeftDeg)
        continue;
      // The new sides p-X and X-q cross no segment and no earlier cut, and X keeps its distance.
      bool ok = true;
      const double near = std::min(norm(x - p), norm(x - q));
      const double clear2 = kClearance * kClearance * near * near;
      for (std::size_t m = 0; m < domain.loops.size() && ok; ++m) {
        const auto& o = domain.loops[m].points;
        for (std::size_t j = 0; j < o.size() && ok; ++j) {
          const Vec2 s = o[j], t = o[(j + 1) % o.size()];
          if (m == l && (j == ip || j == i)) continue;  // the two sides the cut removes
          const bool at_side = s == p || t == p || s == q || t == q;  // (the angle test's)
          if (!at_side && geom::dist2_point_segment(x, s, t) < clear2) ok = false;
          if (!(s == p || t == p) && geom::segments_intersect(p, x, s, t)) ok = false;
          if (!(s == q || t == q) && geom::segments_intersect(x, q, s, t)) ok = false;
        }
      }
      for (const auto& [s, t] : cuts) {
        if (!ok) break;
        if (!(s == p || t == p) && geom::segments_intersect(p, x, s, t)) ok = false;
        if (!(s == q || t == q) && geom::segments_intersect(x, q, s, t)) ok = false;
      }
      if (!ok) continue;
      out.tips.push_back({l, i, v});
      out.domain.loops[l].points[i] = x;
      cuts.emplace_back(p, x);
      cuts.emplace_back(x, q);
      last = i;
      cut0 = cut0 || i == 0;
    }
  }
  return out;
}

void uncut(const CutTips& cut, Outcome& o) {
  for (const auto& t : cut.tips) {
    auto& b = o.boundary[t.loop];
    const std::size_t n = b.size();
    const Index x = b[t.vertex], p = b[(t.vertex + n - 1) % n], q = b[(t.vertex + 1) % n];
    o.nodes.push_back(t.tip);
    const Index v = Index(o.nodes.size() - 1);
    o.quads.push_back({p, v, q, x});  // the domain lies left of p -> v -> q: counter-clockwise
    b[t.vertex] = v;
  }
}

}  // namespace ila::front2d
