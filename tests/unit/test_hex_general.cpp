// The general 3-D front (issue 4): logical-cube recognition and the mapped (TFI) core, inward
// ILA layers with wrapped C1 edges, the cube-sphere through mesh_hex, a clean failure, and a
// property test on random logical-cube boxes.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "front3d/front.hpp"
#include "front3d/general.hpp"
#include "front3d/layer3d.hpp"
#include "front3d/mapped.hpp"
#include "front3d/sweep.hpp"
#include "hex_shapes.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

using namespace ila;
using namespace ila::front3d;
using ila::shapes::lattice_box;

namespace {

Mesh unit_box(int n1, int n2, int n3) {
  return lattice_box(n1, n2, n3, [](int i, int j, int k) {
    return Vec3{double(i), double(j), double(k)};
  });
}

Fields fields_of(double h) {
  return Fields::constant(h, Box{{-10, -10, -10}, {10, 10, 10}}, 3);
}

/// The volume mesh of a general-front result on surface s, checked: boundary = input (EXPECT);
/// the report says whether it is valid and fills the enclosed volume.
QualityReport check_result(const Mesh& s, const GeneralResult& r) {
  return ila::test_support::check_filled(s, r.nodes, r.hexes);
}

}  // namespace

TEST(HexGeneral, UnitCubeIsOneHexOfPattern0) {
  const Mesh s = unit_box(1, 1, 1);
  std::string why;
  auto cube = find_logical_cube(s.quads, &why);
  ASSERT_TRUE(cube) << why;
  EXPECT_EQ(cube->n, (std::array<int, 3>{1, 1, 1}));
  const GeneralResult r = general_front(s.nodes, s.quads, fields_of(1), {});
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.hexes.size(), 1u);
  EXPECT_EQ(r.layers, 0);
  EXPECT_NEAR(r.min_sj, 1.0, 1e-12);
  EXPECT_TRUE(check_result(s, r).valid);
  const HexResult h = mesh_hex(s, fields_of(1), {});
  EXPECT_EQ(h.stats.pattern[0], 1u);  // all six faces on the front when made
}

TEST(HexGeneral, TwoByTwoByTwoCubeIsMapped) {
  const Mesh s = unit_box(2, 2, 2);
  GeneralOptions o;
  o.max_layers = 0;
  const GeneralResult r = general_front(s.nodes, s.quads, fields_of(1), o);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.hexes.size(), 8u);
  EXPECT_EQ(r.nodes.size(), s.nodes.size() + 1);
  EXPECT_NEAR(norm(r.nodes.back() - Vec3{1, 1, 1}), 0, 1e-12);  // TFI puts it at the centre
  EXPECT_NEAR(r.min_sj, 1.0, 1e-12);
  EXPECT_EQ(r.strategy, "mapped core 2x2x2");
  EXPECT_TRUE(check_result(s, r).valid);
}

TEST(HexGeneral, BoxAxesFollowTheChains) {
  const Mesh s = unit_box(3, 2, 5);
  auto cube = find_logical_cube(s.quads);
  ASSERT_TRUE(cube);
  std::multiset<int> n(cube->n.begin(), cube->n.end());
  EXPECT_EQ(n, (std::multiset<int>{2, 3, 5}));
  std::vector<Vec3> x = s.nodes;
  const auto hexes = mapped_fill(x, *cube);
  EXPECT_EQ(hexes.size(), 30u);
  EXPECT_EQ(x.size(), s.nodes.size() + 8);  // (3-1)(2-1)(5-1) interior nodes
}

TEST(HexGeneral, OneInwardLayerOnA3x3x3CubeWrapsEdgesAndCorners) {
  const Mesh s = unit_box(3, 3, 3);
  std::vector<Vec3> x = s.nodes;
  const LayerResult l = inward_layer(x, s.quads, fields_of(1), {});
  ASSERT_TRUE(l.ok) << l.reason;
  EXPECT_EQ(l.hexes.size(), 26u);
  EXPECT_EQ(l.new_nodes, 8u);
  EXPECT_EQ(l.wrapped_edges, 12u * 3u);
  EXPECT_EQ(l.front.size(), 6u);
  // Faces of the input front per hex: 8 corners (3, pattern 5), 12 edges (2, pattern 6), 6
  // face centres (1, pattern 7).
  std::set<std::array<Index, 4>> in;
  for (Quad f : s.quads) {
    std::sort(f.begin(), f.end());
    in.insert(f);
  }
  std::map<int, int> per;
  for (const Hex& h : l.hexes) {
    int on = 0;
    for (Quad f : boundary_faces({h})) {
      std::sort(f.begin(), f.end());
      on += int(in.count(f));
    }
    ++per[on];
  }
  EXPECT_EQ(per, (std::map<int, int>{{1, 6}, {2, 12}, {3, 8}}));
  EXPECT_GT(l.min_sj, 0.9);
  // The new nodes: the 8 points (1..2)^3, so the core is one perfect hex.
  for (std::size_t v = s.nodes.size(); v < x.size(); ++v)
    for (double c : {x[v].x, x[v].y, x[v].z})
      EXPECT_NEAR(std::min(std::fabs(c - 1), std::fabs(c - 2)), 0, 0.15);
  auto cube = find_logical_cube(l.front);
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->n, (std::array<int, 3>{1, 1, 1}));
  // Through the driver with exactly one layer: 26 + 1 hexes.
  GeneralOptions o;
  o.max_layers = 1;
  o.optimise = false;
  const GeneralResult r = general_front(s.nodes, s.quads, fields_of(1), o);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_TRUE(r.hexes.size() == 27u);
  EXPECT_TRUE(check_result(s, r).valid);
}

TEST(HexGeneral, DentedBoxIsANonConvexLogicalCube) {
  // A 4 x 4 x 4 box whose top face has its 3 x 3 interior nodes pushed 0.8 down: a pocket.
  const Mesh s = lattice_box(4, 4, 4, [](int i, int j, int k) {
    const bool pocket = k == 4 && i > 0 && i < 4 && j > 0 && j < 4;
    return Vec3{double(i), double(j), pocket ? 3.2 : double(k)};
  });
  GeneralOptions o;
  o.max_layers = 0;
  const GeneralResult r = general_front(s.nodes, s.quads, fields_of(1), o);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.hexes.size(), 64u);
  const QualityReport q = check_result(s, r);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
  EXPECT_GT(q.scaled_jacobian.min, 0.5);
}

TEST(HexGeneral, LShapedLogicalCube) {
  // An L-shaped block as one logical cube: the i-direction bends by 90 degrees around the
  // z-axis (a quarter annulus of inner radius 1, outer 3, squared off), 6 x 2 x 2 cells.
  const Mesh s = lattice_box(6, 2, 2, [](int i, int j, int k) {
    const double t = i / 6.0 * M_PI / 2, r = 3.0 - j;  // (i, j, k) right-handed
    // Squared-off quarter annulus: project the circle point onto the square of "radius" r.
    const double c = std::cos(t), sn = std::sin(t), m = std::max(std::fabs(c), std::fabs(sn));
    return Vec3{r * c / m, r * sn / m, double(k)};
  });
  GeneralOptions o;
  o.max_layers = 0;
  const GeneralResult r = general_front(s.nodes, s.quads, fields_of(1), o);
  ASSERT_TRUE(r.ok) << r.reason;
  const QualityReport q = check_result(s, r);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
}

TEST(HexGeneral, CubeSphereThroughMeshHex) {
  constexpr int n = 4;  // constexpr: read in the lambda without a capture (clang 14 and gcc agree)
  Mesh s = lattice_box(n, n, n, [](int i, int j, int k) {
    Vec3 p{std::tan(M_PI / 4 * (2.0 * i / n - 1)), std::tan(M_PI / 4 * (2.0 * j / n - 1)),
           std::tan(M_PI / 4 * (2.0 * k / n - 1))};
    return (1.0 / norm(p)) * p;
  });
  const HexResult r = mesh_hex(s, fields_of(0.4), {});
  QualityOptions qo;
  qo.expect_volume = enclosed_volume(s.nodes, s.quads);
  const QualityReport q = check_mesh(r.mesh, qo);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
  EXPECT_NE(r.stats.strategy.find("mapped core"), std::string::npos) << r.stats.strategy;
  EXPECT_GE(q.scaled_jacobian.min, 0.7);  // measured 0.767
  EXPECT_EQ(boundary_faces(r.mesh.hexes).size(), s.quads.size());
}

TEST(HexGeneral, FoldedSweepFallsBackToTheGeneralFront) {
  // A 3 x 3 x 2 box whose top cap's interior node (1, 1) is dented to z = 1 and shifted by
  // (0.3, 0.3): the sweep detector finds the prismatic sweep along +z (flat source cap, straight
  // side columns), but the straight blend below the shifted node inverts a hex, so mesh_hex
  // tries the general front (hex_mesher.cpp: "every sweep folded"), whose relaxed mapped core
  // is valid (measured min scaled Jacobian 0.287). Shifted by 0.5 both fold: a clean
  // MeshingError naming both.
  auto dented = [](double shift) {
    return lattice_box(3, 3, 2, [shift](int i, int j, int k) {
      if (k == 2 && i == 1 && j == 1) return Vec3{1 + shift, 1 + shift, 1};
      return Vec3{double(i), double(j), double(k)};
    });
  };
  const Mesh s = dented(0.3);
  const SweepSearch search = find_prismatic_sweep(build_front(s.nodes, s.quads));
  ASSERT_TRUE(search.plan) << search.reason;
  EXPECT_TRUE(search.alternatives.empty());
  HexOptions o;
  o.validate = true;  // and the whole-mesh replay through the front guard accepts it
  const HexResult r = mesh_hex(s, fields_of(1), o);
  EXPECT_EQ(r.stats.strategy, "mapped core 3x2x3");
  QualityOptions qo;
  qo.expect_volume = enclosed_volume(s.nodes, s.quads);
  const QualityReport q = check_mesh(r.mesh, qo);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
  EXPECT_GT(q.scaled_jacobian.min, 0.25);
  EXPECT_EQ(r.mesh.hexes.size(), 18u);
  EXPECT_EQ(boundary_faces(r.mesh.hexes).size(), s.quads.size());
  // Shifted by 0.5 the sweep and the mapped core fold; the element-by-element front, on the
  // front the layers left or on the input, closes it.
  const Mesh s5 = dented(0.5);
  const HexResult r5 = mesh_hex(s5, fields_of(1), o);
  EXPECT_NE(r5.stats.strategy.find("element-by-element front"), std::string::npos)
      << r5.stats.strategy;
  qo.expect_volume = enclosed_volume(s5.nodes, s5.quads);
  const QualityReport q5 = check_mesh(r5.mesh, qo);
  EXPECT_TRUE(q5.valid) << (q5.problems.empty() ? "" : q5.problems.front());
  EXPECT_EQ(r5.mesh.hexes.size(), 18u);
  EXPECT_GT(q5.scaled_jacobian.min, 0.3);  // measured 0.360
}

TEST(HexGeneral, RhombicDodecahedronMeshesByTheElementFront) {
  // 12 rhombi, 8 valence-3 and 6 valence-4 nodes: no sweep, no logical cube, and the inward
  // layer cannot wrap its edges (two wraps disagree at every valence-4 node). The
  // element-by-element front fills it with four rhombohedra around the centre.
  const Mesh s = shapes::rhombic_dodecahedron();
  ASSERT_EQ(s.quads.size(), 12u);
  const HexResult r = mesh_hex(s, fields_of(1), {});
  EXPECT_EQ(r.mesh.hexes.size(), 4u) << r.stats.strategy;
  EXPECT_NE(r.stats.strategy.find("element-by-element front"), std::string::npos)
      << r.stats.strategy;
  QualityOptions qo;
  qo.expect_volume = enclosed_volume(s.nodes, s.quads);
  const QualityReport q = check_mesh(r.mesh, qo);
  EXPECT_TRUE(q.valid);
  EXPECT_GT(q.scaled_jacobian.min, 0.6);
}

TEST(HexGeneral, SchneidersPyramidFailsCleanly) {
  // The paper's Figure 12 "impossible" case (16 quads; the smallest known fill has 36 hexes):
  // no sweep, no logical cube, no inward layer, and the element-by-element front runs out of
  // places within its regeneration budget. One line naming each strategy; nothing hangs.
  const Mesh s = shapes::schneiders_pyramid();
  ASSERT_EQ(s.quads.size(), 16u);
  try {
    mesh_hex(s, fields_of(0.5), {});
    FAIL() << "expected MeshingError (a fill library would close it: then test the fill)";
  } catch (const MeshingError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("not a logical cube"), std::string::npos) << w;
    EXPECT_NE(w.find("element-by-element front: no front face can make a valid hex"),
              std::string::npos)
        << w;
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
  }
}

RC_GTEST_PROP(HexGeneralProperties, RandomLogicalCubeBoxesAreMapped, ()) {
  const int n1 = *rc::gen::inRange(1, 6), n2 = *rc::gen::inRange(1, 6),
            n3 = *rc::gen::inRange(1, 6);
  const double a = *rc::gen::element(1.0, 2.0, 3.0), b = *rc::gen::element(1.0, 1.5, 4.0),
               c = *rc::gen::element(0.5, 1.0, 2.0);
  // Corners moved by up to 12% of the shortest side: a smooth (trilinear) map of the box that
  // keeps it convex.
  std::array<Vec3, 8> corner;
  const double amp = 0.12 * std::min({a, b, c});
  for (int k = 0; k < 8; ++k) {
    const auto d = *rc::gen::container<std::vector<int>>(3, rc::gen::inRange(-100, 101));
    corner[k] = Vec3{(k & 1 ? a : 0) + amp * d[0] / 100.0, (k & 2 ? b : 0) + amp * d[1] / 100.0,
                     (k & 4 ? c : 0) + amp * d[2] / 100.0};
  }
  const Mesh s = lattice_box(n1, n2, n3, [&](int i, int j, int k) {
    const double u = double(i) / n1, v = double(j) / n2, w = double(k) / n3;
    Vec3 p{};
    for (int q = 0; q < 8; ++q)
      p = p + ((q & 1 ? u : 1 - u) * (q & 2 ? v : 1 - v) * (q & 4 ? w : 1 - w)) * corner[q];
    return p;
  });
  const GeneralResult r = general_front(s.nodes, s.quads, fields_of(0.7), {});
  RC_ASSERT(r.ok);
  const QualityReport q = check_result(s, r);
  RC_ASSERT(q.valid);
  RC_ASSERT(std::fabs(q.measure - enclosed_volume(s.nodes, s.quads)) <=
            1e-9 * std::fabs(q.measure));
}

TEST(HexGeneral, LayerHeightFollowsSizeAndAspectFields) {
  // One inward layer on a cube-sphere (all edges C2: every face extruded): its thickness is
  // aspect x size (section 3.5 (2b)), measured as the mean radius lost by the new nodes.
  constexpr int n = 6;
  const Mesh s = lattice_box(n, n, n, [](int i, int j, int k) {
    Vec3 p{std::tan(M_PI / 4 * (2.0 * i / n - 1)), std::tan(M_PI / 4 * (2.0 * j / n - 1)),
           std::tan(M_PI / 4 * (2.0 * k / n - 1))};
    return (1.0 / norm(p)) * p;
  });
  auto thickness = [&](double size, double aspect) {
    FieldsConfig cfg;
    cfg.size = {FieldSpec::Kind::Constant, size, {}, {}};
    cfg.aspect = {FieldSpec::Kind::Constant, aspect, {}, {}};
    const Fields f = Fields::build(cfg, Box{{-1, -1, -1}, {1, 1, 1}}, 3, {}, size);
    std::vector<Vec3> x = s.nodes;
    const LayerResult l = inward_layer(x, s.quads, f, {});
    EXPECT_TRUE(l.ok) << l.reason;
    EXPECT_EQ(l.hexes.size(), s.quads.size());  // no C1 edge: one hex per face
    EXPECT_EQ(l.wrapped_edges, 0u);
    double t = 0;
    for (std::size_t v = s.nodes.size(); v < x.size(); ++v) t += 1 - norm(x[v]);
    return t / double(x.size() - s.nodes.size());
  };
  const double base = thickness(0.25, 1), thin = thickness(0.25, 0.3), small = thickness(0.12, 1);
  EXPECT_NEAR(base, 0.25, 0.06);
  EXPECT_NEAR(thin / base, 0.3, 0.1);
  EXPECT_NEAR(small / base, 0.12 / 0.25, 0.12);
}
