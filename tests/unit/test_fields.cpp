#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <string>

#include "domains.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"

using namespace ila;

namespace {

/// The InputError message of f(), or "" when it does not throw.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// A 10 x 10 square, one curve per side (1 bottom, 2 right, 3 top, 4 left), 10 segments a side.
Domain2D square10() {
  Domain2D d;
  BoundaryLoop l;
  const Vec2 corners[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < 10; ++i) {
      l.points.push_back(corners[s] + (i / 10.0) * (corners[(s + 1) % 4] - corners[s]));
      l.curve_tags.push_back(s + 1);
    }
  d.loops.push_back(l);
  d.source = "square";
  return d;
}

FieldsConfig size_config(const std::string& json) {
  return parse_fields_json(json, "f.json");
}

}  // namespace

TEST(GridField, ExactOnLinearFunctions2D) {
  const Box box{{-1, 2, 0}, {3, 3.5, 0}};
  auto f = [](Vec3 p) { return 0.3 + 2.0 * p.x - 1.5 * p.y; };
  const GridField g = GridField::sample(box, 7, 2, f);
  for (double x = -1; x <= 3; x += 0.137)
    for (double y = 2; y <= 3.5; y += 0.091) EXPECT_NEAR(g.at({x, y, 5}), f({x, y, 0}), 1e-12);
}

TEST(GridField, ExactOnLinearFunctions3D) {
  const Box box{{0, 0, 0}, {1, 2, 3}};
  auto f = [](Vec3 p) { return 1 + p.x - 2 * p.y + 0.5 * p.z; };
  const GridField g = GridField::sample(box, 5, 3, f);
  for (double x = 0; x <= 1; x += 0.13)
    for (double y = 0; y <= 2; y += 0.17)
      for (double z = 0; z <= 3; z += 0.23) EXPECT_NEAR(g.at({x, y, z}), f({x, y, z}), 1e-12);
}

RC_GTEST_PROP(GridField, BilinearIsExactOnRandomLinearFunctions, ()) {
  const double a = *rc::gen::inRange(-100, 100), b = *rc::gen::inRange(-100, 100),
               c = *rc::gen::inRange(-100, 100);
  const int cells = *rc::gen::inRange(1, 40);
  const double w = 0.5 + *rc::gen::inRange(0, 100), h = 0.5 + *rc::gen::inRange(0, 100);
  const Box box{{-w / 3, h / 7, 0}, {w - w / 3, h + h / 7, 0}};
  auto f = [&](Vec3 p) { return a + b * p.x + c * p.y; };
  const GridField g = GridField::sample(box, cells, 2, f);
  const double s = *rc::gen::inRange(0, 1000) / 1000.0, t = *rc::gen::inRange(0, 1000) / 1000.0;
  const Vec3 p{box.lo.x + s * w, box.lo.y + t * h, 0};
  RC_ASSERT(std::abs(g.at(p) - f(p)) <=
            1e-9 * (1 + std::abs(a) + std::abs(b) * w + std::abs(c) * h));
}

TEST(GridField, ClampedOutsideAndCoversGrownBox) {
  const Box box{{0, 0, 0}, {10, 5, 0}};
  auto f = [](Vec3 p) { return p.x + 10 * p.y; };
  const GridField g = GridField::sample(box, 10, 2, f);
  // Grown by one cell (1 unit) per side: exact up to -1 and 11, clamped beyond.
  EXPECT_NEAR(g.at({-1, -1, 0}), -11, 1e-12);
  EXPECT_NEAR(g.at({11, 6, 0}), 71, 1e-12);
  EXPECT_NEAR(g.at({-50, 2, 0}), g.at({-1, 2, 0}), 1e-12);
  EXPECT_NEAR(g.at({500, 300, 0}), g.at({11, 6, 0}), 1e-12);
  EXPECT_DOUBLE_EQ(g.min_value(), -11);
  EXPECT_DOUBLE_EQ(g.max_value(), 71);
}

TEST(Fields, ConstantAndDefaults) {
  const Box box{{0, 0, 0}, {1, 1, 0}};
  const Fields f = Fields::constant(0.25, box, 2);
  EXPECT_DOUBLE_EQ(f.size({0.3, 0.7, 0}), 0.25);
  EXPECT_DOUBLE_EQ(f.aspect({0.3, 0.7, 0}), 1.0);
  EXPECT_FALSE(f.has_aspect());
  EXPECT_FALSE(f.has_priority());
  EXPECT_DOUBLE_EQ(f.priority({0.3, 0.7, 0}), 0.0);
}

TEST(Fields, ExpressionEvaluation) {
  const Box box{{0, 0, 0}, {10, 4, 0}};
  const FieldsConfig c =
      size_config(R"({"size": "0.1+0.05*x", "priority": "y", "aspect": 2, "grid_cells": 20})");
  const Fields f = Fields::build(c, box, 2, {}, 1.0);
  EXPECT_NEAR(f.size({0, 0, 0}), 0.1, 1e-12);
  EXPECT_NEAR(f.size({3.3, 1, 0}), 0.1 + 0.05 * 3.3, 1e-12);
  EXPECT_NEAR(f.size({10, 4, 0}), 0.6, 1e-12);
  EXPECT_TRUE(f.has_priority());
  EXPECT_NEAR(f.priority({1, 2.5, 0}), 2.5, 1e-12);
  EXPECT_TRUE(f.has_aspect());
  EXPECT_DOUBLE_EQ(f.aspect({5, 2, 0}), 2.0);
}

TEST(Fields, ExpressionInThreeDimensionsUsesZ) {
  const Box box{{0, 0, 0}, {1, 1, 1}};
  const FieldsConfig c = size_config(R"({"size": "1+x+2*y+3*z", "grid_cells": 4})");
  const Fields f = Fields::build(c, box, 3, {}, 1.0);
  EXPECT_NEAR(f.size({0.5, 0.25, 0.125}), 1 + 0.5 + 0.5 + 0.375, 1e-12);
}

TEST(Fields, BadExpressionNamesFieldAndPosition) {
  EXPECT_EQ(error_of([] { validate_expression("x+*2", "size expression"); }),
            "size expression \"x+*2\": unexpected operator \"*\" at position 3");
  EXPECT_EQ(error_of([] { size_config(R"({"size": "x+*2"})"); }),
            "f.json: size expression \"x+*2\": unexpected operator \"*\" at position 3");
  EXPECT_EQ(error_of([] { size_config(R"({"aspect": "1+q"})"); }),
            "f.json: aspect expression \"1+q\": unexpected token \"q\" at position 3");
  EXPECT_NE(error_of([] { size_config(R"({"priority": "sin(x"})"); }).find("priority expression"),
            std::string::npos);
  EXPECT_EQ(error_of([] { size_config(R"({"size": "  "})"); }), "f.json: size expression is empty");
}

TEST(Fields, RejectsNonPositiveOrNonFiniteSizes) {
  const Box box{{0, 0, 0}, {10, 10, 0}};
  FieldsConfig c;
  c.size.kind = FieldSpec::Kind::Expression;
  c.size.expression = "x-5";
  std::string e = error_of([&] { Fields::build(c, box, 2, {}, 1.0); });
  EXPECT_EQ(e.rfind("size field is -5 at (0, 0)", 0), 0u) << e;
  c.size.expression = "sqrt(x-3)";
  e = error_of([&] { Fields::build(c, box, 2, {}, 1.0); });
  EXPECT_EQ(e.rfind("size field is ", 0), 0u) << e;
  EXPECT_NE(e.find("nan"), std::string::npos) << e;
  c.size.expression = "1/(x-x)";
  EXPECT_NE(error_of([&] { Fields::build(c, box, 2, {}, 1.0); }), "");
  FieldsConfig a;
  a.aspect.kind = FieldSpec::Kind::Constant;
  a.aspect.value = 0;
  EXPECT_EQ(error_of([&] { Fields::build(a, box, 2, {}, 1.0); }).rfind("aspect field", 0), 0u);
  FieldsConfig p;
  p.priority.kind = FieldSpec::Kind::Expression;
  p.priority.expression = "-x";  // any finite priority is fine, negative too
  EXPECT_EQ(error_of([&] { Fields::build(p, box, 2, {}, 1.0); }), "");
  p.priority.expression = "ln(x)";
  EXPECT_EQ(error_of([&] { Fields::build(p, box, 2, {}, 1.0); }).rfind("priority field", 0), 0u);
  EXPECT_NE(error_of([&] { Fields::build(FieldsConfig{}, box, 2, {}, 0.0); }), "");
  EXPECT_NE(error_of([] { size_config(R"({"size": -1})"); }), "");
  EXPECT_NE(error_of([] {
              size_config(R"({"size": {"base": 1, "rules": [{"curve": 1,
            "value": 0, "distance": 1}]}})");
            }),
            "");
}

TEST(Fields, RulesBlendLinearlyOverDistance) {
  const Domain2D d = square10();
  FieldsConfig c = size_config(
      R"({"size": {"base": 1.0, "rules": [{"curve": 1, "value": 0.2, "distance": 2.0}]},
          "grid_cells": 10})");
  const Fields f = Fields::from_boundary(d, c);
  EXPECT_NEAR(f.size({5, 0, 0}), 0.2, 1e-12);
  EXPECT_NEAR(f.size({5, 1, 0}), 0.6, 1e-12);
  EXPECT_NEAR(f.size({5, 2, 0}), 1.0, 1e-12);
  EXPECT_NEAR(f.size({5, 7, 0}), 1.0, 1e-12);
  // Outside the curve's ends the distance is to the end point: (-1, -1) is sqrt(2) from (0, 0).
  EXPECT_NEAR(f.size({-1, -1, 0}), 1.0 - (1 - std::sqrt(2.0) / 2) * 0.8, 1e-12);
}

TEST(Fields, RefiningRulesWinOverCoarseningRulesAndStayContinuous) {
  const Domain2D d = square10();
  // Coarsen near the bottom (curve 1) and refine near the left side (curve 4).
  const FieldsConfig c = size_config(R"({"size": {"base": 1.0, "rules": [
      {"curve": 1, "value": 3.0, "distance": 4.0}, {"curve": 4, "value": 0.5, "distance": 4.0}]},
      "grid_cells": 10})");
  const Fields f = Fields::from_boundary(d, c);
  EXPECT_NEAR(f.size({0, 0, 0}), 0.5, 1e-12);   // on both: the finer wins
  EXPECT_NEAR(f.size({8, 0, 0}), 3.0, 1e-12);   // only the coarsening rule
  EXPECT_NEAR(f.size({0, 8, 0}), 0.5, 1e-12);   // only the refining rule
  EXPECT_NEAR(f.size({2, 2, 0}), 0.75, 1e-12);  // refinement (m = 0.5) beats coarsening (2.0)
  EXPECT_NEAR(f.size({8, 8, 0}), 1.0, 1e-12);   // neither
  // Continuity: no jumps between neighbouring probes along a diagonal sweep.
  double prev = f.size({0, 0, 0});
  for (double t = 0.01; t <= 10; t += 0.01) {
    const double v = f.size({t, 0.5 * t, 0});
    EXPECT_LT(std::abs(v - prev), 0.05) << t;
    prev = v;
  }
}

TEST(Fields, RulesInThreeDimensionsAndUnknownEntities) {
  RuleGeometry g;
  g.entities.push_back({7, {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}});
  const Box box{{0, 0, 0}, {1, 1, 1}};
  FieldsConfig c = size_config(
      R"({"size": {"base": 0.5, "rules": [{"surface": 7, "value": 0.1, "distance": 0.5}]},
          "grid_cells": 4})");
  const Fields f = Fields::build(c, box, 3, g, 1.0);
  EXPECT_NEAR(f.size({0.5, 0, 0}), 0.1, 1e-12);
  EXPECT_NEAR(f.size({0.5, 0, 0.25}), 0.3, 1e-12);
  EXPECT_NEAR(f.size({0.5, 0.5, 1}), 0.5, 1e-12);
  c.size.rules[0].entity = 8;
  EXPECT_EQ(error_of([&] { Fields::build(c, box, 3, g, 1.0); }),
            "size rule 1: surface 8 does not exist");
}

TEST(Fields, AspectRulesForBoundaryLayers) {
  const FieldsConfig c = size_config(
      R"({"size": 1, "aspect": {"base": 1, "rules": [{"curve": 2, "value": 0.2, "distance": 1}]}})");
  const Fields f = Fields::from_boundary(square10(), c);
  EXPECT_TRUE(f.has_aspect());
  EXPECT_NEAR(f.aspect({10, 5, 0}), 0.2, 1e-9);
  EXPECT_NEAR(f.aspect({5, 5, 0}), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.size({5, 5, 0}), 1.0);
}

TEST(FieldsJson, FullDocument) {
  const FieldsConfig c = size_config(R"({
    "size": {"base": 1.0, "rules": [{"curve": 3, "value": 0.2, "distance": 2.0}]},
    "aspect": "1+0.1*x", "priority": "z", "grid_cells": 32})");
  EXPECT_EQ(c.size.kind, FieldSpec::Kind::Rules);
  EXPECT_DOUBLE_EQ(c.size.value, 1.0);
  ASSERT_EQ(c.size.rules.size(), 1u);
  EXPECT_EQ(c.size.rules[0].entity, 3);
  EXPECT_DOUBLE_EQ(c.size.rules[0].value, 0.2);
  EXPECT_DOUBLE_EQ(c.size.rules[0].distance, 2.0);
  EXPECT_EQ(c.aspect.kind, FieldSpec::Kind::Expression);
  EXPECT_EQ(c.priority.kind, FieldSpec::Kind::Expression);
  EXPECT_EQ(c.priority.expression, "z");
  EXPECT_EQ(c.grid_cells, 32);
  const FieldsConfig b = size_config(R"({"size": 0.5, "priority": "boundary"})");
  EXPECT_EQ(b.size.kind, FieldSpec::Kind::Constant);
  EXPECT_EQ(b.priority.kind, FieldSpec::Kind::Unset);
  EXPECT_EQ(b.aspect.kind, FieldSpec::Kind::Unset);
  EXPECT_EQ(b.grid_cells, 64);
  EXPECT_EQ(size_config("{}").size.kind, FieldSpec::Kind::Unset);
}

TEST(FieldsJson, BadDocumentsGiveOneLineNamingTheFile) {
  const char* bad[] = {
      "{\"size\": ",
      "[1, 2]",
      R"({"sise": 1})",
      R"({"size": true})",
      R"({"size": [1]})",
      R"({"grid_cells": 0})",
      R"({"grid_cells": 2.5})",
      R"({"size": {"rules": []}})",
      R"({"size": {"base": 1, "rules": [{"value": 1, "distance": 1}]}})",
      R"({"size": {"base": 1, "rules": [{"curve": 1, "value": 1, "distance": 0}]}})",
      R"({"size": {"base": 1, "rules": [{"curve": 1, "value": 1, "distance": 1, "x": 0}]}})",
      R"({"size": {"base": 1, "rules": {}}})",
      R"({"size": {"base": 1, "extra": {}}})",
      R"({"size": {"base": 1, "rules": [{"curve": "a", "value": 1, "distance": 1}]}})",
  };
  for (const char* text : bad) {
    const std::string e = error_of([&] { size_config(text); });
    EXPECT_EQ(e.rfind("f.json: ", 0), 0u) << text << " -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_EQ(error_of([] { size_config(R"({"sise": 1})"); }),
            "f.json: unknown key \"sise\" (expected size, aspect, priority, grid_cells)");
  EXPECT_EQ(
      error_of([] { size_config("{\"size\": "); }).rfind("f.json: invalid JSON: parse error", 0),
      0u);
}

TEST(BoundarySizeField, BoundedSmoothAndLocal) {
  // Fine bottom side (segments 0.1), coarse elsewhere (1.0).
  Domain2D d;
  BoundaryLoop l;
  for (int i = 0; i < 100; ++i) l.points.push_back({0.1 * i, 0}), l.curve_tags.push_back(1);
  for (int i = 0; i < 10; ++i) l.points.push_back({10, 1.0 * i}), l.curve_tags.push_back(2);
  for (int i = 0; i < 10; ++i) l.points.push_back({10 - 1.0 * i, 10}), l.curve_tags.push_back(3);
  for (int i = 0; i < 10; ++i) l.points.push_back({0, 10 - 1.0 * i}), l.curve_tags.push_back(4);
  d.loops.push_back(l);
  const GridField g = boundary_size_field(d, 40);
  EXPECT_GE(g.min_value(), 0.1 - 1e-12);
  EXPECT_LE(g.max_value(), 1.0 + 1e-12);
  EXPECT_LT(g.at({5, 0, 0}), 0.2);    // near the fine side: about its segment length
  EXPECT_GT(g.at({5, 9.5, 0}), 0.8);  // near the coarse side
  const double mid = g.at({5, 5, 0});
  EXPECT_GT(mid, 0.2);
  EXPECT_LT(mid, 0.9);
  // Monotone from fine to coarse along the middle vertical.
  for (double y = 0.5; y < 9.5; y += 0.5) EXPECT_LE(g.at({5, y, 0}), g.at({5, y + 0.5, 0}) + 1e-9);
  // from_boundary uses it when no size is given.
  const Fields f = Fields::from_boundary(d, FieldsConfig{});
  EXPECT_NEAR(f.size({5, 5, 0}), g.at({5, 5, 0}), 1e-9);
}

TEST(FieldsJson, MultiLineInputStillGivesOneLine) {
  const std::string e = error_of([] { size_config("{\"size\": \"x+\\n*2\"}"); });
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_NE(e.find("size expression"), std::string::npos) << e;
  const std::string j = error_of([] { size_config("{\"size\":\n\n  [1,\n  }"); });
  EXPECT_EQ(j.find('\n'), std::string::npos) << j;
}

TEST(Fields, DefaultSizeGrowsAtMostThreeTenthsPerUnit) {
  // A 10 x 10 square (segments 1.25) with a hole of radius 0.05 (8 segments of 0.04): the
  // weighted mean of the segment lengths alone grows from 0.04 to ~1 within one unit of the
  // hole; the default field's gradation limit keeps h(p) <= h(q) + 0.3 |p - q| on its grid, so
  // between any two points of the bilinear field within 0.3 sqrt(2) |p - q|.
  Domain2D d;
  d.source = "tiny-hole";
  d.loops.push_back(shapes::polygon_loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 1.25, 1));
  d.loops.push_back(shapes::circle_loop({3, 3}, 0.05, 8, true, 2));
  const Fields f = Fields::from_boundary(d, FieldsConfig{});
  EXPECT_LT(f.size({3.1, 3.0, 0}), 0.2);
  EXPECT_GT(f.size({9.5, 9.5, 0}), 1.0);
  double worst = 0;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) {
      const Vec3 p{0.25 * i, 0.25 * j, 0};
      for (const Vec3& q : {Vec3{p.x + 0.25, p.y, 0}, Vec3{p.x, p.y + 0.25, 0}}) {
        if (q.x > 10 || q.y > 10) continue;
        worst = std::max(worst, std::fabs(f.size(p) - f.size(q)) / 0.25);
      }
    }
  EXPECT_LE(worst, 0.3 * std::sqrt(2.0) + 1e-9);
  EXPECT_GT(worst, 0.2);  // the limit is reached: the unlimited field is steeper here
}
