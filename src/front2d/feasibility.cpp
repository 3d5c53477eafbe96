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
  for (Index s : li.nearby) {
    if (!front[s].alive || is_consumed(s, e.consumed)) continue;
    const Vec2 a = front.pos(s), b = front.pos(front[s].next);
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

double clearance(const Front& front, const LocalInfo& li, Vec2 p,
                 const std::array<Index, 4>& consumed) {
  double d2 = INFINITY;
  for (Index s : li.nearby) {
    if (!front[s].alive || is_consumed(s, consumed)) continue;
    d2 = std::min(d2, geom::dist2_point_segment(p, front.pos(s), front.pos(front[s].next)));
  }
  return std::sqrt(d2);
}

double front_angle(Vec2 prev, Vec2 at, Vec2 next) {
  const Vec2 a = next - at, b = prev - at;
  double t = std::atan2(cross(a, b), dot(a, b));
  if (t <= 0) t += 2 * M_PI;
  return t;
}

}  // namespace ila::front2d
