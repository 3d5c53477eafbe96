#include "fuzzy/quad_shape.hpp"

#include <algorithm>
#include <cmath>

namespace ila::fuzzy {

double quad_membership(const std::array<Vec2, 4>& p, const ShapeTarget& t,
                       const MembershipWidths& w) {
  return quad_membership(p, t, w, Floor{});
}

double quad_membership(const std::array<Vec2, 4>& p, const ShapeTarget& t,
                       const MembershipWidths& w, const Floor& floor) {
  // The parameters are computed lazily so that a point below the floor stops before the corner
  // angles (4 atan2); their expressions and the order of the sum are those of the version that
  // computed every parameter up front, so the value is bit-for-bit the same.
  Vec2 e[4];
  double s[4];
  for (int i = 0; i < 4; ++i) {
    e[i] = p[(i + 1) % 4] - p[i];
    s[i] = norm(e[i]);
  }
  double cr[4], dt[4];
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = e[i], b = -1.0 * e[(i + 3) % 4];
    cr[i] = cross(a, b);
    dt[i] = dot(a, b);
    // Corner i (between e[i] and -e[i-1]) must turn left: atan2(c, d) > 0. That holds for any
    // c > 0; otherwise only atan2 itself says (signed zeros).
    if (!(cr[i] > 0) && std::atan2(cr[i], dt[i]) <= 0) return 0.0;
  }
  const double area = 0.5 * cross(p[2] - p[0], p[3] - p[1]);
  const double sqrt_area = area > 0 ? std::sqrt(area) : 0;
  if (sqrt_area <= 0) return 0.0;
  if (s[0] <= 0 || s[1] <= 0 || s[2] <= 0 || s[3] <= 0) return 0.0;
  const double l1 = norm(p[2] - p[0]), l2 = norm(p[3] - p[1]);
  const double diag_ratio = l2 > 0 ? l1 / l2 : 0;
  if (!(diag_ratio > 0)) return 0.0;
  if (floor.value > 0) {
    // Cheap lower bounds of the exponents, without log or atan2: |ln r| >= |r - 1| / max(r, 1)
    // and |theta - pi/2| >= |cos theta|. Most grid points far from the best stop here.
    double low = 0;
    auto ratio_low = [&low](double r, double width) {
      const double u = std::fabs(r - 1) / (std::max(r, 1.0) * width);
      low += u * u;
    };
    ratio_low(s[0] / s[2], w.opposite_edges);
    ratio_low(s[1] / s[3], w.opposite_edges);
    ratio_low(diag_ratio, w.diagonals);
    if (t.weight_size) {
      ratio_low(sqrt_area / (t.size * std::sqrt(t.aspect)), w.size);
      ratio_low(0.5 * (s[1] + s[3]) / (t.aspect * t.size), w.height);
    }
    ratio_low(0.5 * (s[0] / s[2] + s[1] / s[3]), w.mean_edge_ratio);
    ratio_low((s[0] + s[1]) / (s[2] + s[3]), w.sum_ratio);
    for (int i = 0; i < 4; ++i) {
      const double u = std::fabs(dt[i]) / (s[i] * s[(i + 3) % 4] * w.right_angle);
      low += u * u;
    }
    if (low > floor.max_exponent) return 0.0;
  }
  // Every membership is exp(-t^2), so the product is exp(-sum t^2): one exp per quad. The sum
  // only grows, so once it passes the floor's exponent the quad cannot reach the floor.
  double sum = 0;
  auto ratio = [&sum](double r, double width) {
    const double u = std::log(r) / width;
    sum += u * u;
  };
  // (a) ratios of opposite edges
  ratio(s[0] / s[2], w.opposite_edges);
  ratio(s[1] / s[3], w.opposite_edges);
  // (b) ratio of diagonals
  ratio(diag_ratio, w.diagonals);
  // (c) square root of area against the target (aspect-scaled) size
  if (t.weight_size) {
    ratio(sqrt_area / (t.size * std::sqrt(t.aspect)), w.size);
    // Height (sides S2, S4, across the front) against aspect * l0: the aspect-ratio control.
    ratio(0.5 * (s[1] + s[3]) / (t.aspect * t.size), w.height);
  }
  if (sum > floor.max_exponent) return 0.0;
  double theta[4];
  for (int i = 0; i < 4; ++i) theta[i] = std::atan2(cr[i], dt[i]);  // all in (0, pi] here
  // (d) ratios of opposite angles
  ratio(theta[0] / theta[2], w.opposite_angles);
  ratio(theta[1] / theta[3], w.opposite_angles);
  // (e) average of the ratios of opposite edges
  ratio(0.5 * (s[0] / s[2] + s[1] / s[3]), w.mean_edge_ratio);
  // (f) ratio of sums of adjacent edges
  ratio((s[0] + s[1]) / (s[2] + s[3]), w.sum_ratio);
  if (sum > floor.max_exponent) return 0.0;
  // Ours: every corner against a right angle. Corners fixed by the front are constant over the
  // grid and do not move the argmax; free corners are pulled towards 90 degrees (min angle).
  for (double th : theta) {
    const double d = (th - M_PI / 2) / w.right_angle;
    sum += d * d;
  }
  return std::exp(-sum);
}

double quad_scaled_jacobian(const std::array<Vec2, 4>& p) {
  // Corner i spans the sides e[i] = p[i+1] - p[i] and -e[i-1] = p[i-1] - p[i] (negation is
  // exact), so four lengths serve the eight the corners use.
  Vec2 e[4];
  double l[4];
  for (int i = 0; i < 4; ++i) {
    e[i] = p[(i + 1) % 4] - p[i];
    l[i] = norm(e[i]);
  }
  double sj = 1.0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 3) % 4;
    if (l[i] <= 0 || l[j] <= 0) return -1.0;
    sj = std::min(sj, cross(e[i], -1.0 * e[j]) / (l[i] * l[j]));
  }
  return sj;
}

}  // namespace ila::fuzzy
