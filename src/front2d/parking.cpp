#include "front2d/parking.hpp"

#include <algorithm>

namespace ila::front2d {

geom::Rect attempt_region(const Front& front, const LocalInfo& li, Index f) {
  const Front& F = front;
  geom::Rect region = li.reach;
  for (Index g : li.chain) {
    region.add(F.pos(F[g].prev));
    region.add(F.pos(g));
    region.add(F.pos(F[g].next));
  }
  for (Index s : li.nearby) {
    region.add(F.pos(s));
    region.add(F.pos(F[s].next));
  }
  // try_collapse: the segments near the two sewn sides, and the whole loop when it is small.
  const Vec2 q2 = F.pos(F[F[f].next].next), r2 = F.pos(F[F[f].prev].prev);
  region.add(geom::Rect::of(q2, r2).grown(norm(q2 - r2) + 1e-9));
  std::size_t n = 1;
  for (Index g = F[f].next; g != f && n <= 66; g = F[g].next, ++n) region.add(F.pos(g));
  return region;
}

void ParkedPlaces::park(Index f, const geom::Rect& region) {
  grid_.remove(f);
  grid_.insert(f, region);
  list_.push_back(f);
  if (list_.size() > compact_at_) {  // drop ids no longer parked (amortised O(1) per park)
    std::size_t k = 0;
    for (Index g : list_)
      if (grid_.contains(g)) list_[k++] = g;
    list_.resize(k);
    std::sort(list_.begin(), list_.end());
    list_.erase(std::unique(list_.begin(), list_.end()), list_.end());
    compact_at_ = std::max<std::size_t>(64, 2 * list_.size());
  }
}

void ParkedPlaces::wake(const geom::Rect& r) {
  grid_.query(r, woken_);
  for (Index f : woken_) grid_.remove(f);
}

void ParkedPlaces::wake_all() {
  for (Index f : list_) grid_.remove(f);
  list_.clear();
}

}  // namespace ila::front2d
