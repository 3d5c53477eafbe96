#include <gtest/gtest.h>

#include "ila/domain.hpp"

using namespace ila;

TEST(Polygon, SignedAreaOfUnitSquareIsOneCounterClockwise) {
  std::vector<Vec2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(signed_area(sq), 1.0);
  std::vector<Vec2> cw(sq.rbegin(), sq.rend());
  EXPECT_DOUBLE_EQ(signed_area(cw), -1.0);
}

TEST(Polygon, DomainAreaSubtractsHoles) {
  Domain2D d;
  d.loops.push_back({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {1, 1, 1, 1}});
  d.loops.push_back({{{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {2, 2, 2, 2}});
  EXPECT_DOUBLE_EQ(domain_area(d), 15.0);
}
