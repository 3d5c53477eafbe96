// The floor of the fuzzy grid search (fuzzy::Floor): a bounded score may stop early below the
// score of a known feasible point, and the search must pick exactly the same point as without.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"

using namespace ila;

namespace {

/// A coordinate in [-2, 2] on a 1/64 lattice (exact, so shrinking stays readable).
rc::Gen<double> coordinate() {
  return rc::gen::map(rc::gen::inRange(-128, 129), [](int k) { return k / 64.0; });
}

/// A random quadrilateral: any shape (inverted, bow-tie and degenerate included), or a rectangle
/// jittered by at most 1/256, where every membership term is small and a floor is sharpest.
std::array<Vec2, 4> any_quad() {
  std::array<Vec2, 4> q;
  if (*rc::gen::arbitrary<bool>()) {
    for (Vec2& p : q) p = {*coordinate(), *coordinate()};
    return q;
  }
  const double w = *rc::gen::inRange(16, 129) / 64.0, h = *rc::gen::inRange(16, 129) / 64.0;
  q = {{{0, 0}, {w, 0}, {w, h}, {0, h}}};
  for (Vec2& p : q)
    p = p + Vec2{*rc::gen::inRange(-4, 5) / 1024.0, *rc::gen::inRange(-4, 5) / 1024.0};
  return q;
}

/// Verdict's scaled Jacobian of a quad as first written: eight side lengths.
double reference_scaled_jacobian(const std::array<Vec2, 4>& p) {
  double sj = 1.0;
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = p[(i + 1) % 4] - p[i], b = p[(i + 3) % 4] - p[i];
    const double la = norm(a), lb = norm(b);
    if (la <= 0 || lb <= 0) return -1.0;
    sj = std::min(sj, cross(a, b) / (la * lb));
  }
  return sj;
}

}  // namespace

RC_GTEST_PROP(FuzzyFloor, BoundedMembershipIsExactAtOrAboveTheFloorAndZeroOrExactBelow, ()) {
  const auto q = any_quad();
  const fuzzy::ShapeTarget t{0.25 + *rc::gen::inRange(0, 16) / 8.0,
                             0.2 + *rc::gen::inRange(0, 9) / 10.0, *rc::gen::arbitrary<bool>()};
  const double m = fuzzy::quad_membership(q, t);
  // No floor: bit-for-bit the unbounded value.
  RC_ASSERT(fuzzy::quad_membership(q, t, {}, fuzzy::Floor{}) == m);
  const double f = std::ldexp(*rc::gen::inRange(1, 1025) / 1024.0, -*rc::gen::inRange(0, 12));
  const double b = fuzzy::quad_membership(q, t, {}, fuzzy::Floor::of(f));
  if (m >= f)
    RC_ASSERT(b == m);
  else
    RC_ASSERT(b == m || b == 0.0);
  // A floor at or just under the value itself skips nothing.
  if (m > 0) {
    RC_ASSERT(fuzzy::quad_membership(q, t, {}, fuzzy::Floor::of(m)) == m);
    RC_ASSERT(fuzzy::quad_membership(q, t, {}, fuzzy::Floor::of(m * (1 - 0x1p-20))) == m);
  }
}

TEST(FuzzyFloor, FarQuadsStopAtTheFloor) {
  // A unit square against a target of size 1 scores 1; a 4 x 1 rectangle is far below 0.5.
  const std::array<Vec2, 4> sq = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const std::array<Vec2, 4> flat = {{{0, 0}, {4, 0}, {4, 1}, {0, 1}}};
  const fuzzy::ShapeTarget t{1.0, 1.0, true};
  EXPECT_EQ(fuzzy::quad_membership(sq, t, {}, fuzzy::Floor::of(0.5)),
            fuzzy::quad_membership(sq, t));
  EXPECT_GT(fuzzy::quad_membership(flat, t), 0.0);
  EXPECT_EQ(fuzzy::quad_membership(flat, t, {}, fuzzy::Floor::of(0.5)), 0.0);
}

RC_GTEST_PROP(FuzzyFloor, BoundedGridSearchPicksTheSamePoint, ()) {
  // A pattern-2-like step: corner p1 v n1, the new node X on the grid, infeasible on one side of a
  // random line (so the centre or the best point may be infeasible).
  const Vec2 v{*coordinate() / 4, *coordinate() / 4};
  const Vec2 p1 = v + Vec2{1 + *coordinate() / 4, *coordinate() / 4};
  const Vec2 n1 = v + Vec2{*coordinate() / 4, 1 + *coordinate() / 4};
  const fuzzy::ShapeTarget t{0.5 + *rc::gen::inRange(0, 12) / 8.0, 1.0, true};
  const Vec2 cut{*coordinate(), *coordinate()}, dir{*coordinate(), *coordinate()};
  auto feasible = [&](Vec2 x) { return cross(dir, x - cut) <= 0.0; };
  auto plain = [&](Vec2 x) { return fuzzy::quad_membership({p1, v, n1, x}, t); };
  auto bounded = [&](Vec2 x, const fuzzy::Floor& floor) {
    return fuzzy::quad_membership({p1, v, n1, x}, t, {}, floor);
  };
  const Vec2 ideal = p1 + n1 - v;
  const fuzzy::LocalFrame frame{ideal, {0.7, 0.1}, {-0.1, 0.7}};
  fuzzy::GridOptions go;
  go.points = 2 * *rc::gen::inRange(1, 8) + 1;
  const auto a = fuzzy::grid_search(frame, go, plain, feasible);
  const auto b = fuzzy::grid_search(frame, go, bounded, feasible);
  RC_ASSERT(bool(a) == bool(b));
  if (a) {
    RC_ASSERT(a->point == b->point);
    RC_ASSERT(a->score == b->score);
  }
}

RC_GTEST_PROP(FuzzyFloor, ScaledJacobianMatchesTheEightLengthFormula, ()) {
  const auto q = any_quad();
  const double a = fuzzy::quad_scaled_jacobian(q), b = reference_scaled_jacobian(q);
  RC_ASSERT(a == b || (std::isnan(a) && std::isnan(b)));
}
