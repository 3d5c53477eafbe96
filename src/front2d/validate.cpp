#include "front2d/validate.hpp"

#include <array>
#include <cmath>

#include "front2d/outcome.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/predicates.hpp"
#include "ila/domain.hpp"

namespace ila::front2d {

namespace {

/// Every alive loop of the front as its front vertices, in order of their lowest id.
std::vector<std::vector<Index>> loops_of(const Front& f) {
  std::vector<std::vector<Index>> loops;
  std::vector<char> seen(std::size_t(f.capacity()), 0);
  for (Index v = 0; v < f.capacity(); ++v) {
    if (!f[v].alive || seen[std::size_t(v)]) continue;
    loops.emplace_back();
    Index g = v;
    do {
      loops.back().push_back(g);
      seen[std::size_t(g)] = 1;
      g = f[g].next;
    } while (g != v);
  }
  return loops;
}

}  // namespace

std::string check_state(const Front& front, const std::vector<Vec2>& nodes,
                        const std::vector<Quad>& quads, double domain_area) {
  if (const std::string p = front.validate(); !p.empty()) return "front invalid: " + p;
  // No two front segments cross (they may share end nodes).
  std::vector<Index> near;
  for (Index f = 0; f < front.capacity(); ++f) {
    if (!front[f].alive) continue;
    const Vec2 a = front.pos(f), b = front.pos(front[f].next);
    front.query(geom::Rect::of(a, b), near);
    for (Index g : near) {
      if (g <= f || !front[g].alive) continue;
      const Vec2 c = front.pos(g), d = front.pos(front[g].next);
      if (geom::segments_conflict(a, b, c, d) && !(a == d && b == c))
        return "front crosses itself near " + where(a);
    }
  }
  // The unmeshed region is on the left of every front segment: a point just left of the middle
  // of each loop's first segment has winding number 1 over all loops (an orphan clockwise loop -
  // a hole whose surroundings were filled over it - has 0; the area balance below cannot see
  // that, the overlap and the orphan cancel).
  const auto loops = loops_of(front);
  for (const auto& fv : loops) {
    const Vec2 a = front.pos(fv[0]), b = front.pos(front[fv[0]].next);
    const Vec2 p = 0.5 * (a + b) + 1e-6 * perp(b - a);
    int wind = 0;
    for (const auto& gv : loops)
      for (Index g : gv) {
        const Vec2 c = front.pos(g), d = front.pos(front[g].next);
        if (c.y <= p.y) {
          if (d.y > p.y && cross(d - c, p - c) > 0) ++wind;
        } else if (d.y <= p.y && cross(d - c, p - c) < 0) {
          --wind;
        }
      }
    if (wind != 1)
      return "the front does not bound the unmeshed region (winding " + std::to_string(wind) +
             " left of the segment at " + where(a) + ")";
  }
  // The front bounds exactly what is not meshed: loop areas + quad areas = domain area.
  double area = 0;
  for (const Quad& q : quads)
    area += 0.5 * cross(nodes[std::size_t(q[2])] - nodes[std::size_t(q[0])],
                        nodes[std::size_t(q[3])] - nodes[std::size_t(q[1])]);
  for (const auto& fv : loops) {
    std::vector<Vec2> pts;
    for (Index g : fv) pts.push_back(front.pos(g));
    area += signed_area(pts);
  }
  if (std::fabs(area - domain_area) > 1e-9 * std::fabs(domain_area))
    return "front and elements do not tile the domain (area " + std::to_string(area) +
           " != " + std::to_string(domain_area) + ")";
  if (quads.empty()) return {};
  const Quad& q = quads.back();
  const std::array<Vec2, 4> p = {nodes[std::size_t(q[0])], nodes[std::size_t(q[1])],
                                 nodes[std::size_t(q[2])], nodes[std::size_t(q[3])]};
  if (fuzzy::quad_scaled_jacobian(p) <= 0) return "inverted element made near " + where(p[0]);
  return {};
}

}  // namespace ila::front2d
