#include "geometry/bucket_grid.hpp"

#include <algorithm>
#include <cmath>

namespace ila::geom {

BucketGrid::BucketGrid(Rect extent, double cell) {
  const double w = std::max(extent.hi.x - extent.lo.x, 1e-300);
  const double h = std::max(extent.hi.y - extent.lo.y, 1e-300);
  // Cap the cell count (4M) so that a tiny cell on a huge extent cannot exhaust memory.
  cell = std::max(cell, std::sqrt(w * h / 4.0e6));
  if (!(cell > 0) || !std::isfinite(cell)) cell = std::max(w, h);
  nx_ = std::clamp(int(std::ceil(w / cell)), 1, 1 << 14);
  ny_ = std::clamp(int(std::ceil(h / cell)), 1, 1 << 14);
  inv_cell_ = 1.0 / cell;
  origin_ = extent.lo;
  head_.assign(std::size_t(nx_) * std::size_t(ny_), -1);
}

int BucketGrid::cx(double x) const {
  const double t = (x - origin_.x) * inv_cell_;
  if (!(t > 0)) return 0;
  return t >= nx_ ? nx_ - 1 : int(t);
}
int BucketGrid::cy(double y) const {
  const double t = (y - origin_.y) * inv_cell_;
  if (!(t > 0)) return 0;
  return t >= ny_ ? ny_ - 1 : int(t);
}

void BucketGrid::insert(std::int32_t id, Rect r) {
  if (std::size_t(id) >= span_.size()) span_.resize(std::size_t(id) + 1);
  const Span s{std::int16_t(cx(r.lo.x)), std::int16_t(cy(r.lo.y)), std::int16_t(cx(r.hi.x)),
               std::int16_t(cy(r.hi.y))};
  for (int j = s.y0; j <= s.y1; ++j)
    for (int i = s.x0; i <= s.x1; ++i) {
      std::int32_t e = free_;
      if (e >= 0) {
        free_ = entries_[std::size_t(e)].next;
      } else {
        e = std::int32_t(entries_.size());
        entries_.emplace_back();
      }
      std::int32_t& head = head_[std::size_t(j) * nx_ + i];
      entries_[std::size_t(e)] = {id, head};
      head = e;
    }
  span_[id] = s;
}

void BucketGrid::remove(std::int32_t id) {
  if (!contains(id)) return;
  const Span s = span_[id];
  for (int j = s.y0; j <= s.y1; ++j)
    for (int i = s.x0; i <= s.x1; ++i) {
      std::int32_t* link = &head_[std::size_t(j) * nx_ + i];
      while (*link >= 0 && entries_[std::size_t(*link)].id != id)
        link = &entries_[std::size_t(*link)].next;
      if (*link < 0) continue;
      const std::int32_t e = *link;
      *link = entries_[std::size_t(e)].next;
      entries_[std::size_t(e)] = {-1, free_};
      free_ = e;
    }
  span_[id].x0 = -1;
}

bool BucketGrid::stored_rect(std::int32_t id, Rect& out) const {
  if (!contains(id)) return false;
  const Span s = span_[id];
  const double c = 1.0 / inv_cell_;
  out = {{origin_.x + s.x0 * c, origin_.y + s.y0 * c},
         {origin_.x + (s.x1 + 1) * c, origin_.y + (s.y1 + 1) * c}};
  // Border cells also hold what was clamped into them from outside the extent.
  if (s.x0 == 0) out.lo.x = -INFINITY;
  if (s.y0 == 0) out.lo.y = -INFINITY;
  if (s.x1 == nx_ - 1) out.hi.x = INFINITY;
  if (s.y1 == ny_ - 1) out.hi.y = INFINITY;
  return true;
}

void BucketGrid::query(Rect r, std::vector<std::int32_t>& out) const {
  out.clear();
  const int x0 = cx(r.lo.x), x1 = cx(r.hi.x), y0 = cy(r.lo.y), y1 = cy(r.hi.y);
  for (int j = y0; j <= y1; ++j)
    for (int i = x0; i <= x1; ++i)
      for (std::int32_t e = head_[std::size_t(j) * nx_ + i]; e >= 0;
           e = entries_[std::size_t(e)].next)
        out.push_back(entries_[std::size_t(e)].id);
  // Sorted (and each id once): what a caller sees does not depend on the order of insertion.
  std::sort(out.begin(), out.end());
  if (x0 != x1 || y0 != y1) out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace ila::geom
