// Unit tests of the topological cleanup (src/front2d/cleanup.cpp) and the smoothing (smooth.cpp):
// each cleanup operation on a hand-made mesh where it must apply (a doublet, a swapped edge, a
// diamond), validity and boundary kept; smoothing and the repair of poor quads never lower the
// worst quad.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "domains.hpp"
#include "front2d/cleanup.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/fields.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

using namespace ila;

namespace {

/// n x n unit quads on [0, n]^2, counter-clockwise; boundary segments tagged 1..4 by side.
Mesh grid(int n) {
  Mesh m;
  m.kind = MeshKind::Planar;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.add_node({double(i), double(j), 0});
  auto id = [n](int i, int j) { return Index(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      m.quad_tags.push_back(1);
    }
  for (int i = 0; i < n; ++i) {
    m.segs.push_back({id(i, 0), id(i + 1, 0)});
    m.seg_tags.push_back(1);
    m.segs.push_back({id(n, i), id(n, i + 1)});
    m.seg_tags.push_back(2);
    m.segs.push_back({id(n - i, n), id(n - i - 1, n)});
    m.seg_tags.push_back(3);
    m.segs.push_back({id(0, n - i), id(0, n - i - 1)});
    m.seg_tags.push_back(4);
  }
  return m;
}

double min_sj(const Mesh& m) {
  double w = 1;
  for (const Quad& q : m.quads)
    w = std::min(w, fuzzy::quad_scaled_jacobian(
                        {xy(m.nodes[std::size_t(q[0])]), xy(m.nodes[std::size_t(q[1])]),
                         xy(m.nodes[std::size_t(q[2])]), xy(m.nodes[std::size_t(q[3])])}));
  return w;
}

/// Boundary segments as coordinate pairs with their tags (ids may be renumbered).
std::vector<std::pair<std::array<double, 4>, int>> boundary(const Mesh& m) {
  std::vector<std::pair<std::array<double, 4>, int>> b;
  for (std::size_t i = 0; i < m.segs.size(); ++i) {
    const Vec3 p = m.nodes[std::size_t(m.segs[i][0])], q = m.nodes[std::size_t(m.segs[i][1])];
    b.push_back({{p.x, p.y, q.x, q.y}, m.seg_tags[i]});
  }
  return b;
}

void expect_valid(const Mesh& m, std::size_t quads) {
  const QualityReport r = check_mesh(m);
  EXPECT_TRUE(r.valid) << (r.problems.empty() ? "" : r.problems.front());
  EXPECT_EQ(m.quads.size(), quads);
  EXPECT_EQ(m.quad_tags.size(), m.quads.size());
  EXPECT_NEAR(r.measure, 16.0, 1e-9);
}

}  // namespace

TEST(Cleanup, IdealValenceFromTheBoundaryAngle) {
  EXPECT_EQ(front2d::ideal_valence(M_PI / 2), 1);
  EXPECT_EQ(front2d::ideal_valence(M_PI), 2);
  EXPECT_EQ(front2d::ideal_valence(1.5 * M_PI), 3);
  EXPECT_EQ(front2d::ideal_valence(0.3), 1);
}

TEST(Cleanup, StructuredGridIsLeftAlone) {
  Mesh m = grid(4);
  const Mesh before = m;
  const CleanupStats s = cleanup_quads(m);
  EXPECT_EQ(s.doublets + s.collapses + s.swaps, 0u);
  EXPECT_EQ(s.deviation_before, 0u);
  EXPECT_EQ(m.quads, before.quads);
  EXPECT_EQ(m.nodes.size(), before.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    EXPECT_EQ(m.nodes[i].x, before.nodes[i].x);
    EXPECT_EQ(m.nodes[i].y, before.nodes[i].y);
  }
}

TEST(Cleanup, RemovesADoublet) {
  // Quad (1,1)-(2,2) of a 4 x 4 grid split through a node v inside it into two quads sharing
  // two edges: v has valence 2, one of its quads is inverted.
  Mesh m = grid(4);
  const auto b0 = boundary(m);
  const Index v = m.add_node({1.6, 1.4, 0});
  const Index p = 6, q = 7, r = 12, s = 11;  // (1,1), (2,1), (2,2), (1,2)
  std::size_t k = 0;
  while (m.quads[k] != Quad{p, q, r, s}) ++k;
  m.quads[k] = {v, p, q, r};
  m.quads.push_back({v, r, s, p});
  m.quad_tags.push_back(1);
  ASSERT_LE(min_sj(m), 0.0);
  ASSERT_EQ(irregular_vertices(m).size(), 3u);  // v (2), p and r (5)
  const CleanupStats st = cleanup_quads(m);
  EXPECT_EQ(st.doublets, 1u);
  EXPECT_LT(st.deviation_after, st.deviation_before);
  expect_valid(m, 16);
  EXPECT_GT(min_sj(m), 0.99);
  EXPECT_TRUE(irregular_vertices(m).empty());
  EXPECT_EQ(boundary(m), b0);
  EXPECT_EQ(m.nodes.size(), 25u);  // v removed
}

TEST(Cleanup, SwapRestoresARotatedEdge) {
  // Two side-by-side quads of a 4 x 4 grid re-split along the other diagonal of their hexagon:
  // the old edge ends get valence 3, the new diagonal's ends valence 5. Nudged to be valid.
  Mesh m = grid(4);
  const auto b0 = boundary(m);
  // Left quad (1,1)-(2,2), right quad (2,1)-(3,2); hexagon w=(2,2) a=(1,2) b=(1,1) u=(2,1)
  // c=(3,1) d=(3,2); new split along a-c.
  const Index w = 12, a = 11, b = 6, u = 7, c = 8, d = 13;
  for (Quad& q : m.quads) {
    if (q == Quad{6, 7, 12, 11}) q = {a, b, u, c};
    if (q == Quad{7, 8, 13, 12}) q = {c, d, w, a};
  }
  m.nodes[std::size_t(u)].y -= 0.2;
  m.nodes[std::size_t(w)].y += 0.2;
  const double sj0 = min_sj(m);
  ASSERT_GT(sj0, 0.0);
  ASSERT_EQ(irregular_vertices(m).size(), 4u);
  const CleanupStats st = cleanup_quads(m);
  EXPECT_GE(st.swaps, 1u);
  EXPECT_EQ(st.deviation_after, 0u);
  EXPECT_TRUE(irregular_vertices(m).empty());
  expect_valid(m, 16);
  EXPECT_GE(min_sj(m), sj0);
  EXPECT_EQ(boundary(m), b0);
}

TEST(Cleanup, CollapsesADiamond) {
  // Node (2,2) of a 4 x 4 grid split into x (west) and y (east) with a diamond quad (x,S,y,N)
  // between them: x, y valence 3, N, S valence 5. The collapse merges x and y again.
  Mesh m = grid(4);
  const auto b0 = boundary(m);
  const Index v = 12, N = 17, S = 7;
  const Index x = v, y = m.add_node({2.25, 2, 0});
  m.nodes[std::size_t(x)].x = 1.75;
  for (Quad& q : m.quads) {
    bool east = false;
    for (Index n : q) east |= m.nodes[std::size_t(n)].x > 2.5;
    if (east)
      for (Index& n : q)
        if (n == v) n = y;
  }
  m.quads.push_back({x, S, y, N});
  m.quad_tags.push_back(1);
  const double sj0 = min_sj(m);
  ASSERT_GT(sj0, 0.0);
  ASSERT_EQ(irregular_vertices(m).size(), 4u);
  const CleanupStats st = cleanup_quads(m);
  EXPECT_EQ(st.collapses, 1u);
  EXPECT_EQ(st.deviation_after, 0u);
  EXPECT_TRUE(irregular_vertices(m).empty());
  expect_valid(m, 16);
  EXPECT_GE(min_sj(m), sj0);
  EXPECT_GT(min_sj(m), 0.99);
  EXPECT_EQ(boundary(m), b0);
}

TEST(Cleanup, NeverLowersTheMinimumOnAMeshedPlate) {
  // The mesher's own output (cleanup off), then the cleanup: valid, boundary kept, deviation and
  // worst quad not worse.
  const Domain2D d = shapes::plate_with_hole(10, 2, 0.5);
  const Fields f = Fields::constant(0.5, bounding_box(d), 2);
  QuadOptions opt;
  opt.cleanup = false;
  Mesh m = mesh_quad(d, f, opt).mesh;
  const double sj0 = min_sj(m);
  const auto b0 = boundary(m);
  const std::size_t dev0 = front2d::valence_deviation(m);
  const CleanupStats st = cleanup_quads(m);
  EXPECT_EQ(st.deviation_before, dev0);
  EXPECT_LE(st.deviation_after, dev0);
  EXPECT_EQ(front2d::valence_deviation(m), st.deviation_after);
  EXPECT_GE(min_sj(m), sj0);
  EXPECT_TRUE(check_mesh(m).valid);
  EXPECT_EQ(boundary(m), b0);
}

TEST(Smooth, RaisesTheWorstQuadAndKeepsTheBoundary) {
  // A 6 x 6 grid with its interior nodes shaken (deterministically): smoothing must not lower the
  // minimum scaled Jacobian, must raise it here, and must not move a boundary node.
  Mesh m = grid(6);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const double x = m.nodes[v].x, y = m.nodes[v].y;
    if (x == 0 || y == 0 || x == 6 || y == 6) continue;
    m.nodes[v].x += 0.3 * std::sin(3.0 * double(v));
    m.nodes[v].y += 0.3 * std::cos(5.0 * double(v));
  }
  const Mesh before = m;
  const double sj0 = min_sj(m);
  ASSERT_GT(sj0, 0.0);
  ASSERT_LT(sj0, 0.8);
  EXPECT_GT(smooth_quads(m, 10), 0u);
  EXPECT_GE(min_sj(m), sj0);
  EXPECT_GT(min_sj(m), 0.95);
  EXPECT_EQ(m.quads, before.quads);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const double x = before.nodes[v].x, y = before.nodes[v].y;
    if (x == 0 || y == 0 || x == 6 || y == 6) {
      EXPECT_EQ(m.nodes[v].x, x);
      EXPECT_EQ(m.nodes[v].y, y);
    }
  }
}

TEST(Smooth, NeverLowersTheMinimumOnAMeshedPlate) {
  const Domain2D d = shapes::plate_with_hole(10, 2, 0.5);
  QuadOptions opt;
  Mesh m = mesh_quad(d, Fields::constant(0.5, bounding_box(d), 2), opt).mesh;
  const double sj0 = min_sj(m);
  smooth_quads(m, 5);
  EXPECT_GE(min_sj(m), sj0);
  EXPECT_GT(min_sj(m), 0.75);
  EXPECT_TRUE(check_mesh(m).valid);
}

TEST(Repair, MovesOnlyAroundPoorQuadsAndRaisesTheWorst) {
  // A 6 x 6 grid with one interior node pushed towards a corner of its quads: only the nodes of
  // the poor quads (and, from the second pass, their neighbours) may move; far nodes stay put.
  Mesh m = grid(6);
  const Index v = 2 * 7 + 2;  // node (2, 2)
  m.nodes[std::size_t(v)] = {2.45, 2.4, 0};
  const Mesh before = m;
  const double sj0 = min_sj(m);
  ASSERT_GT(sj0, 0.0);
  ASSERT_LT(sj0, 0.5);
  Mesh off = m;
  EXPECT_EQ(repair_quads(off, 0.0), 0u);  // nothing is below 0
  EXPECT_EQ(off.nodes, before.nodes);
  EXPECT_GT(repair_quads(m, 0.5), 0u);
  EXPECT_GE(min_sj(m), 0.5);
  EXPECT_EQ(m.quads, before.quads);
  for (std::size_t u = 0; u < m.nodes.size(); ++u) {
    const double x = before.nodes[u].x, y = before.nodes[u].y;
    // Outside the two rings around (2, 2) nothing moves (boundary included).
    if (std::fabs(x - 2) > 2.5 || std::fabs(y - 2) > 2.5 || x == 0 || y == 0 || x == 6 || y == 6) {
      EXPECT_EQ(m.nodes[u].x, x) << u;
      EXPECT_EQ(m.nodes[u].y, y) << u;
    }
  }
}

TEST(Repair, NeverLowersTheMinimumOnAMeshedPlate) {
  const Domain2D d = shapes::plate_with_hole(10, 2, 0.5);
  QuadOptions opt;
  opt.repair_below = 0;
  Mesh m = mesh_quad(d, Fields::constant(0.5, bounding_box(d), 2), opt).mesh;
  const double sj0 = min_sj(m);
  for (double below : {0.5, 0.8, 0.95}) {
    Mesh r = m;
    repair_quads(r, below);
    EXPECT_GE(min_sj(r), sj0) << below;
    EXPECT_TRUE(check_mesh(r).valid);
  }
  // The mesher's default runs it: its minimum is the repaired one.
  opt.repair_below = 0.8;
  const QuadResult res = mesh_quad(d, Fields::constant(0.5, bounding_box(d), 2), opt);
  EXPECT_EQ(res.stats.min_sj_before_repair, sj0);
  EXPECT_GE(min_sj(res.mesh), std::min(0.8, sj0 + 1e-3));
}

TEST(Cleanup, SplitsAValenceSixNode) {
  // Quad (1,1)-(2,2) of a 4 x 4 grid collapsed: its corners (1,1) and (2,2) merged at the centre
  // (valence 6), the other two corners left with valence 3. The split restores a regular grid.
  Mesh m = grid(4);
  const auto b0 = boundary(m);
  const Index x = 6, y = 12;
  m.nodes[std::size_t(x)] = {1.5, 1.5, 0};
  std::vector<Quad> quads;
  for (const Quad& q : m.quads) {
    if (q == Quad{6, 7, 12, 11}) continue;
    Quad r = q;
    for (Index& n : r)
      if (n == y) n = x;
    quads.push_back(r);
  }
  m.quads = quads;
  m.quad_tags.assign(quads.size(), 1);
  m.nodes.erase(m.nodes.begin() + y);  // drop the merged node, renumber
  for (Quad& q : m.quads)
    for (Index& n : q)
      if (n > y) --n;
  for (Seg& s : m.segs)
    for (Index& n : s)
      if (n > y) --n;
  const double sj0 = min_sj(m);
  ASSERT_GT(sj0, 0.0);
  ASSERT_EQ(irregular_vertices(m).size(), 3u);
  const CleanupStats st = cleanup_quads(m);
  EXPECT_GE(st.splits, 1u);
  EXPECT_EQ(st.deviation_after, 0u);
  EXPECT_TRUE(irregular_vertices(m).empty());
  expect_valid(m, 16);
  EXPECT_GE(min_sj(m), sj0);
  EXPECT_EQ(boundary(m), b0);
}

namespace {

/// The hexagon (0,0) (4,0) (5,1) (4,2) (0,2) (-1,1), all six nodes on the boundary, as two quads
/// split along the diagonal (0,0)-(4,2): both have a 26.6-degree corner (scaled Jacobian 0.447)
/// that no node move can mend.
Mesh poor_hexagon_pair() {
  Mesh m;
  m.kind = MeshKind::Planar;
  for (const Vec3& p :
       {Vec3{0, 0, 0}, Vec3{4, 0, 0}, Vec3{5, 1, 0}, Vec3{4, 2, 0}, Vec3{0, 2, 0}, Vec3{-1, 1, 0}})
    m.add_node(p);
  m.quads = {{0, 1, 2, 3}, {3, 4, 5, 0}};
  m.quad_tags = {1, 1};
  for (Index i = 0; i < 6; ++i) {
    m.segs.push_back({i, Index((i + 1) % 6)});
    m.seg_tags.push_back(1);
  }
  return m;
}

}  // namespace

TEST(Refill, ReFillsAPoorPairHeldByTheBoundary) {
  Mesh m = poor_hexagon_pair();
  const Mesh before = m;
  ASSERT_NEAR(min_sj(m), 0.447, 1e-3);
  EXPECT_EQ(repair_quads(m, 0.8), 0u);       // every node is on the boundary
  EXPECT_EQ(refill_poor_quads(m, 0.3), 0u);  // nothing below the threshold
  EXPECT_EQ(refill_poor_quads(m, 0.8), 1u);
  // The best template of the hexagon: 0.707 along the other long diagonal, more with a centre
  // node; either way well above the pair's 0.447.
  EXPECT_GE(min_sj(m), 0.7);
  for (std::size_t u = 0; u < before.nodes.size(); ++u) EXPECT_EQ(m.nodes[u], before.nodes[u]);
  EXPECT_EQ(m.segs, before.segs);
  QualityOptions qo;
  qo.expect_area = 10.0;  // 4 x 2 plus the two side triangles
  const QualityReport rep = check_mesh(m, qo);
  EXPECT_TRUE(rep.valid) << (rep.problems.empty() ? "" : rep.problems.front());
  // Nothing left to gain: a second call changes nothing.
  const Mesh after = m;
  EXPECT_EQ(refill_poor_quads(m, 0.8, 0.05), 0u);
  EXPECT_EQ(m.quads, after.quads);
}

// A coarse disk (a regular n-gon, each boundary node at 180 - 360/n degrees) meshed at about one
// element per boundary segment: the front leaves quads holding two boundary segments at one
// node, whose corner is the boundary's own angle (sin 162 deg = 0.31 for n = 20). The mirrored
// 32-gon (the loop started the other way, as a CAD cap seen from below) did the same at 0.195.
TEST(Refill, RemeshesTheFlatBoundaryCornersOfCoarseDisks) {
  struct Case {
    int n;        ///< polygon vertices on the circle of radius 3
    double size;  ///< target size
    bool mirror;  ///< y -> -y (the loop is reversed and starts elsewhere)
  };
  for (const Case c : {Case{20, 1.0, false}, Case{24, 0.8, false}, Case{32, 0.6, true}}) {
    Domain2D d;
    d.source = fmt::format("{}-gon at {}{}", c.n, c.size, c.mirror ? ", mirrored" : "");
    BoundaryLoop l;
    for (int k = 0; k < c.n; ++k) {
      const double t = 2 * M_PI * k / c.n;
      l.points.push_back({3 * std::cos(t), (c.mirror ? -3 : 3) * std::sin(t)});
      l.curve_tags.push_back(1);
    }
    if (c.mirror) std::reverse(l.points.begin(), l.points.end());
    d.loops.push_back(l);
    FieldsConfig cfg;
    cfg.size = {FieldSpec::Kind::Constant, c.size, {}, {}};
    const Fields f = Fields::from_boundary(d, cfg);
    QuadOptions off;
    off.remesh_flat_corners = false;
    const QuadResult without = mesh_quad(d, f, off);
    const QuadResult with = mesh_quad(d, f, QuadOptions{});
    const double w0 = check_mesh(without.mesh, {}).scaled_jacobian.min;
    const QualityReport rep = ila::test_support::expect_valid_cover(d, with.mesh);
    EXPECT_LT(w0, 0.35) << d.source << ": no flat corner left to mend (the test lost its point)";
    EXPECT_GT(with.stats.remeshed_patches, 0u) << d.source;
    EXPECT_GE(rep.scaled_jacobian.min, 0.75) << d.source;
    EXPECT_EQ(with.mesh.segs.size(), std::size_t(c.n)) << d.source << ": the boundary changed";
  }
}
