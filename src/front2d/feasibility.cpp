#include "front2d/feasibility.hpp"

#include <algorithm>
#include <cmath>

#include "fuzzy/quad_shape.hpp"
#include "geometry/predicates.hpp"

namespace ila::front2d {
namespace {
bool is_consumed(Index s, const std::array<Index, 4>& consumed) {
  return std::find(consumed.begin(), consumed.end(), s) != consumed.end();
}
}  // namespace

bool feasible(const Front& front, const LocalInfo& li, const ElementCheck& e) {
  const auto& q = e.q;
  for (int i = 0; i < 4; ++i)
    if (geom::orient2d(q[i], q[(i + 1) % 4], q[(i + 2) % 4]) <= 0) return false;  // not convex
  if (fuzzy::quad_scaled_jacobian(q) < kMinScaledJacobian) return false;
  // Bounding box of the element: a front segment whose box misses it can neither cross the new
  // edges nor lie inside (exact predicates are only needed for the few that overlap).
  Vec2 lo = q[0], hi = q[0];
  for (const Vec2& p : q) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  for (Index s : li.nearby) {
    if (!front[s].alive) continue;
    const Vec2 a = front.pos(s), b = front.pos(front[s].next);
    if (std::max(a.x, b.x) < lo.x || std::min(a.x, b.x) > hi.x || std::max(a.y, b.y) < lo.y ||
        std::min(a.y, b.y) > hi.y)
      continue;
    if (is_consumed(s, e.consumed)) continue;
    for (int i = 0; i < 4; ++i) {
      if (!(e.new_edges >> i & 1u)) continue;
      if (geom::segments_conflict(q[i], q[(i + 1) % 4], a, b)) return false;
    }
    // A front node strictly inside the element: it would swallow part of the front. A segment
    // whose ends both lie on the element's boundary (e.g. a diagonal) is covered by it when its
    // midpoint is inside.
    if (geom::strictly_inside_convex_quad(a, q[0], q[1], q[2], q[3])) return false;
    if (geom::strictly_inside_convex_quad(0.5 * (a + b), q[0], q[1], q[2], q[3])) return false;
  }
  return true;
}

OpenSegments open_segments(const Front& front, const LocalInfo& li,
                           const std::array<Index, 4>& consumed) {
  OpenSegments o;
  o.segs.reserve(li.nearby.size());
  for (Index s : li.nearby) {
    if (!front[s].alive || is_consumed(s, consumed)) continue;
    const Vec2 a = front.pos(s), b = front.pos(front[s].next);
    o.segs.push_back(
        {a, b, {std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}});
  }
  return o;
}

double clearance(const OpenSegments& open, Vec2 p, double limit) {
  double d2 = limit * limit;
  for (const OpenSegments::Seg& s : open.segs) {
    // The distance to the segment's bounding box is a lower bound: skip when it cannot win.
    const double dx = std::max({s.lo.x - p.x, p.x - s.hi.x, 0.0});
    const double dy = std::max({s.lo.y - p.y, p.y - s.hi.y, 0.0});
    if (dx * dx + dy * dy >= d2) continue;
    d2 = std::min(d2, geom::dist2_point_segment(p, s.a, s.b));
  }
  return std::min(limit, std::sqrt(d2));
}

double front_angle(Vec2 prev, Vec2 at, Vec2 next) {
  const Vec2 a = next - at, b = prev - at;
  double t = std::atan2(cross(a, b), dot(a, b));
  if (t <= 0) t += 2 * M_PI;
  return t;
}

}  // namespace ila::front2d
