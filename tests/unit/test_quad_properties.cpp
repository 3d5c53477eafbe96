// Property tests of the 2-D mesher on random domains: a valid all-quad mesh (or a clean error),
// quad areas summing to the domain's, and rotation of the input rotating the output.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <variant>

#include "domains.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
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
  // 21 x 21 = 441 grid points: above GridOptions::serial_up_to, so the search runs in parallel.
  one.grid_points = two.grid_points = 21;
  const Fields f = Fields::constant(0.5, bounding_box(d), 2);
  const auto a = mesh_quad(d, f, one), b = mesh_quad(d, f, two);
  ASSERT_EQ(a.mesh.quads, b.mesh.quads);
  for (std::size_t i = 0; i < a.mesh.nodes.size(); ++i) ASSERT_EQ(a.mesh.nodes[i], b.mesh.nodes[i]);
}

namespace {

/// Distance from p to segment ab.
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
  return norm(p - (a + t * d));
}

/// True when every point of `pts` is inside the polygon `poly` at least `margin` from its sides.
bool well_inside(const std::vector<Vec2>& pts, const std::vector<Vec2>& poly, double margin) {
  for (const Vec2& p : pts) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      const Vec2 a = poly[i], b = poly[j];
      if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
        in = !in;
      if (point_segment_distance(p, a, b) < margin) return false;
    }
    if (!in) return false;
  }
  return true;
}

}  // namespace

// Wider random domains than the star above: jittered corner angles, radii 4-10, up to four holes
// (circles or squares, split at 0.8-1.2 times the local size, >= 4 segments) anywhere they fit, and
// a size field graded along x (up to 2x across the domain) to which the boundary segments are only
// roughly matched.
RC_GTEST_PROP(QuadProperties, RandomGradedDomainsWithHolesGiveValidAllQuadMeshes, ()) {
  const int n = *rc::gen::inRange(3, 17);
  const auto radii = *rc::gen::container<std::vector<int>>(std::size_t(n), rc::gen::inRange(0, 13));
  const auto jitter =
      *rc::gen::container<std::vector<int>>(std::size_t(n), rc::gen::inRange(-3, 4));
  const double h = *rc::gen::element(0.4, 0.6, 0.8, 1.0);
  const double grade = *rc::gen::element(0.0, 0.5, 1.0);
  auto size_at = [&](Vec2 p) { return h * (1 + grade * (p.x + 10) / 20); };
  std::vector<Vec2> outer;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * (i + 0.1 * jitter[std::size_t(i)]) / n;
    const double r = 4.0 + 0.5 * radii[std::size_t(i)];
    outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  Domain2D d;
  d.source = "random-graded";
  {
    // Each side split at the field's size at its midpoint (polygon_loop evens the total).
    BoundaryLoop loop;
    int total = 0;
    std::vector<int> k(outer.size());
    for (std::size_t i = 0; i < outer.size(); ++i) {
      const Vec2 a = outer[i], b = outer[(i + 1) % outer.size()];
      k[i] = std::max(1, int(std::lround(norm(b - a) / size_at(0.5 * (a + b)))));
      total += k[i];
    }
    if (total % 2) ++k[0];
    for (std::size_t i = 0; i < outer.size(); ++i)
      for (int j = 0; j < k[i]; ++j) {
        const double t = double(j) / k[i];
        loop.points.push_back((1 - t) * outer[i] + t * outer[(i + 1) % outer.size()]);
        loop.curve_tags.push_back(1 + int(i));
      }
    d.loops.push_back(std::move(loop));
  }
  const int holes = *rc::gen::inRange(0, 7);    // tries; those that do not fit are dropped
  std::vector<std::pair<Vec2, double>> placed;  // centre, radius of the holes kept
  for (int k = 0; k < holes; ++k) {
    const Vec2 c{0.5 * *rc::gen::inRange(-7, 8), 0.5 * *rc::gen::inRange(-7, 8)};
    const double r = 0.5 + 0.25 * *rc::gen::inRange(0, 7);
    // Holes split at about the local size, as a CAD discretisation would (4 segments at least:
    // small holes get 4, the case the last resort must frame).
    const double hs = size_at(c) * (0.8 + 0.1 * *rc::gen::inRange(0, 5));
    const int m = std::max(4, 2 * int(std::lround(M_PI * r / hs)));
    const bool square = *rc::gen::arbitrary<bool>();
    bool fits = true;
    for (const auto& [c2, r2] : placed) fits &= norm(c - c2) > 1.5 * (r + r2) + h;
    BoundaryLoop hole;
    if (square) {
      const int side = std::max(1, int(std::lround(2 * r / hs)));
      const Vec2 corner[4] = {{c.x + r, c.y - r},
                              {c.x - r, c.y - r},
                              {c.x - r, c.y + r},
                              {c.x + r, c.y + r}};  // clockwise
      for (int s = 0; s < 4; ++s)
        for (int j = 0; j < side; ++j) {
          const double t = double(j) / side;
          hole.points.push_back((1 - t) * corner[s] + t * corner[(s + 1) % 4]);
          hole.curve_tags.push_back(100 + k);
        }
    } else {
      hole = shapes::circle_loop(c, r, m, true, 100 + k);
    }
    fits &= well_inside(hole.points, outer, size_at(c));
    if (!fits) continue;
    placed.push_back({c, r});
    d.loops.push_back(std::move(hole));
  }
  RC_TAG(placed.size());
  FieldsConfig cfg;
  cfg.size.kind = FieldSpec::Kind::Expression;
  cfg.size.expression = std::to_string(h) + "*(1+" + std::to_string(grade) + "*(x+10)/20)";
  const Box box = bounding_box(d);
  const Fields f = Fields::build(cfg, box, 2, RuleGeometry{}, h);
  if (const char* dump = std::getenv("ILA_PROPERTY_DUMP")) {
    // Debug aid: the domain as the JSON polygon format (every boundary point a corner), to
    // replay a counterexample through the CLI with --size-expr.
    std::ofstream o(dump);
    o.precision(17);
    auto pts = [&o](const BoundaryLoop& l) {
      o << "[";
      for (std::size_t i = 0; i < l.points.size(); ++i)
        o << (i ? "," : "") << "[" << l.points[i].x << "," << l.points[i].y << "]";
      o << "]";
    };
    o << "{\"outer\":";
    pts(d.loops[0]);
    o << ",\"holes\":[";
    for (std::size_t l = 1; l < d.loops.size(); ++l) {
      if (l > 1) o << ",";
      pts(d.loops[l]);
    }
    o << "]}\n";
    std::fprintf(stderr, "size expression: %s\n", cfg.size.expression.c_str());
  }
  QuadOptions opt;
  try {
    const auto r = mesh_quad(d, f, opt);
    check_valid(d, r.mesh);
  } catch (const MeshingError& e) {
    RC_FAIL(std::string("meshing failed: ") + e.what());
  }
}

// A place that failed is not tried again until the front changes within what its attempt reads
// (QuadMesher::park): the run must be exactly the one that retries every failure, on domains
// where places fail (every random domain with holes stalls somewhere at these sizes), and the
// validator (QuadOptions::validate) re-plans every skipped place to confirm that it still fails.
RC_GTEST_PROP(QuadProperties, SkippingUnchangedFailuresGivesTheSameRun, ()) {
  const auto radii = *rc::gen::container<std::vector<int>>(*rc::gen::inRange<std::size_t>(5, 14),
                                                           rc::gen::inRange(0, 9));
  const int holes = *rc::gen::inRange(0, 3);
  const double h = *rc::gen::element(0.4, 0.6, 0.8);
  const Domain2D d = shapes::star_with_holes(radii, holes, h);
  const Fields f = Fields::constant(h, bounding_box(d), 2);
  QuadOptions skip, retry;
  skip.validate = true;
  retry.skip_unchanged_failures = false;
  // The same run, or the same clean failure (a few of these domains defeat the mesher: that is
  // RandomDomainsGiveValidAllQuadMeshes' business, with its own sizes).
  auto run = [&](const QuadOptions& o) -> std::variant<QuadResult, std::string> {
    try {
      return mesh_quad(d, f, o);
    } catch (const MeshingError& e) {
      return std::string(e.what());
    }
  };
  const auto a = run(skip), b = run(retry);
  RC_ASSERT(a.index() == b.index());
  if (a.index() == 1) {
    RC_ASSERT(std::get<1>(a) == std::get<1>(b));
    RC_TAG("clean failure");
    return;
  }
  const auto &ra = std::get<0>(a), &rb = std::get<0>(b);
  RC_CLASSIFY(ra.stats.regenerations > 0, "regenerated");
  RC_ASSERT(ra.mesh.quads == rb.mesh.quads);
  RC_ASSERT(ra.mesh.nodes == rb.mesh.nodes);
  RC_ASSERT(ra.stats.regenerations == rb.stats.regenerations);
}
