#include "front2d/local_info.hpp"

#include <algorithm>
#include <cmath>

namespace ila::front2d {

LocalInfo collect_local_info(const Front& front, const Fields& fields, Index v, int k, double reach,
                             double size_scale) {
  LocalInfo li;
  li.v = v;
  k = std::max(k, 2);  // patterns look at least two vertices each way
  // Walk back k steps, then forward 2k: loops shorter than the chain simply repeat vertices.
  Index s = v;
  for (int i = 0; i < k; ++i) s = front[s].prev;
  li.chain.reserve(std::size_t(2 * k + 1));
  for (int i = 0; i <= 2 * k; ++i, s = front[s].next) {
    li.chain.push_back(s);
    li.angle_deg.push_back(front.angle(s) * 180.0 / M_PI);
    li.length.push_back(norm(front.pos(front[s].next) - front.pos(s)));
  }
  li.centre = k;
  const Vec2 p = front.pos(v);
  li.size = size_scale * fields.size(lift(p));
  li.aspect = fields.aspect(lift(p));
  // Every element a step can make lies within ~2 sizes of v (new nodes are placed within the
  // grid around the ideal point, existing corners are chain vertices 1-2 steps away).
  geom::Rect r{p, p};
  for (int o = -2; o <= 2; ++o) {
    const Vec2 q = front.pos(li.at(o));
    r.lo = {std::min(r.lo.x, q.x), std::min(r.lo.y, q.y)};
    r.hi = {std::max(r.hi.x, q.x), std::max(r.hi.y, q.y)};
  }
  const double h =
      std::max(li.size * std::max(li.aspect, 1.0),
               *std::max_element(li.length.begin() + k - 2, li.length.begin() + k + 2));
  li.reach = r.grown(reach * h);
  front.query(li.reach, li.nearby);
  return li;
}

}  // namespace ila::front2d
