// Unit tests of the 2-D mesher's modules: categories, exact predicates, bucket grid, fuzzy grid
// search, each pattern on a tiny front where it must apply, closure templates, the subdivision
// closure and refinement.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

#include "domains.hpp"
#include "front2d/categories.hpp"
#include "front2d/closure.hpp"
#include "front2d/front.hpp"
#include "front2d/front_update.hpp"
#include "front2d/local_info.hpp"
#include "front2d/outcome.hpp"
#include "front2d/patterns.hpp"
#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/bucket_grid.hpp"
#include "geometry/predicates.hpp"
#include "ila/fields.hpp"
#include "ila/refine.hpp"

using namespace ila;

TEST(Categories, Table1Bands) {
  EXPECT_EQ(categorise(30), Category::Sharp);
  EXPECT_EQ(categorise(45), Category::C1);
  EXPECT_EQ(categorise(105), Category::C1);
  EXPECT_EQ(categorise(106), Category::C12);
  EXPECT_EQ(categorise(155), Category::C12);
  EXPECT_EQ(categorise(180), Category::C2);
  EXPECT_EQ(categorise(250), Category::C3);
  EXPECT_EQ(categorise(330), Category::C4);
  EXPECT_EQ(divisions(Category::C3), 3);
}

TEST(Predicates, Orient2dIsExactNearCollinear) {
  // Points on the line y = x, perturbed by single ulps: the filter cannot decide, the exact
  // fallback must give the true sign.
  const Vec2 a{12, 12}, b{24, 24};
  const double e = std::ldexp(1.0, -52);
  EXPECT_EQ(geom::orient2d(a, b, {0.5, 0.5}), 0);
  EXPECT_EQ(geom::orient2d(a, b, {0.5, 0.5 + e}), 1);
  EXPECT_EQ(geom::orient2d(a, b, {0.5 + e, 0.5}), -1);
  EXPECT_TRUE(geom::segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(geom::segments_conflict({0, 0}, {1, 0}, {1, 0}, {1, 1}));  // shared end only
  EXPECT_TRUE(geom::segments_conflict({0, 0}, {2, 0}, {1, 0}, {3, 0}));   // collinear overlap
}

TEST(BucketGrid, InsertQueryRemove) {
  geom::BucketGrid g({{0, 0}, {10, 10}}, 1.0);
  g.insert(3, geom::Rect::of({1, 1}, {2, 2}));
  g.insert(7, geom::Rect::of({8, 8}, {9, 9}));
  std::vector<std::int32_t> out;
  g.query({{0, 0}, {3, 3}}, out);
  EXPECT_EQ(out, std::vector<std::int32_t>{3});
  g.remove(3);
  g.query({{0, 0}, {3, 3}}, out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(g.contains(7));
}

TEST(GridSearch, FindsTheMaximumAndIgnoresThreadCount) {
  auto score = [](Vec2 p) {
    return std::exp(-((p.x - 0.3) * (p.x - 0.3) + (p.y + 0.2) * (p.y + 0.2)));
  };
  fuzzy::LocalFrame f{{0, 0}, {1, 0}, {0, 1}};
  fuzzy::GridOptions go;
  go.grain = 8;
  std::optional<fuzzy::Placement> one, two;
  tbb::task_arena(1).execute([&] { one = fuzzy::grid_search(f, go, score); });
  tbb::task_arena(2).execute([&] { two = fuzzy::grid_search(f, go, score); });
  ASSERT_TRUE(one && two);
  EXPECT_NEAR(one->point.x, 0.3, 0.02);
  EXPECT_NEAR(one->point.y, -0.2, 0.02);
  EXPECT_EQ(one->point, two->point);
  // Infeasible points count as zero: the best feasible point is taken instead.
  auto feasible = [](Vec2 p) { return p.x < 0; };
  auto b = fuzzy::grid_search(f, go, score, feasible);
  ASSERT_TRUE(b);
  EXPECT_LT(b->point.x, 0);
}

TEST(QuadShape, RectangleOfTargetSizeScoresOne) {
  const std::array<Vec2, 4> sq = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  EXPECT_NEAR(fuzzy::quad_membership(sq, {1.0, 1.0, true}), 1.0, 1e-12);
  const std::array<Vec2, 4> thin = {{{0, 0}, {1, 0}, {1, 0.2}, {0, 0.2}}};
  // Aspect 0.2 makes the thin rectangle the ideal one.
  EXPECT_GT(fuzzy::quad_membership(thin, {1.0, 0.2, true}),
            fuzzy::quad_membership(sq, {1.0, 0.2, true}));
  const std::array<Vec2, 4> bow = {{{0, 0}, {1, 1}, {1, 0}, {0, 1}}};
  EXPECT_EQ(fuzzy::quad_membership(bow, {1.0, 1.0, true}), 0.0);
}

namespace {

/// A front over one loop of unit-spaced points and the plan made at loop vertex `at`.
struct TinyFront {
  std::vector<Vec2> nodes;
  std::unique_ptr<front2d::Front> front;
  explicit TinyFront(const std::vector<std::vector<Vec2>>& loops) {
    for (const auto& l : loops) nodes.insert(nodes.end(), l.begin(), l.end());
    front = std::make_unique<front2d::Front>(nodes, geom::Rect{{-20, -20}, {20, 20}}, 1.0);
    Index first = 0;
    for (const auto& l : loops) {
      std::vector<Index> ids;
      for (std::size_t i = 0; i < l.size(); ++i) ids.push_back(first + Index(i));
      front->add_loop(ids, 0);
      first += Index(l.size());
    }
  }
  front2d::Plan plan(Index at, double h = 1.0, const front2d::PlanParams& pp = {}) const {
    const Fields f = Fields::constant(h, {{-20, -20, 0}, {20, 20, 0}}, 2);
    const auto li = front2d::collect_local_info(*front, f, at, 3, 2.5);
    return front2d::plan_step(*front, li, pp);
  }
};

std::vector<Vec2> ring(const std::vector<Vec2>& corners) {
  return shapes::polygon_loop(corners, 1.0, 1).points;
}

/// An outcome of `d` with its boundary nodes only (no quads): what unframe / uncut start from.
front2d::Outcome boundary_only(const Domain2D& d) {
  front2d::Outcome o;
  for (const auto& l : d.loops) {
    o.boundary.emplace_back();
    for (const Vec2& p : l.points) {
      o.nodes.push_back(p);
      o.boundary.back().push_back(Index(o.nodes.size() - 1));
    }
  }
  return o;
}

/// The corner positions of quad q of an outcome.
std::array<Vec2, 4> corners(const front2d::Outcome& o, const Quad& q) {
  return {o.nodes[std::size_t(q[0])], o.nodes[std::size_t(q[1])], o.nodes[std::size_t(q[2])],
          o.nodes[std::size_t(q[3])]};
}

}  // namespace

TEST(Patterns, Pattern0ClosesALoopOfFour) {
  TinyFront t({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}});
  EXPECT_EQ(t.plan(0).kind, front2d::PlanKind::P0);
}

TEST(Patterns, Pattern1ClosesTwoC1Angles) {
  // A 3 x 1 strip: at (0,0) the previous corner (0,1) is also C1, so quad (1,1)(0,1)(0,0)(1,0).
  TinyFront t({ring({{0, 0}, {3, 0}, {3, 1}, {0, 1}})});
  const auto p = t.plan(0);
  EXPECT_EQ(p.kind, front2d::PlanKind::P1Prev);
  EXPECT_NEAR(fuzzy::quad_scaled_jacobian(p.quad), 1.0, 1e-12);
}

TEST(Patterns, Pattern2PlacesOneNodeOppositeACorner) {
  TinyFront t({ring({{0, 0}, {6, 0}, {6, 6}, {0, 6}})});
  const auto p = t.plan(0);
  ASSERT_EQ(p.kind, front2d::PlanKind::P2);
  EXPECT_NEAR(p.x.x, 1.0, 0.05);
  EXPECT_NEAR(p.x.y, 1.0, 0.05);
}

TEST(Patterns, Pattern2JoinsAnotherLoopAtTheIdealNode) {
  // Outer 3 x 3 square, hole [1,2]^2: at (0,0) the ideal node is the hole's corner (1,1).
  std::vector<Vec2> hole = {{1, 1}, {1, 2}, {2, 2}, {2, 1}};
  TinyFront t({ring({{0, 0}, {3, 0}, {3, 3}, {0, 3}}), hole});
  const auto p = t.plan(0);
  EXPECT_EQ(p.kind, front2d::PlanKind::P2Seam);
  EXPECT_EQ(p.quad[3], (Vec2{1, 1}));
}

TEST(Patterns, Pattern3DividesAFlatAngle) {
  // A regular 16-gon: every angle is 157.5 deg (C2), so the angle at the place is divided.
  std::vector<Vec2> poly;
  for (int i = 0; i < 16; ++i)
    poly.push_back({3 * std::cos(2 * M_PI * i / 16), 3 * std::sin(2 * M_PI * i / 16)});
  TinyFront t({poly});
  const auto p = t.plan(0, 1.2);
  EXPECT_TRUE(p.kind == front2d::PlanKind::P3Next || p.kind == front2d::PlanKind::P3Prev);
  EXPECT_GT(fuzzy::quad_scaled_jacobian(p.quad), 0.5);
}

TEST(Patterns, Pattern0BridgesANarrowGap) {
  // A 6 x 6 square with a square hole 0.15 inside it, both with nodes at the integers: at (2,0)
  // (180 deg, C2) no pattern 3 node fits in the gap, so with bridges allowed the segment
  // (2,0) -> (3,0) and the hole's facing segment (3,0.15) -> (2,0.15) make one quad.
  const double g = 0.15, e = 6 - g;
  std::vector<Vec2> hole = {{g, g}, {g, 1}, {g, 2}, {g, 3}, {g, 4}, {g, 5}, {g, e}, {1, e},
                            {2, e}, {3, e}, {4, e}, {5, e}, {e, e}, {e, 5}, {e, 4}, {e, 3},
                            {e, 2}, {e, 1}, {e, g}, {5, g}, {4, g}, {3, g}, {2, g}, {1, g}};
  TinyFront t({ring({{0, 0}, {6, 0}, {6, 6}, {0, 6}}), hole});
  const Index at = 2;  // (2, 0)
  ASSERT_EQ(t.nodes[std::size_t(at)], (Vec2{2, 0}));
  EXPECT_EQ(t.plan(at).kind, front2d::PlanKind::None);  // bridges off: nothing fits
  front2d::PlanParams pp;
  pp.allow_bridges = true;
  const auto p = t.plan(at, 1.0, pp);
  ASSERT_EQ(p.kind, front2d::PlanKind::P0Bridge);
  EXPECT_EQ(p.quad[0], (Vec2{2, 0}));
  EXPECT_EQ(p.quad[1], (Vec2{3, 0}));
  EXPECT_EQ(p.quad[2], (Vec2{3, g}));
  EXPECT_EQ(p.quad[3], (Vec2{2, g}));
  EXPECT_EQ(front2d::pattern_number(p.kind), 0);
}

TEST(Closure, HexagonTemplate) {
  std::vector<Vec2> hex;
  for (int i = 0; i < 6; ++i) hex.push_back({std::cos(M_PI * i / 3), std::sin(M_PI * i / 3)});
  const auto f = front2d::close_hexagon(hex);
  ASSERT_TRUE(f);
  EXPECT_GT(f->min_sj, 0.5);
}

TEST(Closure, EvenLoopFillTilesAnLShape) {
  const auto loop = ring({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}});
  const auto f = front2d::fill_even_loop(loop);
  ASSERT_TRUE(f);
  EXPECT_GT(f->min_sj, 0.0);
}

TEST(Closure, SplittingFillsAZigzagStrip) {
  // A thin strip with zigzag sides (what is left where two fronts meet): the polygon of every
  // other vertex fills it only with SJ 0.23; splitting by diagonals gives a clean ladder.
  const std::vector<Vec2> zig = {{0, 0}, {1, 0.3}, {2, 0}, {3, 0.3}, {4, 0}, {5, 0.3}, {6, 0},
                                 {6, 1}, {5, 0.7}, {4, 1}, {3, 0.7}, {2, 1}, {1, 0.7}, {0, 1}};
  const auto f = front2d::fill_even_loop(zig);
  ASSERT_TRUE(f);
  EXPECT_GT(f->min_sj, 0.5);
}

TEST(Closure, RegionFillTilesASquareRing) {
  // A 4 x 4 square with a 2 x 2 square hole, sides split in two: 16 + 8 segments.
  const auto outer = ring({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  auto hole = ring({{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  std::reverse(hole.begin(), hole.end());  // holes run clockwise
  const auto f = front2d::fill_even_region({outer, hole});
  ASSERT_TRUE(f);
  EXPECT_GT(f->min_sj, 0.0);
  double area = 0;
  auto at = [&](int k) {
    const int n = int(outer.size() + hole.size());
    if (k < int(outer.size())) return outer[std::size_t(k)];
    if (k < n) return hole[std::size_t(k) - outer.size()];
    return f->new_points[std::size_t(k - n)];
  };
  for (const auto& q : f->quads) area += 0.5 * cross(at(q[2]) - at(q[0]), at(q[3]) - at(q[1]));
  EXPECT_NEAR(area, 12.0, 1e-12);
  // An odd hole loop cannot be coarsened: no fill.
  hole.pop_back();
  EXPECT_FALSE(front2d::fill_even_region({outer, hole}));
}

TEST(Closure, WindowFrameFillsADart) {
  // A 4-loop with a reflex corner: no single quad, but the window frame works.
  const std::vector<Vec2> dart = {{0, 0}, {2, 1}, {4, 0}, {2, 3}};
  const auto f = front2d::fill_even_loop(dart);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->quads.size(), 5u);
  EXPECT_GT(f->min_sj, 0.0);
}

TEST(SubdivisionClosure, KeepsTheBoundaryAndTilesTheDomain) {
  // The coarse pass made nothing: the whole coarse loop is left over, triangulated and split.
  const Domain2D d = shapes::plate_with_hole(6, 1.2, 0.5);
  const Domain2D c = front2d::coarsen(d);
  front2d::Outcome o;
  for (const auto& l : c.loops) {
    std::vector<Index> ids;
    for (const Vec2& p : l.points) {
      o.nodes.push_back(p);
      ids.push_back(Index(o.nodes.size() - 1));
    }
    o.boundary.push_back(ids);
    o.leftover.push_back(ids);
  }
  const auto out = front2d::subdivide_coarse(d, o);
  double area = 0;
  for (const Quad& q : out.quads) {
    const std::array<Vec2, 4> p = {out.nodes[std::size_t(q[0])], out.nodes[std::size_t(q[1])],
                                   out.nodes[std::size_t(q[2])], out.nodes[std::size_t(q[3])]};
    area += 0.5 * cross(p[2] - p[0], p[3] - p[1]);
  }
  EXPECT_NEAR(area, domain_area(d), 1e-9 * domain_area(d));
  ASSERT_EQ(out.boundary.size(), d.loops.size());
  for (std::size_t l = 0; l < d.loops.size(); ++l)
    for (std::size_t i = 0; i < d.loops[l].points.size(); ++i)
      EXPECT_EQ(out.nodes[std::size_t(out.boundary[l][i])], d.loops[l].points[i]);
}

TEST(FrontUpdate, SpikesAreRemoved) {
  // A loop 0 1 2 3 4 3' 5 running out from node 3 to node 4 and back (the sub-loop sewn shut):
  // the spike 3 -> 4 -> 3 goes, the loop 0 1 2 3 5 stays, and the validator saw it before.
  std::vector<Vec2> nodes = {{0, 0}, {3, 0}, {3, 2}, {1.5, 2}, {1.5, 3}, {0, 2}};
  front2d::Front f(nodes, geom::Rect{{-5, -5}, {5, 5}}, 1.0);
  const Index first = f.add_loop({0, 1, 2, 3, 4, 3, 5}, 0);
  EXPECT_NE(f.validate().find("spike"), std::string::npos) << f.validate();
  std::vector<Index> around;
  for (Index v = 0; v < f.capacity(); ++v) around.push_back(v);
  std::vector<Index> touched;
  EXPECT_EQ(front2d::remove_spikes(f, around, touched), 1);
  EXPECT_EQ(f.validate(), "");
  EXPECT_EQ(f.size(), 5u);
  EXPECT_EQ(f.loop_length(first), 5u);
  for (Index v = 0; v < f.capacity(); ++v)
    if (f[v].alive) {
      EXPECT_NE(f[v].node, 4);
    }
  // A plain loop of 2 is left to the closure.
  std::vector<Vec2> two = {{0, 0}, {1, 0}};
  front2d::Front g(two, geom::Rect{{-5, -5}, {5, 5}}, 1.0);
  g.add_loop({0, 1}, 0);
  touched.clear();
  EXPECT_EQ(front2d::remove_spikes(g, {0, 1}, touched), 0);
}

TEST(SubdivisionClosure, FourSegmentHolesGetAFrame) {
  // Every other vertex of a 4-segment hole is 2 points: the hole is wrapped in 8 quads and
  // the frame's ring (12 segments, on a circle where it fits) stands in for it; unframe puts the
  // hole back.
  Domain2D d;
  d.source = "framed";
  d.loops.push_back(shapes::polygon_loop({{0, 0}, {8, 0}, {8, 8}, {0, 8}}, 1.0, 1));
  d.loops.push_back(shapes::polygon_loop({{4.5, 3.5}, {3.5, 3.5}, {3.5, 4.5}, {4.5, 4.5}}, 1.0, 5));
  ASSERT_EQ(d.loops[1].points.size(), 4u);
  const front2d::FramedHoles fr = front2d::frame_small_holes(d);
  ASSERT_EQ(fr.frames.size(), 1u);
  EXPECT_EQ(fr.domain.loops[1].points.size(), 12u);
  EXPECT_LT(signed_area(fr.domain.loops[1].points), 0);  // still a hole (clockwise)
  // The ring is the 3 x 3 frame's (scaled 3 times) put on a circle about the hole's centre.
  const double frame_area = domain_area(d) - domain_area(fr.domain);
  EXPECT_GT(frame_area, 6.0);
  EXPECT_LT(frame_area, 10.0);  // 12-gon of the mean ring radius 1.76: 8.27
  for (const Vec2& p : fr.domain.loops[1].points)
    EXPECT_NEAR(norm(p - Vec2{4, 4}), norm(fr.domain.loops[1].points[0] - Vec2{4, 4}), 1e-9);
  // An outcome of the framed domain with no quads: unframe adds the 8 frame quads (the area
  // between hole and ring) and the hole's 4 nodes, and makes loop 1 the hole again.
  front2d::Outcome o = boundary_only(fr.domain);
  front2d::unframe(fr, d, o);
  ASSERT_EQ(o.quads.size(), 8u);
  double area = 0;
  for (const Quad& q : o.quads) {
    const std::array<Vec2, 4> p = corners(o, q);
    EXPECT_GT(fuzzy::quad_scaled_jacobian(p), 0.4);  // corner cells 0.447, side cells 0.9+
    area += 0.5 * cross(p[2] - p[0], p[3] - p[1]);
  }
  EXPECT_NEAR(area, frame_area, 1e-9);
  ASSERT_EQ(o.boundary[1].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(o.nodes[std::size_t(o.boundary[1][i])], d.loops[1].points[i]);
  // No room (the hole next to the outer boundary): no frame.
  Domain2D tight = d;
  tight.loops[1] = shapes::polygon_loop({{1.2, 0.2}, {0.2, 0.2}, {0.2, 1.2}, {1.2, 1.2}}, 1.0, 5);
  EXPECT_TRUE(front2d::frame_small_holes(tight).frames.empty());
}

TEST(SubdivisionClosure, SmallHolesInACoarseFieldGetGradedRings) {
  // An 8-segment hole of radius 0.05 in a 10 x 10 plate of 1.25 segments: rings of 8 quads,
  // each 1 + 2 sin(pi/8) = 1.765 times the last, until the ring's segment would pass
  // 0.7 x 1.25: the hole's 0.0383 segments grow to 0.0383 x 1.765^5 = 0.65 in 5 rings.
  Domain2D d;
  d.source = "graded";
  d.loops.push_back(shapes::polygon_loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 1.25, 1));
  d.loops.push_back(shapes::circle_loop({3, 3}, 0.05, 8, true, 5));
  const front2d::FramedHoles fr = front2d::grade_small_holes(d);
  ASSERT_EQ(fr.frames.size(), 1u);
  const auto& f = fr.frames[0];
  EXPECT_EQ(f.ring, 8u);
  EXPECT_EQ(f.node.size(), 6u * 8u);  // outer ring, 4 inner rings, the hole
  EXPECT_EQ(f.quads.size(), 5u * 8u);
  const auto& ring = fr.domain.loops[1].points;
  ASSERT_EQ(ring.size(), 8u);
  EXPECT_LT(signed_area(ring), 0);  // still a hole
  const double seg = norm(ring[1] - ring[0]);
  EXPECT_LE(seg, 0.7 * 1.25);
  EXPECT_GT(seg, 0.7 * 1.25 / (1 + 2 * std::sin(M_PI / 8)));
  // unframe adds the 40 ring quads (about square: trapezoids of 67.5 / 112.5 degrees) that fill
  // the area between hole and ring, and makes loop 1 the hole again.
  front2d::Outcome o = boundary_only(fr.domain);
  front2d::unframe(fr, d, o);
  ASSERT_EQ(o.quads.size(), 40u);
  double area = 0;
  for (const Quad& q : o.quads) {
    const std::array<Vec2, 4> p = corners(o, q);
    EXPECT_NEAR(fuzzy::quad_scaled_jacobian(p), std::sin(67.5 * M_PI / 180), 1e-9);
    area += 0.5 * cross(p[2] - p[0], p[3] - p[1]);
  }
  EXPECT_NEAR(area, domain_area(d) - domain_area(fr.domain), 1e-9);
  ASSERT_EQ(o.boundary[1].size(), 8u);
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_EQ(o.nodes[std::size_t(o.boundary[1][i])], d.loops[1].points[i]);
  // Near the plate's edge the rings stop 1.5 of their segments short of it.
  Domain2D near = d;
  near.loops[1] = shapes::circle_loop({0.5, 3}, 0.05, 8, true, 5);
  const front2d::FramedHoles fn = front2d::grade_small_holes(near);
  ASSERT_EQ(fn.frames.size(), 1u);
  EXPECT_LT(fn.frames[0].quads.size(), 5u * 8u);
  for (const Vec2& p : fn.domain.loops[1].points) {
    EXPECT_GT(p.x, 1.5 * norm(fn.domain.loops[1].points[1] - fn.domain.loops[1].points[0]));
  }
  // A hole as fine as its surroundings gets no ring.
  Domain2D fine = d;
  fine.loops[0] = shapes::polygon_loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 0.05, 1);
  EXPECT_TRUE(front2d::grade_small_holes(fine).frames.empty());
}

TEST(SubdivisionClosure, SharpTipsAreCutOffByTheirOwnQuads) {
  // A 12-point star (radii 4 and 1.2, tips of 22.9 degrees): every tip moves to X on its
  // bisector; the notches stay. uncut puts the tips back with one quad each, p v q X, that has
  // right angles at p and q.
  Domain2D d;
  d.source = "star";
  BoundaryLoop star;
  for (int k = 0; k < 12; ++k) {
    const double a = M_PI * k / 6, r = k % 2 == 0 ? 4.0 : 1.2;
    star.points.push_back({r * std::cos(a), r * std::sin(a)});
    star.curve_tags.push_back(k + 1);
  }
  d.loops.push_back(star);
  const front2d::CutTips cut = front2d::cut_sharp_tips(d);
  ASSERT_EQ(cut.tips.size(), 6u);
  for (const auto& t : cut.tips) {
    EXPECT_EQ(t.vertex % 2, 0u);  // the tips, never two neighbours
    const Vec2 x = cut.domain.loops[0].points[t.vertex];
    EXPECT_LT(norm(x), 1.2);  // inside the notches' circle (0.92)
  }
  front2d::Outcome o = boundary_only(cut.domain);
  front2d::uncut(cut, o);
  ASSERT_EQ(o.quads.size(), 6u);
  double area = 0;
  for (const Quad& q : o.quads) {
    const std::array<Vec2, 4> p = corners(o, q);
    EXPECT_NEAR(fuzzy::quad_scaled_jacobian(p), std::sin(22.92 * M_PI / 180), 0.01);  // the tip
    EXPECT_NEAR(dot(p[0] - p[1], p[0] - p[3]) / 1e3, 0, 1e-9);  // right angle at p
    area += 0.5 * cross(p[2] - p[0], p[3] - p[1]);
  }
  EXPECT_NEAR(area, domain_area(d) - domain_area(cut.domain), 1e-9);
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_EQ(o.nodes[std::size_t(o.boundary[0][i])], d.loops[0].points[i]);
  // A square has no sharp corner.
  Domain2D sq;
  sq.loops.push_back(shapes::polygon_loop({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 1.0, 1));
  EXPECT_TRUE(front2d::cut_sharp_tips(sq).tips.empty());
}

TEST(SubdivisionClosure, AnAnnulusOfEqualLoopsIsMapped) {
  // Radii 3 and 2, 24 segments each, size 0.5: round(1 / 0.5) = 2 layers of 24 quads, every node
  // of the middle layer on radius 2.5 (the pairs are radial), every quad the same trapezoid.
  Domain2D d;
  d.source = "ring";
  d.loops.push_back(shapes::circle_loop({0, 0}, 3, 24, false, 1));
  d.loops.push_back(shapes::circle_loop({0, 0}, 2, 24, true, 2));
  const Fields f = Fields::constant(0.5, {{-4, -4, 0}, {4, 4, 0}}, 2);
  double worst = 0;
  const auto m = front2d::map_annulus(d, f, &worst);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->stats.mapped_layers, 2u);
  ASSERT_EQ(m->quads.size(), 48u);
  EXPECT_EQ(m->nodes.size(), 72u);
  for (std::size_t i = 48; i < 72; ++i) EXPECT_NEAR(norm(m->nodes[i]), 2.5, 1e-9);
  double area = 0;
  for (const Quad& q : m->quads) {
    const std::array<Vec2, 4> p = corners(*m, q);
    EXPECT_NEAR(fuzzy::quad_scaled_jacobian(p), worst, 1e-9);
    area += 0.5 * cross(p[2] - p[0], p[3] - p[1]);
  }
  EXPECT_NEAR(area, domain_area(d), 1e-9);
  // The boundary keeps the domain's loops, node for node.
  for (std::size_t l = 0; l < 2; ++l)
    for (std::size_t i = 0; i < 24; ++i)
      EXPECT_EQ(m->nodes[std::size_t(m->boundary[l][i])], d.loops[l].points[i]);
  // Unequal loops, or a hole far off centre (skewed quads): not mapped.
  Domain2D uneven = d;
  uneven.loops[1] = shapes::circle_loop({0, 0}, 2, 16, true, 2);
  EXPECT_FALSE(front2d::map_annulus(uneven, f).has_value());
  Domain2D off = d;
  off.loops[1] = shapes::circle_loop({1.2, 0}, 1.5, 24, true, 2);
  double skew = 1;
  EXPECT_FALSE(front2d::map_annulus(off, f, &skew).has_value());
  EXPECT_LT(skew, 0.7);
}

TEST(SubdivisionClosure, CoarseBoundariesThatCrossThemselvesAreFound) {
  // A comb of 1-wide teeth 4 tall, one segment per edge: every other vertex joins the teeth's
  // tops across the gaps and down to the base, crossing itself; the last resort must say so
  // instead of running the front on it (it made nodes far outside the domain).
  std::vector<Vec2> comb = {{0, 0}, {20, 0}, {20, 5}};
  for (int k = 0; k < 10; ++k) {
    const double x = 20 - 2 * k;
    comb.insert(comb.end(), {{x - 0.5, 5}, {x - 0.5, 1}, {x - 1.5, 1}, {x - 1.5, 5}});
  }
  comb.push_back({0, 5});
  Domain2D d;
  d.loops.push_back({comb, std::vector<int>(comb.size(), 1)});
  EXPECT_FALSE(front2d::boundary_crossing(d).has_value());
  EXPECT_TRUE(front2d::boundary_crossing(front2d::coarsen(d)).has_value());
  // A hole next to an edge: the coarse outer loop cuts through it.
  Domain2D plate;
  plate.loops.push_back(shapes::polygon_loop({{0, 0}, {30, 0}, {30, 2}, {0, 2}}, 3.0, 1));
  plate.loops.push_back(shapes::circle_loop({28.5, 1}, 0.5, 8, true, 5));
  EXPECT_FALSE(front2d::boundary_crossing(plate).has_value());
  // A plate and a hole well inside: neither crosses.
  Domain2D ok = shapes::plate_with_hole(10, 2, 0.5);
  EXPECT_FALSE(front2d::boundary_crossing(ok).has_value());
  EXPECT_FALSE(front2d::boundary_crossing(front2d::coarsen(ok)).has_value());
}

TEST(Refine, QuadsIntoFourHexesIntoEight) {
  Mesh m;
  m.kind = MeshKind::Planar;
  for (Vec3 p :
       {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}, Vec3{2, 1, 0}})
    m.add_node(p);
  m.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  m.segs = {{0, 1}};
  m.seg_tags = {7};
  const Mesh r = refine(m);
  EXPECT_EQ(r.quads.size(), 8u);
  EXPECT_EQ(r.nodes.size(), 15u);  // shared edge midpoint made once
  EXPECT_EQ(r.segs.size(), 2u);
  EXPECT_EQ(r.seg_tags, (std::vector<int>{7, 7}));
  Mesh h;
  h.kind = MeshKind::Volume;
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1},
                 Vec3{1, 0, 1}, Vec3{1, 1, 1}, Vec3{0, 1, 1}})
    h.add_node(p);
  h.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  const Mesh rh = refine(h);
  EXPECT_EQ(rh.hexes.size(), 8u);
  EXPECT_EQ(rh.nodes.size(), 27u);
}
