// Property tests of the 2-D mesher on random domains: a valid all-quad mesh (or a clean error),
// quad areas summing to the domain's, and rotation of the input rotating the output.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <map>

#include "domains.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/error.hpp"
#include "ila/quad.hpp"

using namespace ila;

namespace {

/// Checks: every quad strictly valid, each edge used at most twice, total area = domain area.
void check_valid(const Domain2D& d, const Mesh& m) {
  double area = 0;
  std::map<std::pair<Index, Index>, int> edges;
  for (const Quad& q : m.quads) {
    std::array<Vec2, 4> p;
    for (int i = 0; i < 4; ++i) p[i] = xy(m.nodes[std::size_t(q[i])]);
    RC_ASSERT(fuzzy::quad_scaled_jacobian(p) > 0.0);
    area += 0.5 * cross(p[2] - p[0], p[3] - p[1]);
    for (int i = 0; i < 4; ++i) RC_ASSERT(++edges[std::minmax(q[i], q[(i + 1) % 4])] <= 2);
  }
  RC_ASSERT(std::fabs(area - domain_area(d)) < 1e-9 * std::max(1.0, domain_area(d)));
}

}  // namespace

RC_GTEST_PROP(QuadProperties, RandomDomainsGiveValidAllQuadMeshes, ()) {
  const auto radii = *rc::gen::container<std::vector<int>>(*rc::gen::inRange<std::size_t>(5, 14),
                                                           rc::gen::inRange(0, 9));
  const int holes = *rc::gen::inRange(0, 3);
  const double h = *rc::gen::element(0.6, 0.8, 1.0);
  const Domain2D d = shapes::star_with_holes(radii, holes, h);
  QuadOptions opt;
  try {
    const auto r = mesh_quad(d, Fields::constant(h, bounding_box(d), 2), opt);
    check_valid(d, r.mesh);
  } catch (const MeshingError& e) {
    RC_FAIL(std::string("meshing failed: ") + e.what());
  }
}

TEST(QuadProperties, RotatingTheInputRotatesTheOutput) {
  const Domain2D d = shapes::plate_with_hole(10, 2, 0.7);
  Domain2D r = d;  // rotated by 90 degrees: (x, y) -> (-y, x), exact in floating point
  for (auto& l : r.loops)
    for (auto& p : l.points) p = {-p.y, p.x};
  QuadOptions opt;
  const auto a = mesh_quad(d, Fields::constant(0.7, bounding_box(d), 2), opt);
  const auto b = mesh_quad(r, Fields::constant(0.7, bounding_box(r), 2), opt);
  ASSERT_EQ(a.mesh.quads.size(), b.mesh.quads.size());
  ASSERT_EQ(a.mesh.nodes.size(), b.mesh.nodes.size());
  for (std::size_t i = 0; i < a.mesh.nodes.size(); ++i) {
    EXPECT_NEAR(-a.mesh.nodes[i].y, b.mesh.nodes[i].x, 1e-9);
    EXPECT_NEAR(a.mesh.nodes[i].x, b.mesh.nodes[i].y, 1e-9);
  }
}

TEST(QuadProperties, SameOutputForOneAndTwoThreads) {
  const Domain2D d = shapes::plate_with_hole(10, 2, 0.5);
  QuadOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const Fields f = Fields::constant(0.5, bounding_box(d), 2);
  const auto a = mesh_quad(d, f, one), b = mesh_quad(d, f, two);
  ASSERT_EQ(a.mesh.quads, b.mesh.quads);
  for (std::size_t i = 0; i < a.mesh.nodes.size(); ++i) ASSERT_EQ(a.mesh.nodes[i], b.mesh.nodes[i]);
}
