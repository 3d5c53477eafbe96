// The uniform background grid of the user fields and its (bi/tri)linear interpolation.
#include <algorithm>
#include <cmath>

#include "ila/error.hpp"
#include "ila/fields.hpp"

namespace ila {

namespace {
/// Upper bound on grid points, so that a typo in grid_cells cannot exhaust memory.
constexpr double kMaxGridPoints = 64.0 * 1024 * 1024;
}  // namespace

void GridField::setup(const Box& box, int cells, int dim) {
  if (cells < 1) throw InputError("fields: grid_cells must be at least 1");
  if (dim != 2 && dim != 3) throw InputError("fields: dimension must be 2 or 3");
  const double ext[3] = {box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
  double longest = std::max(ext[0], ext[1]);
  if (dim == 3) longest = std::max(longest, ext[2]);
  if (!std::isfinite(longest) || longest < 0) throw InputError("fields: invalid bounding box");
  // A degenerate box (a point) still gets a valid grid of unit spacing.
  step_ = longest > 0 ? longest / cells : 1.0;
  double total = 1;
  for (int a = 0; a < 3; ++a) {
    if (a == 2 && dim == 2) {
      n_[a] = 1;
      continue;
    }
    // Cells covering the extent (a small tolerance keeps exact multiples from adding a cell),
    // plus one cell of growth on each side.
    const double c = std::ceil(ext[a] / step_ - 1e-9);
    n_[a] = static_cast<int>(std::max(0.0, c)) + 3;
    total *= n_[a];
  }
  if (total > kMaxGridPoints) throw InputError("fields: background grid too large");
  origin_ = {box.lo.x - step_, box.lo.y - step_, dim == 3 ? box.lo.z - step_ : box.lo.z};
  values_.assign(static_cast<std::size_t>(total), 0.0);
}

double GridField::at(Vec3 p) const {
  if (values_.empty()) return 0;
  const double q[3] = {p.x, p.y, p.z};
  const double o[3] = {origin_.x, origin_.y, origin_.z};
  int i[3] = {0, 0, 0};
  double t[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    if (n_[a] < 2) continue;
    // Clamp to the grid, then split into cell index and local coordinate in [0, 1].
    double u = (q[a] - o[a]) / step_;
    if (!(u > 0)) u = 0;  // also maps NaN to the first cell
    const double umax = n_[a] - 1;
    if (u > umax) u = umax;
    int c = static_cast<int>(u);
    if (c > n_[a] - 2) c = n_[a] - 2;
    i[a] = c;
    t[a] = u - c;
  }
  const std::size_t sx = 1, sy = static_cast<std::size_t>(n_[0]),
                    sz = sy * static_cast<std::size_t>(n_[1]);
  const std::size_t base = i[0] * sx + i[1] * sy + i[2] * sz;
  const std::size_t dx = n_[0] > 1 ? sx : 0, dy = n_[1] > 1 ? sy : 0, dz = n_[2] > 1 ? sz : 0;
  auto lerp = [](double a, double b, double s) { return a + s * (b - a); };
  auto plane = [&](std::size_t b) {
    const double v0 = lerp(values_[b], values_[b + dx], t[0]);
    const double v1 = lerp(values_[b + dy], values_[b + dy + dx], t[0]);
    return lerp(v0, v1, t[1]);
  };
  if (dz == 0) return plane(base);
  return lerp(plane(base), plane(base + dz), t[2]);
}

double GridField::min_value() const {
  return values_.empty() ? 0.0 : *std::min_element(values_.begin(), values_.end());
}

double GridField::max_value() const {
  return values_.empty() ? 0.0 : *std::max_element(values_.begin(), values_.end());
}

}  // namespace ila
