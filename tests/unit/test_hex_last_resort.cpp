// The boundary-changing last resort of `ila hex --allow-boundary-change` (issue 4, part 9): the
// TetGen adapter (cavities left empty, errors reported, not thrown), the split of tets into
// hexes (conforming, valid, the new boundary on the old quads), and mesh_hex using it only
// where no strategy keeps the quads.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <string>

#include "front3d/tet_split.hpp"
#include "geometry/tetrahedralise.hpp"
#include "hex_shapes.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

using namespace ila;
using ila::shapes::lattice_box;

namespace {

Fields fields_of(double h) {
  return Fields::constant(h, Box{{-10, -10, -10}, {20, 20, 20}}, 3);
}

/// The union of two surfaces (nodes of b renumbered after a's).
Mesh merge(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const Index off = Index(m.nodes.size());
  m.nodes.insert(m.nodes.end(), b.nodes.begin(), b.nodes.end());
  for (Quad q : b.quads) {
    for (Index& v : q) v += off;
    m.quads.push_back(q);
  }
  m.normalise_tags();
  return m;
}

/// A unit-cube cavity at corner c (faces into the cavity: outward from the body).
Mesh cavity_at(Vec3 c) {
  Mesh m = lattice_box(1, 1, 1, [c](int i, int j, int k) {
    return Vec3{c.x + i, c.y + j, c.z + k};
  });
  for (Quad& q : m.quads) std::swap(q[1], q[3]);
  return m;
}

/// A 4 x 4 x 4 box with two unit-cube cavities: a body of three shells, which no sweep fills.
Mesh box_with_two_cavities() {
  const Mesh outer = lattice_box(4, 4, 4, [](int i, int j, int k) {
    return Vec3{double(i), double(j), double(k)};
  });
  return merge(merge(outer, cavity_at({0.5, 0.5, 1.5})), cavity_at({2.5, 2.5, 1.5}));
}

double tet_volume(const std::vector<Vec3>& x, const std::array<int, 4>& t) {
  const Vec3 a = x[std::size_t(t[0])];
  return dot(cross(x[std::size_t(t[1])] - a, x[std::size_t(t[2])] - a), x[std::size_t(t[3])] - a) /
         6;
}

/// Triangles (0, 1, 2), (0, 2, 3) of every quad.
std::vector<std::array<int, 3>> triangles_of(const Mesh& m) {
  std::vector<std::array<int, 3>> t;
  for (const Quad& q : m.quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

double quad_area(const std::vector<Vec3>& x, const Quad& q) {
  return 0.5 * norm(cross(x[q[2]] - x[q[0]], x[q[3]] - x[q[1]]));
}

}  // namespace

TEST(Tetrahedralise, FillsTheBodyAndLeavesItsCavitiesEmpty) {
  const Mesh s = box_with_two_cavities();
  const geom::Tetrahedralisation t = geom::tetrahedralise(s.nodes, triangles_of(s), 1.5);
  ASSERT_TRUE(t.error.empty()) << t.error;
  double v = 0;
  for (const auto& tet : t.tets) {
    EXPECT_GT(tet_volume(t.points, tet), 0);
    v += tet_volume(t.points, tet);
  }
  EXPECT_NEAR(v, 64 - 2, 1e-9);
  // The input points come first, unchanged (no Steiner point on the surface).
  for (std::size_t i = 0; i < s.nodes.size(); ++i) EXPECT_EQ(t.points[i], s.nodes[i]);
}

TEST(Tetrahedralise, ReportsAnInputItCannotTakeWithoutThrowing) {
  // Two triangles crossing each other: TetGen's error exit (which would crash the process it
  // runs in) ends only its child process, and the error is returned.
  const std::vector<Vec3> x = {{0, 0, 0},      {2, 0, 0},     {0, 2, 0},
                               {0.5, 0.5, -1}, {0.5, 0.5, 1}, {1.5, 1.5, 0}};
  const geom::Tetrahedralisation t = geom::tetrahedralise(x, {{0, 1, 2}, {3, 4, 5}}, 0);
  EXPECT_NE(t.error.find("TetGen"), std::string::npos) << t.error;
  EXPECT_TRUE(t.tets.empty());
}

TEST(TetSplit, EveryTetBecomesFourValidHexesAndEveryQuadSixOnItself) {
  const Mesh s = lattice_box(2, 1, 1, [](int i, int j, int k) {
    return Vec3{1.5 * i, double(j), 0.8 * k};
  });
  const front3d::TetSplitResult r = front3d::tet_split(s.nodes, s.quads, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.hexes.size(), 4 * r.tets);
  ASSERT_EQ(r.quads.size(), 6 * s.quads.size());
  // The given nodes are kept; the new boundary covers each input quad exactly.
  for (std::size_t v = 0; v < s.nodes.size(); ++v) EXPECT_EQ(r.nodes[v], s.nodes[v]);
  std::vector<double> area(s.quads.size(), 0);
  for (std::size_t k = 0; k < r.quads.size(); ++k) {
    area[std::size_t(r.parent[k])] += quad_area(r.nodes, r.quads[k]);
    for (Index v : r.quads[k]) EXPECT_LT(v, r.first_interior);  // surface nodes never move
  }
  for (std::size_t f = 0; f < s.quads.size(); ++f)
    EXPECT_NEAR(area[f], quad_area(s.nodes, s.quads[f]), 1e-12) << "quad " << f;
  // Conforming with exactly that boundary (every other face in two hexes: check_filled), valid,
  // volume kept.
  Mesh boundary;
  boundary.nodes = r.nodes;
  boundary.quads = r.quads;
  const QualityReport q = test_support::check_filled(boundary, r.nodes, r.hexes);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
  EXPECT_NEAR(q.measure, 1.5 * 2 * 0.8, 1e-12);
  EXPECT_GT(q.scaled_jacobian.min, 0.2);
}

TEST(TetSplit, HonoursTheSizeFieldInside) {
  // A 4 x 4 x 4 cube of unit quads: left alone the hexes follow the surface (edges near 0.5
  // inside); asked for 0.2 they are refined to it, and never coarsened past the surface.
  const Mesh s = lattice_box(4, 4, 4, [](int i, int j, int k) {
    return Vec3{double(i), double(j), double(k)};
  });
  auto interior_edge = [](const front3d::TetSplitResult& r) {
    double sum = 0;
    int n = 0;
    for (const Hex& h : r.hexes) {
      if (*std::min_element(h.begin(), h.end()) < r.first_interior) continue;
      for (int i = 0; i < 4; ++i) {  // the bottom ring and the verticals
        sum += norm(r.nodes[h[std::size_t(i)]] - r.nodes[h[std::size_t((i + 1) % 4)]]) +
               norm(r.nodes[h[std::size_t(i)]] - r.nodes[h[std::size_t(i + 4)]]);
        n += 2;
      }
    }
    return n ? sum / n : 0.0;
  };
  const front3d::TetSplitResult plain = front3d::tet_split(s.nodes, s.quads, {});
  front3d::TetSplitOptions o;
  o.size = [](Vec3) { return 0.2; };
  const front3d::TetSplitResult fine = front3d::tet_split(s.nodes, s.quads, o);
  o.size = [](Vec3) { return 5.0; };
  const front3d::TetSplitResult coarse = front3d::tet_split(s.nodes, s.quads, o);
  ASSERT_TRUE(plain.error.empty() && fine.error.empty() && coarse.error.empty());
  EXPECT_GT(interior_edge(plain), 0.3);
  EXPECT_NEAR(interior_edge(fine), 0.2, 0.06);
  EXPECT_GT(fine.hexes.size(), 3 * plain.hexes.size());
  EXPECT_LE(coarse.hexes.size(), plain.hexes.size() + plain.hexes.size() / 10);
  EXPECT_EQ(fine.quads.size(), plain.quads.size());  // the surface is the same
}

TEST(HexLastResort, SchneidersPyramidFinishesWhenTheBoundaryMayChange) {
  // The paper's Figure 12 stops every strategy that keeps the quads (HexGeneral.
  // SchneidersPyramidFailsCleanly); allowed to change them, the run finishes: each quad six
  // quads on it, carrying its tag, the volume exact, nothing inverted.
  Mesh s = shapes::schneiders_pyramid();
  for (std::size_t f = 0; f < s.quads.size(); ++f) s.quad_tags[f] = int(f) + 1;
  HexOptions o;
  o.allow_boundary_change = true;
  std::string warned;
  o.warn = [&warned](const std::string& w) { warned += w; };
  const HexResult r = mesh_hex(s, fields_of(0.5), o);
  EXPECT_EQ(r.stats.changed_quads, 16u);
  EXPECT_NE(r.stats.strategy.find("boundary changed"), std::string::npos) << r.stats.strategy;
  EXPECT_NE(warned.find("input quads were changed"), std::string::npos) << warned;
  ASSERT_EQ(r.mesh.quads.size(), 96u);
  std::map<int, double> area;
  for (std::size_t k = 0; k < r.mesh.quads.size(); ++k)
    area[r.mesh.quad_tags[k]] += quad_area(r.mesh.nodes, r.mesh.quads[k]);
  for (std::size_t f = 0; f < s.quads.size(); ++f)
    EXPECT_NEAR(area[int(f) + 1], quad_area(s.nodes, s.quads[f]), 1e-12) << "quad " << f;
  QualityOptions qo;
  qo.expect_volume = enclosed_volume(s.nodes, s.quads);
  const QualityReport q = check_mesh(r.mesh, qo);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
  EXPECT_GT(q.scaled_jacobian.min, 0.3);
  // Deterministic, whatever the thread count.
  o.threads = 1;
  const HexResult again = mesh_hex(s, fields_of(0.5), o);
  EXPECT_EQ(again.mesh.nodes, r.mesh.nodes);
  EXPECT_EQ(again.mesh.hexes, r.mesh.hexes);
}

TEST(HexLastResort, ABodyWithTwoCavitiesFinishesAndOnlyItsQuadsChange) {
  // Two bodies: a box with two cavities (no strategy) and a separate cube (mapped), which keeps
  // its 6 quads although the flag is given.
  const Mesh holed = box_with_two_cavities();
  const Mesh cube = lattice_box(1, 1, 1, [](int i, int j, int k) {
    return Vec3{10.0 + i, double(j), double(k)};
  });
  const Mesh s = merge(holed, cube);
  EXPECT_THROW(mesh_hex(s, fields_of(1), {}), MeshingError);
  HexOptions o;
  o.allow_boundary_change = true;
  o.validate = true;  // the cube's hexes are replayed against its kept quads
  const HexResult r = mesh_hex(s, fields_of(1), o);
  EXPECT_EQ(r.stats.changed_quads, holed.quads.size());
  EXPECT_EQ(r.mesh.quads.size(), 6 * holed.quads.size() + 6);
  std::set<std::array<Index, 4>> kept;
  for (Quad q : r.mesh.quads) {
    std::sort(q.begin(), q.end());
    kept.insert(q);
  }
  for (std::size_t f = holed.quads.size(); f < s.quads.size(); ++f) {
    Quad q = s.quads[f];
    std::sort(q.begin(), q.end());
    EXPECT_TRUE(kept.count(q)) << "the cube's quad " << f << " was changed";
  }
  QualityOptions qo;
  qo.expect_volume = 64 - 2 + 1;
  const QualityReport q = check_mesh(r.mesh, qo);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
}

TEST(HexLastResort, AMeshableSurfaceKeepsItsQuadsWithTheFlag) {
  const Mesh s = lattice_box(3, 2, 2, [](int i, int j, int k) {
    return Vec3{double(i), double(j), double(k)};
  });
  HexOptions o;
  o.allow_boundary_change = true;
  const HexResult with = mesh_hex(s, fields_of(1), o);
  const HexResult without = mesh_hex(s, fields_of(1), {});
  EXPECT_EQ(with.stats.changed_quads, 0u);
  EXPECT_EQ(with.mesh.quads, s.quads);
  EXPECT_EQ(with.mesh.hexes, without.mesh.hexes);
  EXPECT_EQ(with.mesh.nodes, without.mesh.nodes);
}

TEST(HexLastResort, RandomCavityBoxesAndPyramidsAlwaysFinish) {
  // Random bodies no strategy fills, turned in space: boxes of 4-6 units with 2 or 3 cavities
  // (boxes of 0.5-1.5 units at random places, apart), and Schneiders' pyramids of random height.
  // With the flag each one finishes valid, of its exact volume (planar quads), with six quads in
  // place of each. More trials by hand: ILA_LAST_RESORT_TRIALS=50.
  std::mt19937 rng(20261220);
  std::uniform_real_distribution<double> u(0, 1);
  const char* more = std::getenv("ILA_LAST_RESORT_TRIALS");
  const int trials = more ? std::atoi(more) : 6;
  for (int trial = 0; trial < trials; ++trial) {
    Mesh s;
    if (trial % 3 == 2) {
      s = shapes::schneiders_pyramid(0.4 + 1.6 * u(rng));
    } else {
      const int n = 4 + int(u(rng) * 3);
      s = lattice_box(n, n, n, [](int i, int j, int k) {
        return Vec3{double(i), double(j), double(k)};
      });
      const int cavities = 2 + trial % 2;
      std::vector<std::array<double, 4>> placed;  // corner and edge of each cavity
      for (int tries = 0; int(placed.size()) < cavities && tries < 200; ++tries) {
        const double e = 0.5 + u(rng);
        const std::array<double, 4> c{0.3 + (n - e - 0.6) * u(rng), 0.3 + (n - e - 0.6) * u(rng),
                                      0.3 + (n - e - 0.6) * u(rng), e};
        bool apart = true;
        for (const auto& p : placed)
          apart = apart && (std::abs(c[0] - p[0]) > 0.5 * (c[3] + p[3]) + 0.6 ||
                            std::abs(c[1] - p[1]) > 0.5 * (c[3] + p[3]) + 0.6 ||
                            std::abs(c[2] - p[2]) > 0.5 * (c[3] + p[3]) + 0.6);
        if (!apart) continue;
        placed.push_back(c);
        Mesh cav = lattice_box(1, 1, 1, [c](int i, int j, int k) {
          return Vec3{c[0] + c[3] * i, c[1] + c[3] * j, c[2] + c[3] * k};
        });
        for (Quad& q : cav.quads) std::swap(q[1], q[3]);
        s = merge(s, cav);
      }
    }
    // A rotation about a random axis through a random point.
    const Vec3 a0{u(rng) - 0.5, u(rng) - 0.5, u(rng) + 0.1};
    const Vec3 axis = (1.0 / norm(a0)) * a0;
    const double t = 3 * u(rng);
    for (Vec3& x : s.nodes) {
      const Vec3 p = x - Vec3{1, 2, 3};
      x = Vec3{1, 2, 3} + std::cos(t) * p + std::sin(t) * cross(axis, p) +
          (1 - std::cos(t)) * dot(axis, p) * axis;
    }
    HexOptions o;
    o.allow_boundary_change = true;
    const HexResult r = mesh_hex(s, fields_of(1), o);
    EXPECT_EQ(r.stats.changed_quads, s.quads.size()) << "trial " << trial;
    EXPECT_EQ(r.mesh.quads.size(), 6 * s.quads.size()) << "trial " << trial;
    QualityOptions qo;
    qo.expect_volume = enclosed_volume(s.nodes, s.quads);
    const QualityReport q = check_mesh(r.mesh, qo);
    EXPECT_TRUE(q.valid) << "trial " << trial << ": "
                         << (q.problems.empty() ? "" : q.problems.front());
    EXPECT_GT(q.scaled_jacobian.min, 0.05) << "trial " << trial;
  }
}
