#include <fmt/format.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ila/error.hpp"
#include "ila/io.hpp"
#include "io/geometry2d.hpp"

using namespace ila;

namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}
bool within(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
/// Segments a-b and c-d share a point (brute-force reference).
bool meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
               o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}
/// The polygon is simple: O(n^2) reference of what check_and_orient tests with buckets.
bool simple(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec2 a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
      if (j == i + 1 || (i == 0 && j == n - 1)) {
        // Neighbours: only folding back along one line counts.
        const bool i_first = j == i + 1;
        const Vec2 u = i_first ? b - a : d - c, v = i_first ? d - c : b - a;
        if (cross(u, v) == 0 && dot(u, v) < 0) return false;
        continue;
      }
      if (meet(a, b, c, d)) return false;
    }
  return true;
}

}  // namespace

RC_GTEST_PROP(GeometryChecks, BucketedTestAgreesWithBruteForce, ()) {
  const int n = *rc::gen::inRange(3, 40);
  const int span = *rc::gen::inRange(3, 30);  // small integer grids: many collinear cases
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const Vec2 p{static_cast<double>(*rc::gen::inRange(0, span)),
                 static_cast<double>(*rc::gen::inRange(0, span))};
    if (pts.empty() || !(pts.back() == p)) pts.push_back(p);
  }
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  RC_PRE(pts.size() >= 3);
  std::vector<BoundaryLoop> loops(1);
  loops[0].points = pts;
  for (std::size_t i = 0; i < pts.size(); ++i)
    loops[0].curve_tags.push_back(static_cast<int>(i + 1));
  std::string error;
  try {
    geometry::check_and_orient(loops, "p", "edge", false);
  } catch (const InputError& e) {
    error = e.what();
  }
  RC_PRE(error.find("zero area") == std::string::npos);
  RC_ASSERT(error.empty() == simple(pts));
  if (error.empty()) RC_ASSERT(signed_area(loops[0].points) > 0);
}

RC_GTEST_PROP(GeometryChecks, StarPolygonsDiscretiseEvenKeepingAreaAndEdges, ()) {
  const int n = *rc::gen::inRange(3, 60);
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(*rc::gen::inRange(0, 100000) * 2 * M_PI / 100000);
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
  RC_PRE(angles.size() >= 3);
  const bool clockwise = *rc::gen::arbitrary<bool>();
  std::vector<Vec2> input;
  std::string text = "[[";
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double a = clockwise ? -angles[i] : angles[i];
    const double r = 0.5 + *rc::gen::inRange(0, 1000) / 500.0;
    input.push_back({r * std::cos(a), r * std::sin(a)});
    text += fmt::format("{}[{:.17g}, {:.17g}]", i ? ", " : "", input.back().x, input.back().y);
  }
  text += "]]";
  const auto dir = std::filesystem::path(::testing::TempDir()) / "ila_geometry_checks";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "star.json").string();
  std::ofstream(path) << text;
  const double h = 0.02 + *rc::gen::inRange(0, 1000) / 1000.0;
  const bool graded = *rc::gen::arbitrary<bool>();
  const SizeFunction size = [h, graded](Vec2 p) { return graded ? h * (1 + std::abs(p.x)) : h; };
  Domain2D d;
  try {
    d = read_geometry_2d(path, size);
  } catch (const InputError&) {
    RC_DISCARD("not a simple polygon (an edge spans more than half a turn)");
  }
  RC_ASSERT(d.segment_count() % 2 == 0u);
  RC_ASSERT(signed_area(d.loops[0].points) > 0);
  RC_ASSERT(std::abs(domain_area(d) - std::abs(signed_area(input))) < 1e-9);
  // Every segment lies on the input edge its tag names (tags follow edges when reversed).
  const BoundaryLoop& l = d.loops[0];
  for (std::size_t i = 0; i < l.points.size(); ++i) {
    const std::size_t e = static_cast<std::size_t>(l.curve_tags[i] - 1);
    const Vec2 a = input[e], b = input[(e + 1) % input.size()];
    for (const Vec2 p : {l.points[i], l.points[(i + 1) % l.points.size()]})
      RC_ASSERT(std::abs(cross(b - a, p - a)) <= 1e-9 * (1 + norm(b - a)));
  }
}
