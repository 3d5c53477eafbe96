// Element metrics on hand-made quads and hexes with known values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ila/quality.hpp"

using namespace ila;

namespace {

constexpr Vec3 kZ{0, 0, 1};
const double kSqrt3 = std::sqrt(3.0);

/// The unit cube's corners in Gmsh order, mapped by f.
template <class F>
HexCorners cube(F&& f) {
  const HexCorners c = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0},
                        Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{1, 1, 1}, Vec3{0, 1, 1}};
  HexCorners out;
  for (int i = 0; i < 8; ++i) out[i] = f(c[i]);
  return out;
}

/// Volume of a trilinear hex by 3x3x3 Gauss: an independent exact rule to compare with.
double volume_gauss3(const HexCorners& x) {
  const double g[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double w[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  const int ref[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  double vol = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) {
        const double p[3] = {g[a], g[b], g[c]};
        Vec3 d[3];
        for (int k = 0; k < 3; ++k)
          for (int n = 0; n < 8; ++n) {
            double s = 1;
            for (int j = 0; j < 3; ++j) {
              const double t = ref[n][j];
              s *= j == k ? 2 * t - 1 : t * p[j] + (1 - t) * (1 - p[j]);
            }
            d[k] = d[k] + s * x[n];
          }
        vol += w[a] * w[b] * w[c] * dot(d[0], cross(d[1], d[2]));
      }
  return vol;
}

}  // namespace

TEST(QualityQuad, UnitSquareIsPerfect) {
  const QuadCorners sq = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
  const QuadMetrics m = quad_metrics(sq, kZ);
  EXPECT_DOUBLE_EQ(m.scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(m.min_angle, 90.0);
  EXPECT_DOUBLE_EQ(m.max_angle, 90.0);
  EXPECT_DOUBLE_EQ(m.edge_ratio, 1.0);
  EXPECT_DOUBLE_EQ(m.skew, 0.0);
  EXPECT_DOUBLE_EQ(m.taper, 0.0);
  EXPECT_DOUBLE_EQ(m.area, 1.0);
}

TEST(QualityQuad, Rhombus60HasSjSin60) {
  const QuadCorners r = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1.5, kSqrt3 / 2, 0},
                         Vec3{0.5, kSqrt3 / 2, 0}};
  const QuadMetrics m = quad_metrics(r, kZ);
  EXPECT_NEAR(m.scaled_jacobian, std::sin(M_PI / 3), 1e-15);
  EXPECT_NEAR(m.min_angle, 60.0, 1e-12);
  EXPECT_NEAR(m.max_angle, 120.0, 1e-12);
  EXPECT_NEAR(m.edge_ratio, 1.0, 1e-15);
  EXPECT_NEAR(m.skew, 0.5, 1e-15);  // principal axes (2, 0) and (1, sqrt 3): cos 60
  EXPECT_NEAR(m.taper, 0.0, 1e-15);
  EXPECT_NEAR(m.area, kSqrt3 / 2, 1e-15);
}

TEST(QualityQuad, TrapezoidTaperAndAngles) {
  const QuadCorners t = {Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{1.5, 1, 0}, Vec3{0.5, 1, 0}};
  const QuadMetrics m = quad_metrics(t, kZ);
  EXPECT_NEAR(m.scaled_jacobian, 2 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(m.min_angle, std::atan2(1.0, 0.5) * 180 / M_PI, 1e-12);
  EXPECT_NEAR(m.max_angle, 180 - std::atan2(1.0, 0.5) * 180 / M_PI, 1e-12);
  EXPECT_NEAR(m.edge_ratio, 2.0, 1e-15);
  EXPECT_NEAR(m.taper, 0.5, 1e-15);  // |(-1, 0)| / min(|(3, 0)|, |(0, 2)|)
  EXPECT_NEAR(m.skew, 0.0, 1e-15);
  EXPECT_NEAR(m.area, 1.5, 1e-15);
}

TEST(QualityQuad, RectangleEdgeRatio) {
  const QuadCorners r = {Vec3{0, 0, 0}, Vec3{3, 0, 0}, Vec3{3, 1, 0}, Vec3{0, 1, 0}};
  const QuadMetrics m = quad_metrics(r, kZ);
  EXPECT_DOUBLE_EQ(m.scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(m.edge_ratio, 3.0);
  EXPECT_DOUBLE_EQ(m.taper, 0.0);
}

TEST(QualityQuad, ClockwiseQuadIsNegativeUnlessMeasuredWithMinusZ) {
  const QuadCorners cw = {Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}, Vec3{1, 0, 0}};
  EXPECT_DOUBLE_EQ(quad_scaled_jacobian(cw, kZ), -1.0);
  EXPECT_DOUBLE_EQ(quad_scaled_jacobian(cw, Vec3{0, 0, -1}), 1.0);
  const QuadMetrics m = quad_metrics(cw, kZ);
  EXPECT_DOUBLE_EQ(m.area, -1.0);
  EXPECT_DOUBLE_EQ(m.min_angle, 270.0);  // every corner counts as reflex
}

TEST(QualityQuad, DartHasOneReflexCorner) {
  const QuadCorners d = {Vec3{0, 0, 0}, Vec3{2, 1, 0}, Vec3{0, 2, 0}, Vec3{0.5, 1, 0}};
  const QuadMetrics m = quad_metrics(d, kZ);
  EXPECT_LT(m.scaled_jacobian, 0);
  EXPECT_NEAR(m.scaled_jacobian, -std::sin(2 * std::atan(2.0)), 1e-12);  // reflex corner at 3
  EXPECT_GT(m.max_angle, 180);
  EXPECT_NEAR(m.area, 1.5, 1e-15);  // half the diagonal cross product: still the true area
}

TEST(QualityQuad, DegenerateEdgeGivesInfiniteEdgeRatio) {
  const QuadCorners d = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
  const QuadMetrics m = quad_metrics(d, kZ);
  EXPECT_TRUE(std::isinf(m.edge_ratio));
  EXPECT_LE(m.scaled_jacobian, 0.0);  // the zero edge normalises to the zero vector
}

TEST(QualityQuad, SurfaceQuadMeasuredWithItsOwnNormal) {
  const QuadCorners s = {Vec3{0, 0, 0}, Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{1, 0, 0}};
  const Vec3 n = quad_normal(s);
  EXPECT_NEAR(n.y, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(quad_scaled_jacobian(s, n), 1.0);
  EXPECT_DOUBLE_EQ(quad_scaled_jacobian(s, kZ), 0.0);
  EXPECT_DOUBLE_EQ(quad_metrics(s, n).area, 1.0);
}

TEST(QualityHex, UnitCubeIsPerfect) {
  const HexMetrics m = hex_metrics(cube([](Vec3 p) { return p; }));
  EXPECT_DOUBLE_EQ(m.scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(m.edge_ratio, 1.0);
  EXPECT_NEAR(m.volume, 1.0, 1e-15);
}

TEST(QualityHex, BoxKeepsSjOneAndScalesVolume) {
  const HexMetrics m = hex_metrics(cube([](Vec3 p) { return Vec3{p.x, 2 * p.y, 3 * p.z}; }));
  EXPECT_DOUBLE_EQ(m.scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(m.edge_ratio, 3.0);
  EXPECT_NEAR(m.volume, 6.0, 1e-14);
}

TEST(QualityHex, ShearedHex) {
  const HexMetrics m = hex_metrics(cube([](Vec3 p) { return Vec3{p.x + 0.5 * p.z, p.y, p.z}; }));
  EXPECT_NEAR(m.scaled_jacobian, 1 / std::sqrt(1.25),
              1e-15);                 // det of (1,0,0), (0,1,0), (.5,0,1)/|.|
  EXPECT_NEAR(m.volume, 1.0, 1e-14);  // shear keeps volume
  EXPECT_NEAR(m.edge_ratio, std::sqrt(1.25), 1e-15);
}

TEST(QualityHex, InvertedHexIsNegative) {
  const HexMetrics m = hex_metrics(cube([](Vec3 p) { return Vec3{p.x, p.y, 1 - p.z}; }));
  EXPECT_DOUBLE_EQ(m.scaled_jacobian, -1.0);
  EXPECT_NEAR(m.volume, -1.0, 1e-15);
}

TEST(QualityHex, TrilinearVolumeIsExact) {
  // Move two corners so that faces are not planar: the volume is still integrated exactly.
  HexCorners x = cube([](Vec3 p) { return p; });
  x[6] = {1.3, 1.2, 1.5};
  x[1] = {1.1, -0.2, 0.1};
  EXPECT_NEAR(hex_volume(x), volume_gauss3(x), 1e-13);
  EXPECT_GT(hex_scaled_jacobian(x), 0.0);
  EXPECT_LT(hex_scaled_jacobian(x), 1.0);
}

TEST(QualityHex, CentreAxesCatchATwistTheCornersMiss) {
  // Corner SJ of a hex squashed flat in z is 0: the centre term must be 0 as well.
  const HexCorners x = cube([](Vec3 p) { return Vec3{p.x, p.y, 0.0}; });
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(x), 0.0);
  EXPECT_DOUBLE_EQ(hex_volume(x), 0.0);
}

TEST(QualitySurface, CubeSurfaceEnclosesItsVolume) {
  const std::vector<Vec3> nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::vector<Quad> faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  EXPECT_NEAR(enclosed_volume(nodes, faces), 1.0, 1e-15);
  std::vector<Vec3> moved = nodes;
  for (auto& p : moved) p = p + Vec3{10, -5, 3};
  EXPECT_NEAR(enclosed_volume(moved, faces), 1.0, 1e-12);
  for (auto& f : faces) std::swap(f[1], f[3]);
  EXPECT_NEAR(enclosed_volume(nodes, faces), -1.0, 1e-15);
}

TEST(QualityStats, PercentilesLikeNumpy) {
  const Stats s = statistics({4, 1, 3, 2, std::numeric_limits<double>::infinity(), NAN});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.p01, 1.03);  // numpy.percentile([1,2,3,4], 1)
  EXPECT_EQ(statistics({}).count, 0u);
}

TEST(QualityStats, HistogramBinsAndText) {
  const Histogram h = histogram({-0.5, 0.0, 0.05, 0.95, 1.0, 1.0, 2.0}, 0, 1, 10);
  ASSERT_EQ(h.counts.size(), 10u);
  EXPECT_EQ(h.below, 1u);
  EXPECT_EQ(h.above, 1u);
  EXPECT_EQ(h.counts[0], 2u);
  EXPECT_EQ(h.counts[9], 3u);  // 1.0 falls in the last, closed bin
  const std::string t = histogram_text(h, 30);
  EXPECT_NE(t.find("[0.90, 1.00]"), std::string::npos);
  EXPECT_NE(t.find(std::string(30, '#')), std::string::npos);
  EXPECT_NE(t.find("< 0.00"), std::string::npos);
}
