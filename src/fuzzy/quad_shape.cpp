#include "fuzzy/quad_shape.hpp"

#include <algorithm>
#include <cmath>

namespace ila::fuzzy {

QuadParameters quad_parameters(const std::array<Vec2, 4>& p) {
  QuadParameters q{};
  Vec2 e[4];
  for (int i = 0; i < 4; ++i) {
    e[i] = p[(i + 1) % 4] - p[i];
    q.s[i] = norm(e[i]);
  }
  q.convex = true;
  for (int i = 0; i < 4; ++i) {
    // Corner i between the outgoing side e[i] and the reversed incoming side -e[i-1].
    const Vec2 a = e[i], b = -1.0 * e[(i + 3) % 4];
    const double c = cross(a, b), d = dot(a, b);
    double t = std::atan2(c, d);
    if (t <= 0) {
      t += 2 * M_PI;
      q.convex = false;
    }
    q.theta[i] = t;
  }
  const double l1 = norm(p[2] - p[0]), l2 = norm(p[3] - p[1]);
  q.diag_ratio = l2 > 0 ? l1 / l2 : 0;
  const double area = 0.5 * cross(p[2] - p[0], p[3] - p[1]);
  q.sqrt_area = area > 0 ? std::sqrt(area) : 0;
  return q;
}

double quad_membership(const std::array<Vec2, 4>& p, const ShapeTarget& t,
                       const MembershipWidths& w) {
  const QuadParameters q = quad_parameters(p);
  if (!q.convex || q.sqrt_area <= 0) return 0.0;
  const double* s = q.s;
  if (s[0] <= 0 || s[1] <= 0 || s[2] <= 0 || s[3] <= 0) return 0.0;
  // Every membership is exp(-t^2), so the product is exp(-sum t^2): one exp per quad.
  double sum = 0;
  auto ratio = [&sum](double r, double width) {
    const double u = std::log(r) / width;
    sum += u * u;
  };
  // (a) ratios of opposite edges
  ratio(s[0] / s[2], w.opposite_edges);
  ratio(s[1] / s[3], w.opposite_edges);
  // (b) ratio of diagonals
  if (!(q.diag_ratio > 0)) return 0.0;
  ratio(q.diag_ratio, w.diagonals);
  // (c) square root of area against the target (aspect-scaled) size
  if (t.weight_size) {
    ratio(q.sqrt_area / (t.size * std::sqrt(t.aspect)), w.size);
    // Height (sides S2, S4, across the front) against aspect * l0: the aspect-ratio control.
    ratio(0.5 * (s[1] + s[3]) / (t.aspect * t.size), w.height);
  }
  // (d) ratios of opposite angles
  ratio(q.theta[0] / q.theta[2], w.opposite_angles);
  ratio(q.theta[1] / q.theta[3], w.opposite_angles);
  // (e) average of the ratios of opposite edges
  ratio(0.5 * (s[0] / s[2] + s[1] / s[3]), w.mean_edge_ratio);
  // (f) ratio of sums of adjacent edges
  ratio((s[0] + s[1]) / (s[2] + s[3]), w.sum_ratio);
  // Ours: every corner against a right angle. Corners fixed by the front are constant over the
  // grid and do not move the argmax; free corners are pulled towards 90 degrees (min angle).
  for (double th : q.theta) {
    const double d = (th - M_PI / 2) / w.right_angle;
    sum += d * d;
  }
  return std::exp(-sum);
}

double quad_scaled_jacobian(const std::array<Vec2, 4>& p) {
  double sj = 1.0;
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = p[(i + 1) % 4] - p[i], b = p[(i + 3) % 4] - p[i];
    const double la = norm(a), lb = norm(b);
    if (la <= 0 || lb <= 0) return -1.0;
    sj = std::min(sj, cross(a, b) / (la * lb));
  }
  return sj;
}

}  // namespace ila::fuzzy
