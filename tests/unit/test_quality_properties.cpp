// Properties of the metrics: invariance under similarity transforms, exact areas and volumes.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "ila/quality.hpp"

using namespace ila;

namespace {

/// A similarity transform: rotation about a unit axis, uniform scale, translation.
struct Similarity {
  Vec3 axis;     ///< unit rotation axis
  double angle;  ///< rotation angle (radians)
  double scale;  ///< uniform scale (> 0)
  Vec3 shift;    ///< translation
  /// Apply to p (Rodrigues' formula).
  Vec3 operator()(Vec3 p) const {
    const double c = std::cos(angle), s = std::sin(angle);
    const Vec3 r = c * p + s * cross(axis, p) + (1 - c) * dot(axis, p) * axis;
    return scale * r + shift;
  }
};

/// A number in [lo, hi] with 1/1000 steps.
rc::Gen<double> real(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1001),
                      [lo, hi](int k) { return lo + (hi - lo) * k / 1000.0; });
}

/// A random similarity; planar ones rotate about z only (so +z stays the normal).
Similarity gen_similarity(bool planar) {
  Vec3 axis{0, 0, 1};
  if (!planar) {
    axis = {*real(-1, 1), *real(-1, 1), *real(0.1, 1)};
    axis = (1 / norm(axis)) * axis;
  }
  return {axis, *real(0, 6.28), *real(0.01, 100),
          Vec3{*real(-50, 50), *real(-50, 50), planar ? 0.0 : *real(-50, 50)}};
}

/// Relative closeness.
bool near(double a, double b, double tol = 1e-9) {
  return std::abs(a - b) <= tol * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

}  // namespace

RC_GTEST_PROP(QualityProperty, QuadMetricsAreSimilarityInvariant, ()) {
  // A convex-ish quad: corners jittered around the unit square.
  QuadCorners x = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
  for (auto& p : x) p = p + Vec3{*real(-0.3, 0.3), *real(-0.3, 0.3), 0};
  const Similarity t = gen_similarity(true);
  QuadCorners y;
  for (int i = 0; i < 4; ++i) y[i] = t(x[i]);
  const QuadMetrics a = quad_metrics(x, {0, 0, 1}), b = quad_metrics(y, {0, 0, 1});
  RC_ASSERT(near(a.scaled_jacobian, b.scaled_jacobian));
  RC_ASSERT(near(a.min_angle, b.min_angle, 1e-7));
  RC_ASSERT(near(a.max_angle, b.max_angle, 1e-7));
  RC_ASSERT(near(a.edge_ratio, b.edge_ratio));
  RC_ASSERT(near(a.skew, b.skew, 1e-7));
  RC_ASSERT(near(a.taper, b.taper, 1e-7));
  RC_ASSERT(near(b.area, a.area * t.scale * t.scale));
  // On a surface the quad's own normal follows any rotation.
  const Similarity u = gen_similarity(false);
  QuadCorners z;
  for (int i = 0; i < 4; ++i) z[i] = u(x[i]);
  RC_ASSERT(near(quad_scaled_jacobian(z, quad_normal(z)), a.scaled_jacobian, 1e-7));
}

RC_GTEST_PROP(QualityProperty, ConvexQuadAreaIsTheShoelaceArea, ()) {
  QuadCorners x = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
  for (auto& p : x) p = p + Vec3{*real(-0.45, 0.45), *real(-0.45, 0.45), 0};
  double shoelace = 0;
  for (int i = 0; i < 4; ++i) shoelace += 0.5 * cross(xy(x[i]), xy(x[(i + 1) % 4]));
  RC_ASSERT(near(quad_metrics(x, {0, 0, 1}).area, shoelace, 1e-12));
  // Corner angles of a simple quad add up to 360 degrees when it is convex.
  const QuadMetrics m = quad_metrics(x, {0, 0, 1});
  if (m.scaled_jacobian > 0) {
    double sum = 0;
    for (int i = 0; i < 4; ++i) {
      const Vec3 a = x[(i + 1) % 4] - x[i], b = x[(i + 3) % 4] - x[i];
      sum += std::acos(dot(a, b) / (norm(a) * norm(b)));
    }
    RC_ASSERT(near(sum, 2 * M_PI, 1e-9));
    RC_ASSERT(m.min_angle <= 90 + 1e-9 && m.max_angle >= 90 - 1e-9);
  }
}

RC_GTEST_PROP(QualityProperty, HexMetricsAreSimilarityInvariant, ()) {
  HexCorners x = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0},
                  Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{1, 1, 1}, Vec3{0, 1, 1}};
  for (auto& p : x) p = p + Vec3{*real(-0.25, 0.25), *real(-0.25, 0.25), *real(-0.25, 0.25)};
  const Similarity t = gen_similarity(false);
  HexCorners y;
  for (int i = 0; i < 8; ++i) y[i] = t(x[i]);
  const HexMetrics a = hex_metrics(x), b = hex_metrics(y);
  RC_ASSERT(near(a.scaled_jacobian, b.scaled_jacobian, 1e-7));
  RC_ASSERT(near(a.edge_ratio, b.edge_ratio));
  RC_ASSERT(near(b.volume, a.volume * t.scale * t.scale * t.scale, 1e-9));
  // The volume is what its six bilinear faces enclose.
  std::vector<Vec3> nodes(x.begin(), x.end());
  std::vector<Quad> faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  RC_ASSERT(near(enclosed_volume(nodes, faces), a.volume, 1e-12));
}
