// Polygon measures used by domain checks and tests.
#include "ila/domain.hpp"

namespace ila {

double signed_area(const std::vector<Vec2>& pts) {
  // Shoelace formula, centred on the first point to limit cancellation for far-off coordinates.
  double a = 0;
  const std::size_t n = pts.size();
  if (n < 3) return 0;
  const Vec2 o = pts[0];
  for (std::size_t i = 1; i + 1 < n; ++i) a += cross(pts[i] - o, pts[i + 1] - o);
  return 0.5 * a;
}

bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

bool point_in_domain(const Domain2D& d, Vec2 p) {
  if (d.loops.empty() || !point_in_polygon(d.loops[0].points, p)) return false;
  for (std::size_t l = 1; l < d.loops.size(); ++l)
    if (point_in_polygon(d.loops[l].points, p)) return false;
  return true;
}

double domain_area(const Domain2D& d) {
  double a = 0;
  for (const auto& l : d.loops) a += signed_area(l.points);  // holes are clockwise: negative
  return a;
}

}  // namespace ila
