#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ila/error.hpp"
#include "ila/io.hpp"

using namespace ila;

namespace {

const std::string kDir = std::string(ILA_TEST_DATA) + "/geometry/";
constexpr double kPi = 3.14159265358979323846;

/// The InputError message of reading `file` from tests/data/geometry, or "" when accepted.
std::string error_of(const std::string& file, const SizeFunction& size = {}) {
  try {
    read_geometry_2d(kDir + file, size);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(kDir + file + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg.substr(kDir.size() + file.size() + 2);
  }
  return "";
}

std::map<int, int> per_curve(const Domain2D& d) {
  std::map<int, int> n;
  for (const auto& l : d.loops)
    for (int t : l.curve_tags) ++n[t];
  return n;
}

/// The domain is the 4 x 3 plate minus a polygon inscribed in the radius 0.5 hole (n-gon area).
void expect_plate_area(const Domain2D& d) {
  ASSERT_EQ(d.loops.size(), 2u);
  const double hole = -signed_area(d.loops[1].points);
  const double n = static_cast<double>(d.loops[1].points.size());
  EXPECT_NEAR(domain_area(d), 12 - hole, 1e-9);
  EXPECT_LE(hole, kPi * 0.25);
  EXPECT_GE(hole, 0.25 * n / 2 * std::sin(2 * kPi / n) * 0.9);
}

/// Outer loop counter-clockwise, holes clockwise, even count, tags from `tags` only.
void expect_valid(const Domain2D& d) {
  ASSERT_FALSE(d.loops.empty());
  EXPECT_EQ(d.segment_count() % 2, 0u);
  EXPECT_GT(signed_area(d.loops[0].points), 0);
  for (std::size_t l = 1; l < d.loops.size(); ++l) EXPECT_LT(signed_area(d.loops[l].points), 0);
  for (const auto& l : d.loops) EXPECT_EQ(l.points.size(), l.curve_tags.size());
}

}  // namespace

TEST(GeometryGmsh, GeoWithHoleAndPhysicalCurves) {
  const Domain2D d = read_geometry_2d(kDir + "square_hole.geo", {});
  expect_valid(d);
  ASSERT_EQ(d.loops.size(), 2u);
  expect_plate_area(d);
  std::set<int> outer(d.loops[0].curve_tags.begin(), d.loops[0].curve_tags.end());
  std::set<int> hole(d.loops[1].curve_tags.begin(), d.loops[1].curve_tags.end());
  EXPECT_EQ(outer, (std::set<int>{1, 2, 3, 4}));
  EXPECT_EQ(hole, (std::set<int>{5, 6}));
  EXPECT_EQ(d.curve_names.at(1), "wall");
  EXPECT_EQ(d.curve_names.at(3), "wall");
  EXPECT_EQ(d.curve_names.at(4), "inlet");
  EXPECT_EQ(d.curve_names.at(5), "hole");
  EXPECT_EQ(d.curve_names.count(2), 0u);
  // The file's size (lc = 0.5): 8 segments on the 4-long bottom side.
  EXPECT_EQ(per_curve(d).at(1), 8);
  for (const Vec2 p : d.loops[1].points) EXPECT_NEAR(norm(p - Vec2{2, 1.5}), 0.5, 1e-9);
}

TEST(GeometryGmsh, SizeFunctionReplacesFileSizes) {
  const Domain2D d = read_geometry_2d(kDir + "square_hole.geo", [](Vec2) { return 0.25; });
  expect_valid(d);
  const auto n = per_curve(d);
  EXPECT_EQ(n.at(1), 16);
  EXPECT_EQ(n.at(2), 12);
  expect_plate_area(d);
  for (const Vec2 p : d.loops[1].points) EXPECT_NEAR(norm(p - Vec2{2, 1.5}), 0.5, 1e-9);
  // Coarser than the file's lc too: the file's sizes are off, not combined by a minimum.
  const Domain2D c = read_geometry_2d(kDir + "square_hole.geo", [](Vec2) { return 1.0; });
  expect_valid(c);
  EXPECT_EQ(per_curve(c).at(1), 4);
  // Graded: segments along the bottom grow with x.
  const Domain2D g =
      read_geometry_2d(kDir + "square_hole.geo", [](Vec2 p) { return 0.05 + 0.1 * p.x; });
  expect_valid(g);
  std::vector<double> lengths;
  const auto& l = g.loops[0];
  for (std::size_t i = 0; i < l.points.size(); ++i)
    if (l.curve_tags[i] == 1)
      lengths.push_back(norm(l.points[(i + 1) % l.points.size()] - l.points[i]));
  ASSERT_GT(lengths.size(), 5u);
  EXPECT_GT(lengths.back(), 3 * lengths.front());
}

TEST(GeometryGmsh, OddCountIsMadeEvenAndOrientationFixed) {
  // 3 + 3 + 3 + 2 segments, curve loop clockwise in the file.
  const Domain2D d = read_geometry_2d(kDir + "odd_square.geo", {});
  expect_valid(d);
  EXPECT_EQ(d.segment_count(), 12u);
  EXPECT_EQ(per_curve(d).at(4), 3);  // its 0.5-long segments were the longest
  EXPECT_NEAR(domain_area(d), 1.0, 1e-12);
}

TEST(GeometryGmsh, StepAndBrepLoad) {
  for (const char* f : {"plate_disk.step", "plate_disk.brep"}) {
    const Domain2D d = read_geometry_2d(kDir + f, [](Vec2) { return 0.2; });
    expect_valid(d);
    EXPECT_EQ(d.loops.size(), 2u) << f;
    expect_plate_area(d);
    EXPECT_EQ(d.loops[1].points.size(), 16u) << f;  // circumference pi at size 0.2
  }
}

TEST(GeometryGmsh, BadModelsAreRejectedWithOneLine) {
  EXPECT_EQ(error_of("syntax_error.geo"), "line 2: syntax error (;)");
  EXPECT_EQ(error_of("box.step"), "has 1 volume; ila quad needs a planar 2-D geometry");
  EXPECT_EQ(error_of("no_surface.geo"),
            "has no surface; ila quad needs one planar surface (e.g. a Plane Surface)");
  EXPECT_EQ(error_of("two_surfaces.geo"), "has 2 surfaces; only one is supported here");
  EXPECT_EQ(error_of("tilted.geo").rfind("surface 1 is not in a plane z = const", 0), 0u);
  EXPECT_EQ(error_of("square_hole.geo", [](Vec2 p) { return p.x > 3 ? -1.0 : 0.5; })
                .rfind("size is -1 at (", 0),
            0u);
  EXPECT_EQ(
      error_of("square_hole.geo", [](Vec2) { return 1e-9; }).rfind("the size is too small", 0), 0u);
  // The SDK was finalised after each error: a good file still reads.
  EXPECT_EQ(error_of("square_hole.geo"), "");
}

TEST(GeometryGmsh, PlanarFacesShareTheirCurvesAndAreEachEven) {
  // Two squares sharing curve 2 (x = 1) of 2 segments, every other curve 1: both faces odd.
  const PlanarFaces f = read_planar_faces(kDir + "odd_faces.geo", {});
  ASSERT_EQ(f.faces.size(), 2u);
  EXPECT_EQ(f.tags, (std::vector<int>{1, 2}));
  ASSERT_EQ(f.face_names.count(1), 1u);
  EXPECT_EQ(f.face_names.at(1), "left");
  for (const Domain2D& d : f.faces) {
    ASSERT_EQ(d.loops.size(), 1u);
    EXPECT_EQ(d.segment_count() % 2, 0u);
    EXPECT_EQ(per_curve(d).at(2), 2) << "the shared curve keeps its 2 segments";
    EXPECT_EQ(d.segment_count(), 6u);  // one of its own curves split once more
  }
  // The shared curve's points are the same in both faces.
  auto points_on = [](const Domain2D& d, int tag) {
    std::set<std::pair<double, double>> s;
    const auto& l = d.loops[0];
    for (std::size_t i = 0; i < l.points.size(); ++i)
      if (l.curve_tags[i] == tag) {
        const Vec2 a = l.points[i], b = l.points[(i + 1) % l.points.size()];
        s.insert({a.x, a.y});
        s.insert({b.x, b.y});
      }
    return s;
  };
  EXPECT_EQ(points_on(f.faces[0], 2), points_on(f.faces[1], 2));
  EXPECT_EQ(points_on(f.faces[0], 2).size(), 3u);
  // A JSON polygon is one face, tag 1; overlapping surfaces are refused by the mesher.
  const PlanarFaces one = read_planar_faces(kDir + "square_hole.geo", {});
  EXPECT_EQ(one.faces.size(), 1u);
}

TEST(GeometryGmsh, ResplitKeepsPointsOnTheTrueCurve) {
  // 8 + 3 segments is odd; the arc's chords are the longest, so the arc gets a 4th segment, with
  // its new points evaluated on the circle (not on the old chords) and evenly spaced.
  const Domain2D d = read_geometry_2d(kDir + "half_disk.geo", {});
  expect_valid(d);
  const auto n = per_curve(d);
  EXPECT_EQ(n.at(2), 8);
  ASSERT_EQ(n.at(1), 4);
  const auto& l = d.loops[0];
  for (std::size_t i = 0; i < l.points.size(); ++i) {
    EXPECT_NEAR(l.points[i].y >= 1e-12 ? norm(l.points[i]) : 1.0, 1.0, 1e-9);
    if (l.curve_tags[i] == 1) {
      EXPECT_NEAR(norm(l.points[(i + 1) % l.points.size()] - l.points[i]), 2 * std::sin(kPi / 8),
                  1e-6);
    }
  }
}

// Physical groups of several entities are one group in the output: composite-plate's matrix is
// `Physical Surface("matrix") = {4, 5}` (two fragments), written once with one physical tag
// (before 2026-12-19 its quads kept the entity tags 4 and 5: two groups named "matrix").
TEST(GeometryGmsh, PhysicalGroupsOfSeveralEntitiesAreOneGroup) {
  const PlanarFaces f = read_planar_faces(std::string(ILA_EXAMPLES) + "/composite-plate.geo", {});
  ASSERT_EQ(f.groups.count({2, 4}), 1u);
  ASSERT_EQ(f.groups.count({2, 5}), 1u);
  EXPECT_EQ(f.groups.at({2, 4}), f.groups.at({2, 5}));
  EXPECT_NE(f.groups.at({2, 4}), f.groups.at({2, 2}));  // the inclusion is its own group
  Mesh m;
  m.kind = MeshKind::Planar;
  for (int i = 0; i < 4; ++i) m.add_node({double(i), 0, 0});
  m.quads = {{0, 1, 2, 3}, {0, 1, 2, 3}, {0, 1, 2, 3}};
  m.quad_tags = {4, 5, 2};
  m.segs = {{0, 1}};
  m.seg_tags = {7};  // no physical curves in the file: curve tags stay
  m.names = {{{2, 4}, "matrix"}, {{2, 5}, "matrix"}, {{2, 2}, "inclusion"}};
  apply_physical_groups(m, f.groups);
  const int matrix = f.groups.at({2, 4});
  EXPECT_EQ(m.quad_tags, (std::vector<int>{matrix, matrix, f.groups.at({2, 2})}));
  EXPECT_EQ(m.seg_tags, (std::vector<int>{7}));
  EXPECT_EQ(m.names.size(), 2u);
  EXPECT_EQ(m.names.at({2, matrix}), "matrix");
  // An entity in no group of a dimension that has groups is written with tag 0.
  Mesh other = m;
  other.quad_tags = {99, 99, 99};
  apply_physical_groups(other, f.groups);
  EXPECT_EQ(other.quad_tags, (std::vector<int>{0, 0, 0}));
}
