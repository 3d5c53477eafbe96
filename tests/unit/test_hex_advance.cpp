// The element-by-element 3-D front (front3d/advance3d.*): each of the nine patterns on a tiny
// front where it must be the first hex, the rhombic dodecahedron (no logical cube: four
// rhombohedra), and clean failures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "front3d/advance3d.hpp"
#include "front3d/patterns.hpp"
#include "front3d/surface_check.hpp"
#include "hex_shapes.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

using namespace ila;
using namespace ila::front3d;
using ila::shapes::lattice_box;

namespace {

Fields fields_of(double h) {
  return Fields::constant(h, Box{{-10, -10, -10}, {10, 10, 10}}, 3);
}

Mesh unit_box(int n1, int n2, int n3) {
  return lattice_box(n1, n2, n3, [](int i, int j, int k) {
    return Vec3{double(i), double(j), double(k)};
  });
}

/// Run the front on s and check the result: closed, valid, boundary = the input, volume kept.
AdvanceResult run(const Mesh& s, AdvanceOptions o, double h = 1) {
  std::vector<Vec3> x = s.nodes;
  AdvanceResult r = advance_front(x, s.quads, fields_of(h), o);
  if (!r.ok) return r;
  const QualityReport q = ila::test_support::check_filled(s, x, r.hexes);
  EXPECT_TRUE(q.valid);
  const double v = enclosed_volume(s.nodes, s.quads);
  EXPECT_NEAR(q.measure, v, 1e-9 * v);
  return r;
}

AdvanceOptions element_only() {
  AdvanceOptions o;
  o.mapped_core = false;
  return o;
}

std::string names(const AdvanceResult& r) {
  std::string s;
  for (int p : r.pattern) s += std::string(s.empty() ? "" : " ") + kHexPatternNames[p];
  return s;
}

/// A slab n x n, two cells thick (caps at z = 0 and 2 h), whose middle ring of nodes is pushed
/// out by `bulge`: the rim is a ridge, the caps meet it at obtuse angles.
Mesh ridged_slab(double h, double bulge) {
  const int n = 4;
  return lattice_box(n, n, 2, [&](int i, int j, int k) {
    Vec3 p{double(i), double(j), h * k};
    if (k == 1) {
      const double c = n / 2.0;
      const Vec3 d{p.x - c, p.y - c, 0};
      p = p + (bulge / std::max(std::fabs(d.x), std::fabs(d.y))) * d;
    }
    return p;
  });
}

/// The cube-sphere of radius 1.5 with 4 x 4 quads per side: no dihedral angle below 135.
Mesh ball() {
  return lattice_box(4, 4, 4, [](int i, int j, int k) {
    const Vec3 p{i / 2.0 - 1, j / 2.0 - 1, k / 2.0 - 1};
    return (1.5 / norm(p)) * p;
  });
}

/// A ring of 8 unit cubes around an empty one.
Mesh voxel_ring() {
  return shapes::voxel_surface(
      {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}, {0, 2, 0}, {1, 2, 0}, {2, 2, 0}});
}

}  // namespace

TEST(HexAdvance, EachPatternIsMadeWhereItMustApply) {
  // The front, the patterns of its first hexes, the new nodes of the first hex (Figure 6).
  struct Case {
    const char* what;
    Mesh front;
    std::vector<std::string> first;
    std::size_t new_nodes;
  };
  const std::vector<Case> cases = {
      {"a cube: the closed cavity", unit_box(1, 1, 1), {"0"}, 0},
      {"a ring of cubes: a tube (two opposite faces missing)", voxel_ring(), {"1"}, 0},
      {"two cubes: one face missing", unit_box(1, 1, 2), {"2", "0"}, 0},
      {"2 x 2 x 1 cubes: two adjacent faces missing", unit_box(2, 2, 1), {"2a"}, 0},
      {"a thin ridged slab: a sandwich between the caps, then U-troughs",
       ridged_slab(0.5, 1.5),
       {"4", "3"},
       0},
      {"2 x 2 x 2 cubes: a corner of three faces", unit_box(2, 2, 2), {"5"}, 1},
      {"a thick ridged slab: two faces across the ridge", ridged_slab(1.5, 2.5), {"6"}, 2},
      {"a cube-sphere: a flat front", ball(), {"7", "6"}, 4},
  };
  for (const Case& c : cases) {
    AdvanceOptions o = element_only();
    o.max_hexes = c.first.size();
    std::vector<Vec3> x = c.front.nodes;
    const AdvanceResult r = advance_front(x, c.front.quads, fields_of(1), o);
    ASSERT_GE(r.pattern.size(), c.first.size()) << c.what << ": " << r.reason;
    for (std::size_t i = 0; i < c.first.size(); ++i)
      EXPECT_EQ(kHexPatternNames[r.pattern[i]], c.first[i]) << c.what << ", hex " << i;
    if (c.first.size() == 1) {
      EXPECT_EQ(x.size() - c.front.nodes.size(), c.new_nodes) << c.what;
    }
    for (const Hex& h : r.hexes) {
      HexCorners k;
      for (int i = 0; i < 8; ++i) k[i] = x[h[i]];
      EXPECT_GE(hex_scaled_jacobian(k), 0.1) << c.what;
    }
  }
}

TEST(HexAdvance, SmallFrontsCloseHexByHex) {
  // Without the mapped core: every hex made one at a time, ending in pattern 0.
  const std::vector<Mesh> fronts = {
      unit_box(1, 1, 2),
      unit_box(2, 2, 1),
      unit_box(3, 3, 1),
      unit_box(2, 2, 2),
      unit_box(3, 3, 3),
      unit_box(4, 3, 2),
      voxel_ring(),
      shapes::voxel_surface({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}, {2, 0, 1}}),
      shapes::voxel_surface({{1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {1, 2, 0}})};
  for (std::size_t k = 0; k < fronts.size(); ++k) {
    const AdvanceResult r = run(fronts[k], element_only());
    ASSERT_TRUE(r.ok) << "front " << k << ": " << r.reason;
    EXPECT_EQ(r.element_hexes, r.hexes.size()) << "front " << k;
    EXPECT_EQ(kHexPatternNames[r.pattern.back()], std::string("0")) << names(r);
    EXPECT_EQ(r.hexes.size(),
              std::size_t(std::lround(enclosed_volume(fronts[k].nodes, fronts[k].quads))))
        << names(r);
  }
}

TEST(HexAdvance, RhombicDodecahedronIsFourRhombohedra) {
  // 12 rhombi, nodes of 3 and 4 faces: no sweep, no logical cube. Slabs across it (U-troughs of
  // surface nodes, first by priority) cross the front where their faces are split along the
  // other diagonal, so they are refused; the corner of three faces at a valence-3 node makes
  // the centre node and the other three rhombohedra close onto it.
  const Mesh s = shapes::rhombic_dodecahedron();
  const AdvanceResult r = run(s, element_only());
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.hexes.size(), 4u) << names(r);
  EXPECT_EQ(names(r), "5 2a 2 0");
}

TEST(HexAdvance, RegenerationTakesTheLastHexBack) {
  // A 3 x 3 x 2 box whose top interior node is dented to z = 1 and shifted by (0.5, 0.5): one
  // hex made leads to a place no hex can fill; taken back and barred, the next choice closes.
  const Mesh s = lattice_box(3, 3, 2, [](int i, int j, int k) {
    if (k == 2 && i == 1 && j == 1) return Vec3{1.5, 1.5, 1};
    return Vec3{double(i), double(j), double(k)};
  });
  const AdvanceResult r = run(s, element_only());
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.hexes.size(), 18u);
  EXPECT_GE(r.undone, 1u);
  AdvanceOptions none = element_only();
  none.max_undo = 0;
  std::vector<Vec3> x = s.nodes;
  const AdvanceResult stuck = advance_front(x, s.quads, fields_of(1), none);
  EXPECT_FALSE(stuck.ok);
  EXPECT_NE(stuck.reason.find("no front face can make a valid hex"), std::string::npos)
      << stuck.reason;
}

TEST(HexAdvance, AFrontItCannotCloseStopsCleanly) {
  // The cube-sphere without its mapped core: the element-by-element front gets stuck where its
  // fronts meet; it stops within its budget with one line saying why and what is left.
  const Mesh s = ball();
  std::vector<Vec3> x = s.nodes;
  AdvanceOptions o = element_only();
  o.max_undo = 8;
  const AdvanceResult r = advance_front(x, s.quads, fields_of(1), o);
  ASSERT_FALSE(r.ok) << "closes now: make this a closing test and find a front that does not";
  EXPECT_FALSE(r.left.empty());
  EXPECT_EQ(r.reason.find('\n'), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("faces left"), std::string::npos) << r.reason;
  EXPECT_LE(r.undone, 8u);
  // What was made is valid and conforming with what is left: hexes + left front = a closed
  // set of faces over the input.
  std::map<std::array<Index, 4>, int> count;
  for (const Hex& h : r.hexes)
    for (int i = 0; i < 6; ++i) ++count[face_key(h, i)];
  for (const Quad& q : r.left) ++count[quad_key(q)];
  for (const Quad& q : s.quads) ++count[quad_key(q)];
  for (const auto& [k, n] : count) EXPECT_EQ(n % 2, 0);
  // ... and the front left does not intersect itself (hexes are tested with their faces split
  // both ways, as they join the front split the other way).
  EXPECT_FALSE(find_self_intersection(x, r.left).has_value());
}
