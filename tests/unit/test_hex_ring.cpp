// ila hex, rotational (ring) sweep: recognition of a ring of slices, the exact outcome on tiny
// tori, revolved and perturbed tori, and the clean failures (meridians of different edge counts,
// odd meridians).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "front3d/front.hpp"
#include "front3d/ring_sweep.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"

using namespace ila;

namespace {

/// Torus surface: n slices around the z axis (ring radius R), meridians of m nodes on a circle
/// of radius r (tube angle offset phi0), quads facing outwards.
Mesh torus(int n, int m, double R, double r, double phi0 = 0) {
  Mesh s;
  s.kind = MeshKind::Surface;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    for (int j = 0; j < m; ++j) {
      const double p = phi0 + 2 * M_PI * j / m;
      const double rho = R + r * std::cos(p);
      s.add_node({rho * std::cos(t), rho * std::sin(t), r * std::sin(p)});
    }
  }
  auto id = [&](int i, int j) { return Index((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      s.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  s.normalise_tags();
  return s;
}

Fields unit_fields(double h) {
  return Fields::constant(h, Box{{-10, -10, -10}, {10, 10, 10}}, 3);
}

std::array<Index, 4> key(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

/// True when the hex mesh's boundary faces are exactly the surface's quads.
bool keeps_boundary(const Mesh& surface, const Mesh& hexes) {
  std::set<std::array<Index, 4>> in, out;
  for (const Quad& q : surface.quads) in.insert(key(q));
  for (const Quad& q : boundary_faces(hexes.hexes)) out.insert(key(q));
  return in == out;
}

/// The message of the MeshingError mesh_hex throws on s ("" when it does not throw).
std::string meshing_error(const Mesh& s) {
  try {
    mesh_hex(s, unit_fields(1), {});
  } catch (const MeshingError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(HexRing, TinyDiamondTorusIsExactlyOneHexPerSlice) {
  // 8 slices of a 4-edge diamond meridian (tube angles 0, 90, 180, 270 degrees): no two faces
  // are coplanar, so no prismatic sweep; the cross-section is one quad and the ring sweep makes
  // exactly 8 hexes, no new node. Patterns: 7 hexes with 5 faces on the front (the cut counts as
  // front), the last closes the ring with all 6 (pattern 0).
  const Mesh s = torus(8, 4, 3, 1);
  Mesh checked = s;
  EXPECT_EQ(prepare_hex_surface(checked, {}), 0u);  // valid and facing outwards
  const front3d::Front fr = front3d::build_front(s.nodes, s.quads);
  const front3d::RingSearch rs = front3d::find_ring_sweep(fr);
  ASSERT_TRUE(rs.structured);
  ASSERT_FALSE(rs.plans.empty());
  EXPECT_EQ(rs.plans[0].meridian.size(), 8u);
  EXPECT_EQ(rs.plans[0].meridian[0].size(), 4u);
  std::vector<HexTraceStep> steps;
  HexOptions o;
  o.trace = [&](const HexTraceStep& t) { steps.push_back(t); };
  const HexResult r = mesh_hex(s, unit_fields(1), o);
  EXPECT_EQ(r.mesh.hexes.size(), 8u);
  EXPECT_EQ(r.mesh.nodes.size(), 32u);
  EXPECT_EQ(r.stats.strategy,
            "rotational sweep, 8 slices (4-edge meridians, cross-section of 1 quads)");
  EXPECT_EQ(r.stats.layers, 8);
  EXPECT_EQ(r.stats.pattern[2], 7u);
  EXPECT_EQ(r.stats.pattern[0], 1u);
  ASSERT_EQ(steps.size(), 8u);
  EXPECT_EQ(steps.back().front_size, 0u);
  for (const HexTraceStep& t : steps) EXPECT_NE(t.face, kNone);
  EXPECT_TRUE(keeps_boundary(s, r.mesh));
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_NEAR(q.measure, enclosed_volume(s.nodes, s.quads), 1e-9 * q.measure);
}

TEST(HexRing, RevolvedDiskTorus) {
  // The boundary of a 2-D ILA disk mesh revolved into 24 slices (ila extrude-surface
  // --revolve-axis): the ring sweep re-meshes the cross-section and keeps every input quad.
  // 16 meridian edges: a cross-section quad on two boundary edges would have a 157.5 degree
  // corner (scaled Jacobian sin(157.5) = 0.38); the sizes tried (finer ones give every boundary
  // node an interior edge) avoid it.
  Domain2D d;
  d.loops.resize(1);
  for (int k = 0; k < 16; ++k) {
    d.loops[0].points.push_back({4 + std::cos(2 * M_PI * k / 16), std::sin(2 * M_PI * k / 16)});
    d.loops[0].curve_tags.push_back(1);
  }
  const Mesh disk = mesh_quad(d, Fields::constant(0.4, Box{{2, -2, 0}, {6, 2, 0}}, 2), {}).mesh;
  const Mesh s = revolve_surface(disk, 0, 360, 24);
  EXPECT_EQ(s.quads.size(), 24u * 16u);
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_NE(r.stats.strategy.find("rotational sweep, 24 slices (16-edge meridians"),
            std::string::npos)
      << r.stats.strategy;
  EXPECT_EQ(r.mesh.hexes.size() % 24, 0u);
  EXPECT_TRUE(keeps_boundary(s, r.mesh));
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_GE(q.scaled_jacobian.min, 0.8);
  EXPECT_NEAR(q.measure, enclosed_volume(s.nodes, s.quads), 1e-9 * q.measure);
  // Deterministic: the same input gives the same mesh.
  const HexResult again = mesh_hex(s, unit_fields(1), {});
  EXPECT_EQ(again.mesh.nodes, r.mesh.nodes);
  EXPECT_EQ(again.mesh.hexes, r.mesh.hexes);
}

TEST(HexRing, PerturbedEllipticTorus) {
  // Not a solid of revolution: an elliptic ring (x stretched 1.4), a tube radius varying with
  // the ring angle (1 +- 0.25), a twist of the meridians and 3 % random noise on every node.
  Mesh s = torus(20, 12, 4, 1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.03, 0.03);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 12; ++j) {
      Vec3& p = s.nodes[std::size_t(i * 12 + j)];
      const double t = 2 * M_PI * i / 20, ph = 2 * M_PI * j / 12 + 0.3 * std::sin(t);
      const double tube = 1 + 0.25 * std::sin(2 * t);
      const double rho = 4 + tube * std::cos(ph);
      p = {1.4 * rho * std::cos(t) + noise(rng), rho * std::sin(t) + noise(rng),
           tube * std::sin(ph) + noise(rng)};
    }
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_NE(r.stats.strategy.find("rotational sweep, 20 slices (12-edge meridians"),
            std::string::npos)
      << r.stats.strategy;
  EXPECT_TRUE(keeps_boundary(s, r.mesh));
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_GE(q.scaled_jacobian.min, 0.3);  // measured 0.379: a coarse 12-edge tube, 6 % noise
  EXPECT_NEAR(q.measure, enclosed_volume(s.nodes, s.quads), 1e-9 * q.measure);
}

TEST(HexRing, TallRingWhoseLoopsAroundTheHoleAreTheShorterOnes) {
  // A pipe-like ring: ring radius 3, an elliptic tube 1.5 wide radially and 6 high. Its
  // meridians (~27 long) are longer than the loops around the hole (mean 2 pi 3 ~ 19): the
  // family tried first is rejected by the inside test (its disk spans the hole), the meridians
  // are used.
  Mesh s = torus(24, 16, 3, 1);
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 16; ++j) {
      const double t = 2 * M_PI * i / 24, p = 2 * M_PI * j / 16;
      const double rho = 3 + 1.5 * std::cos(p);
      s.nodes[std::size_t(i * 16 + j)] = {rho * std::cos(t), rho * std::sin(t), 6 * std::sin(p)};
    }
  const front3d::Front fr = front3d::build_front(s.nodes, s.quads);
  const front3d::RingSearch rs = front3d::find_ring_sweep(fr);
  ASSERT_EQ(rs.plans.size(), 2u);
  EXPECT_EQ(rs.plans[0].meridian.size(), 16u);  // 16 loops of 24 edges around the hole first
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_NE(r.stats.strategy.find("rotational sweep, 24 slices (16-edge meridians"),
            std::string::npos)
      << r.stats.strategy;
  EXPECT_TRUE(keeps_boundary(s, r.mesh));
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_NEAR(q.measure, enclosed_volume(s.nodes, s.quads), 1e-9 * q.measure);
}

TEST(HexRing, MeridiansOfDifferentEdgeCountsAreNoRing) {
  // Meridian loops of 4, 6, 6, 6, 6, 4, 4, 4 edges: the slices 4 -> 6 and 6 -> 4 need a fan
  // quad (one node on the 4-loop, three on the 6-loop), so the surface is a closed all-quad
  // ring but not a ring of structured slices: no sweep is found (clean MeshingError).
  const std::vector<int> counts{4, 6, 6, 6, 6, 4, 4, 4};
  const int n = int(counts.size());
  Mesh s;
  s.kind = MeshKind::Surface;
  std::vector<std::vector<Index>> loop(counts.size());
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const std::vector<double> deg = counts[i] == 4 ? std::vector<double>{0, 90, 180, 270}
                                                   : std::vector<double>{0, 90, 180, 240, 270, 300};
    for (double a : deg) {
      const double p = a * M_PI / 180, rho = 3 + std::cos(p);
      loop[i].push_back(s.add_node({rho * std::cos(t), rho * std::sin(t), std::sin(p)}));
    }
  }
  auto regular = [&](const std::vector<Index>& a, const std::vector<Index>& b) {
    const std::size_t m = a.size();
    for (std::size_t j = 0; j < m; ++j)
      s.quads.push_back({a[j], b[j], b[(j + 1) % m], a[(j + 1) % m]});
  };
  // Quads of a slice from a 4-loop a to a 6-loop b, oriented as regular(a, b) (reversed: as
  // regular(b, a)).
  auto transition = [&](const std::vector<Index>& a, const std::vector<Index>& b, bool reverse) {
    std::vector<Quad> q{{a[0], b[0], b[1], a[1]},
                        {a[1], b[1], b[2], a[2]},
                        {a[2], b[2], b[3], a[3]},
                        {a[3], b[3], b[4], b[5]},
                        {a[3], b[5], b[0], a[0]}};
    for (Quad& x : q) {
      if (reverse) std::swap(x[1], x[3]);
      s.quads.push_back(x);
    }
  };
  for (int i = 0; i < n; ++i) {
    const auto &a = loop[i], &b = loop[(i + 1) % n];
    if (a.size() == b.size())
      regular(a, b);
    else if (a.size() == 4)
      transition(a, b, false);
    else
      transition(b, a, true);
  }
  s.normalise_tags();
  Mesh checked = s;
  prepare_hex_surface(checked, {});  // a valid closed surface (flipped outwards if needed)
  const front3d::Front fr = front3d::build_front(checked.nodes, checked.quads);
  const front3d::RingSearch rs = front3d::find_ring_sweep(fr);
  EXPECT_TRUE(rs.plans.empty());
  EXPECT_NE(rs.reason.find("not a ring of structured slices"), std::string::npos) << rs.reason;
  EXPECT_NE(meshing_error(checked).find("no sweep direction found"), std::string::npos);
}

TEST(HexRing, OddMeridiansAreRefusedCleanly) {
  // 5-edge meridians: the cross-section cannot be all-quad; the other family (the 6-edge loops
  // around the hole) is no meridian. A clean MeshingError that says both.
  const Mesh s = torus(6, 5, 3, 1);
  const std::string e = meshing_error(s);
  EXPECT_NE(e.find("not meridians"), std::string::npos) << e;
  EXPECT_NE(e.find("5 edges"), std::string::npos) << e;
}

TEST(HexRing, HoledProfilesTurnedAFullTurnAreSweptAroundTheirCavities) {
  // A square profile with one or two round holes turned a full turn: a ring with ring-shaped
  // cavities, two or three genus-1 shells. Each cavity's meridians lie in the outer meridians'
  // planes; the cross-section (the profile with its holes) is meshed once and carried round.
  // Before, a body of two shells was only tried as a two-shell sweep (same topology), and one
  // of three not at all.
  for (int holes : {1, 2}) {
    SCOPED_TRACE(holes);
    Domain2D d;
    d.loops.resize(1);
    const double w = holes == 1 ? 2.0 : 4.0;  // the square [3, 3 + w] x [-1, 1]
    const Vec2 corner[4] = {{3, -1}, {3 + w, -1}, {3 + w, 1}, {3, 1}};
    for (int k = 0; k < 4; ++k) {  // segments of 0.25
      const Vec2 a = corner[k], b = corner[(k + 1) % 4];
      const int n = int(std::lround(norm(b - a) / 0.25));
      for (int i = 0; i < n; ++i) {
        d.loops[0].points.push_back(a + (double(i) / n) * (b - a));
        d.loops[0].curve_tags.push_back(1);
      }
    }
    for (int h = 0; h < holes; ++h) {
      BoundaryLoop l;
      for (int k = 0; k < 12; ++k) {  // clockwise
        const double t = -2 * M_PI * k / 12;
        l.points.push_back({4 + 2 * h + 0.45 * std::cos(t), 0.45 * std::sin(t)});
        l.curve_tags.push_back(2);
      }
      d.loops.push_back(l);
    }
    const Mesh disk = mesh_quad(d, Fields::constant(0.25, Box{{2, -2, 0}, {8, 2, 0}}, 2), {}).mesh;
    const Mesh s = revolve_surface(disk, 0, 360, 24);
    const HexResult r = mesh_hex(s, unit_fields(1), {});
    EXPECT_NE(r.stats.strategy.find("rotational sweep, 24 slices"), std::string::npos)
        << r.stats.strategy;
    EXPECT_TRUE(keeps_boundary(s, r.mesh));
    const QualityReport q = check_mesh(r.mesh);
    EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
    EXPECT_GE(q.scaled_jacobian.min, 0.6);
    EXPECT_NEAR(q.measure, enclosed_volume(s.nodes, s.quads), 1e-9 * q.measure);
    EXPECT_EQ(r.stats.flipped_faces, 0u);  // revolve_surface faces the cavities into them
  }
}

TEST(HexRevolve, PartialRevolutionHasCapsAndIsPrismatic) {
  // 90 degrees of a 2 x 2 grid: caps tagged 1 and 2, 8 x 6 side quads; swept by the prismatic
  // sweep (the caps are flat) into 2 x 2 x 6 hexes.
  Mesh g;
  g.kind = MeshKind::Planar;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) g.add_node({3.0 + i, double(j), 0});
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const Index a = Index(j * 3 + i);
      g.quads.push_back({a, a + 1, a + 4, a + 3});
    }
  g.normalise_tags();
  const Mesh s = revolve_surface(g, 0, 90, 6);
  EXPECT_EQ(s.quads.size(), 4u + 4u + 8u * 6u);
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_EQ(r.mesh.hexes.size(), 24u);
  EXPECT_TRUE(keeps_boundary(s, r.mesh));
  EXPECT_TRUE(check_mesh(r.mesh).valid);
  EXPECT_THROW(revolve_surface(g, 4, 360, 6), InputError);  // the axis crosses the mesh
  EXPECT_THROW(revolve_surface(g, 0, 400, 6), InputError);
  EXPECT_THROW(revolve_surface(g, 0, 360, 2), InputError);
}
