#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "ila/error.hpp"
#include "ila/io.hpp"

using namespace ila;

namespace {

/// Write `text` to a fresh file in the test temp folder and return its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "ila_geometry_json";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

/// The InputError message of reading `text` as a JSON polygon, or "" when it is accepted.
std::string error_of(const std::string& text, const SizeFunction& size = {}) {
  const std::string path = write_temp("bad.json", text);
  try {
    read_geometry_2d(path, size);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg.substr(path.size() + 2);
  }
  return "";
}

/// Segments per curve tag.
std::map<int, int> per_curve(const Domain2D& d) {
  std::map<int, int> n;
  for (const auto& l : d.loops)
    for (int t : l.curve_tags) ++n[t];
  return n;
}

SizeFunction constant(double h) {
  return [h](Vec2) { return h; };
}

}  // namespace

TEST(GeometryJson, SquareWithHoleObjectForm) {
  // Outer given clockwise and hole counter-clockwise: both get fixed.
  const std::string path = write_temp("square_hole.json", R"({
    "outer": [[0, 0], [0, 4], [4, 4], [4, 0], [0, 0]],
    "holes": [[[1, 1], [2, 1], [2, 2], [1, 2]]],
    "size": 0.5,
    "curve_names": {"1": "left", "5": "hole bottom"}})");
  const Domain2D d = read_geometry_2d(path, {});
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.source, path);
  EXPECT_EQ(d.segment_count() % 2, 0u);
  EXPECT_EQ(d.loops[0].points.size(), 32u);
  EXPECT_EQ(d.loops[1].points.size(), 8u);
  EXPECT_GT(signed_area(d.loops[0].points), 0);
  EXPECT_LT(signed_area(d.loops[1].points), 0);
  EXPECT_NEAR(domain_area(d), 15.0, 1e-12);
  const auto n = per_curve(d);
  for (int t = 1; t <= 4; ++t) EXPECT_EQ(n.at(t), 8) << t;
  for (int t = 5; t <= 8; ++t) EXPECT_EQ(n.at(t), 2) << t;
  EXPECT_EQ(d.curve_names.at(1), "left");
  EXPECT_EQ(d.curve_names.at(5), "hole bottom");
  // Every segment of curve 1 lies on the input edge (0,0)-(0,4).
  for (std::size_t i = 0; i < d.loops[0].points.size(); ++i)
    if (d.loops[0].curve_tags[i] == 1) {
      EXPECT_EQ(d.loops[0].points[i].x, 0.0);
      EXPECT_EQ(d.loops[0].points[(i + 1) % 32].x, 0.0);
    }
  // The caller's size function overrides the file's size.
  const Domain2D c = read_geometry_2d(path, constant(1.0));
  EXPECT_EQ(c.loops[0].points.size(), 16u);
  EXPECT_EQ(c.loops[1].points.size(), 4u);
}

TEST(GeometryJson, CurveSizesAndNoSizes) {
  const std::string path = write_temp("sizes.json", R"({
    "outer": [[0, 0], [4, 0], [4, 4], [0, 4]], "curve_sizes": {"1": 0.25}})");
  const Domain2D d = read_geometry_2d(path, {});
  const auto n = per_curve(d);
  EXPECT_EQ(n.at(1), 16);
  EXPECT_EQ(n.at(2), 2);
  EXPECT_EQ(n.at(3), 1);
  EXPECT_EQ(n.at(4), 1);
  // 19 is odd: one more on curve 2, longest relative to the mean segment length (no target).
  EXPECT_EQ(d.segment_count(), 20u);
}

TEST(GeometryJson, OddCountGetsOneMoreSegmentWhereItHurtsLeast) {
  // Edges 3, sqrt(10) ~ 3.16 and 1 at size 1: 3 + 3 + 1 = 7 segments, odd. The hypotenuse
  // (curve 2) has the longest segments relative to the size, so it gets the extra one.
  const std::string path = write_temp("triangle.json", "[[[0, 0], [3, 0], [0, 1]]]");
  const Domain2D d = read_geometry_2d(path, constant(1.0));
  EXPECT_EQ(d.segment_count(), 8u);
  const auto n = per_curve(d);
  EXPECT_EQ(n.at(1), 3);
  EXPECT_EQ(n.at(2), 4);
  EXPECT_EQ(n.at(3), 1);
  // Without sizes a polygon is its own discretisation; the longest edge is split.
  const Domain2D raw = read_geometry_2d(path, {});
  EXPECT_EQ(raw.segment_count(), 4u);
  EXPECT_EQ(per_curve(raw).at(2), 2);
}

TEST(GeometryJson, GradedSplitFollowsTheSize) {
  const std::string path = write_temp("strip.json", "[[[0, 0], [10, 0], [10, 0.5], [0, 0.5]]]");
  const SizeFunction h = [](Vec2 p) { return 0.1 + 0.1 * p.x; };
  const Domain2D d = read_geometry_2d(path, h);
  EXPECT_EQ(d.segment_count() % 2, 0u);
  const BoundaryLoop& l = d.loops[0];
  std::vector<double> xs;
  for (std::size_t i = 0; i < l.points.size(); ++i)
    if (l.curve_tags[i] == 1) xs.push_back(l.points[i].x);
  xs.push_back(10);
  // n = round(integral of dx / (0.1 + 0.1 x)) = round(10 ln 11) = 24.
  ASSERT_EQ(xs.size(), 25u);
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double len = xs[i + 1] - xs[i];
    const double mid = 0.5 * (xs[i] + xs[i + 1]);
    EXPECT_NEAR(len / h({mid, 0}), 10 * std::log(11.0) / 24, 0.02) << i;  // equal ∫ds/h
  }
}

TEST(GeometryJson, SharedPolygonsLoadWithEvenCounts) {
  const std::string dir = std::string(ILA_SHARED_DATA) + "/polygons/";
  const auto t0 = std::chrono::steady_clock::now();
  const Domain2D dude = read_geometry_2d(dir + "dude.json", constant(6.0));
  EXPECT_EQ(dude.loops.size(), 3u);
  EXPECT_EQ(dude.segment_count() % 2, 0u);
  EXPECT_GT(signed_area(dude.loops[0].points), 0);
  EXPECT_LT(signed_area(dude.loops[1].points), 0);
  const Domain2D raw = read_geometry_2d(dir + "dude.json", {});
  EXPECT_EQ(raw.segment_count() % 2, 0u);
  EXPECT_GE(raw.segment_count(), 94u);
  const Domain2D hilbert = read_geometry_2d(dir + "hilbert.json", constant(0.25));
  EXPECT_EQ(hilbert.loops.size(), 1u);
  EXPECT_EQ(hilbert.segment_count() % 2, 0u);
  EXPECT_GT(hilbert.segment_count(), 4 * 1000u);
  EXPECT_NEAR(domain_area(hilbert), domain_area(read_geometry_2d(dir + "hilbert.json", {})), 1e-9);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 2.0);
}

TEST(GeometryJson, LargeLoopsAreCheckedFast) {
  // A 4000-gon with a few thousand tiny holes... a zig-zag comb of 20000 vertices.
  std::string text = "[[";
  const int teeth = 5000;
  for (int i = 0; i < teeth; ++i)
    text +=
        fmt::format("[{}, 0], [{}, 10], [{}, 10], [{}, 1], ", 2 * i, 2 * i, 2 * i + 1, 2 * i + 1);
  text += fmt::format("[{}, 1], [{}, -1], [0, -1]]]", 2 * teeth, 2 * teeth);
  const std::string path = write_temp("comb.json", text);
  const auto t0 = std::chrono::steady_clock::now();
  const Domain2D d = read_geometry_2d(path, {});
  EXPECT_EQ(d.segment_count() % 2, 0u);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST(GeometryJson, BadPolygonsAreRejectedWithOneLine) {
  EXPECT_EQ(error_of("[[[0, 0], [1, 0], [0, 0]]]"),
            "the outer loop has 2 distinct points; a loop needs at least 3");
  EXPECT_EQ(error_of("[[[0, 0], [1, 1], [2, 2], [3, 3]]]"), "the outer loop has zero area");
  EXPECT_EQ(error_of("[[[0, 0], [2, 2], [2, 0], [0, 2]]]"),
            "the outer loop intersects itself: edges 1 and 3 cross near (1, 1)");
  EXPECT_EQ(error_of("[[[0, 0], [4, 0], [4, 4], [0, 4]], [[5, 5], [6, 5], [6, 6]]]"),
            "hole 1 lies outside the outer loop");
  EXPECT_EQ(error_of("[[[0, 0], [4, 0], [4, 4], [0, 4]], [[3, 1], [5, 1], [5, 2], [3, 2]]]"),
            "hole 1 and the outer loop intersect: edges 5 and 2 cross near (4, 1)");
  EXPECT_EQ(error_of("[[[0, 0], [9, 0], [9, 9], [0, 9]], [[1, 1], [4, 1], [4, 4], [1, 4]],"
                     " [[3, 3], [6, 3], [6, 6], [3, 6]]]"),
            "holes 1 and 2 overlap: edges 6 and 9 cross near (4, 3)");
  EXPECT_EQ(error_of("[[[0, 0], [9, 0], [9, 9], [0, 9]], [[1, 1], [8, 1], [8, 8], [1, 8]],"
                     " [[3, 3], [6, 3], [6, 6], [3, 6]]]"),
            "hole 2 lies inside hole 1");
  EXPECT_EQ(error_of("[[[0, 0], [4, 0], [4, 4], [2, 4], [2, 6], [2, 2], [0, 4]]]"),
            "the outer loop intersects itself: edges 3 and 5 touch at (2, 4)");
  // A spike folding back on its own line also touches its other neighbour: either is reported.
  EXPECT_EQ(error_of("[[[0, 0], [4, 0], [4, 4], [4, 6], [4, 2]]]").rfind("the outer loop ", 0), 0u);
  EXPECT_EQ(error_of("[[[0, 0], [4, 0], [2, 2], [4, 4], [0, 4], [2, 2]]]"),
            "the outer loop intersects itself: edges 2 and 6 touch at (2, 2)");
  EXPECT_EQ(error_of("[[[0, 0], [1e999, 0], [0, 1]]]"),
            "invalid JSON: number overflow parsing '1e999'");
  EXPECT_EQ(error_of("[[[0, 0], [1, 0], [0, \"a\"]]]"),
            "outer loop point 3 must be [x, y] with two numbers");
  EXPECT_EQ(error_of("[[[0, 0], [1, 0], [0, 1]]").rfind("invalid JSON: parse error", 0), 0u);
  EXPECT_EQ(error_of(R"({"outer": [[0, 0], [1, 0], [0, 1]], "hole": []})"),
            "unknown key \"hole\" (expected outer, holes, size, curve_sizes, curve_names)");
  EXPECT_EQ(error_of(R"({"holes": []})"), "missing \"outer\" ring");
  EXPECT_EQ(error_of(R"({"outer": [[0, 0], [1, 0], [0, 1]], "size": -1})"),
            "size -1 must be finite and > 0");
  EXPECT_EQ(error_of(R"({"outer": [[0, 0], [1, 0], [0, 1]], "curve_sizes": {"4": 1}})"),
            "curve_sizes refers to curve 4, but the curves are 1..3");
  EXPECT_EQ(error_of("[[[0, 0], [1, 0], [0, 1]]]", [](Vec2) { return 0.0; }),
            "size is 0 at (0, 0); it must be finite and > 0");
  EXPECT_EQ(
      error_of("[[[0, 0], [1, 0], [0, 1]]]", constant(1e-9)).rfind("the size is too small", 0), 0u);
  EXPECT_EQ(error_of("[]"), "no rings");
  EXPECT_EQ(error_of("3"), "a polygon must be an array of rings or an object with \"outer\"");
}

TEST(GeometryJson, FileProblems) {
  try {
    read_geometry_2d("/nonexistent/x.json", {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.json: cannot open (no such file)");
  }
  const std::string path = write_temp("x.dxf", "");
  try {
    read_geometry_2d(path, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown geometry format \".dxf\""), std::string::npos);
  }
}

// A polygon's physical groups are its curve names: edges that share a name are one group, tagged
// by the smallest of their tags; unnamed edges are groups of their own.
TEST(GeometryJson, EdgesSharingANameAreOneGroup) {
  const std::string path = write_temp("named.json", R"({
    "outer": [[0, 0], [4, 0], [4, 4], [0, 4]], "size": 1,
    "curve_names": {"2": "walls", "4": "walls", "1": "floor"}})");
  const PlanarFaces f = read_planar_faces(path, {});
  EXPECT_EQ(f.groups.at({1, 1}), 1);
  EXPECT_EQ(f.groups.at({1, 2}), 2);
  EXPECT_EQ(f.groups.at({1, 3}), 3);
  EXPECT_EQ(f.groups.at({1, 4}), 2);
}
