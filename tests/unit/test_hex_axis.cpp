// Solids of revolution whose profile runs along the axis (core/axis_core.cpp): the cut of the
// profile into a core about the axis and the ring around it, and random such solids (full turns
// and sectors, some hollow) written as a user's OpenCASCADE .geo, read through Gmsh, cut, meshed
// and filled (4
// trials; ILA_AXIS_TRIALS=N runs N, ILA_KEEP_AXIS=1 keeps the .geo files in the temp directory).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

using namespace ila;

namespace {

/// A loop through the corners, each side cut into pieces of about h, tagged by side (1, 2, ...).
Domain2D polygon(const std::vector<Vec2>& corners, double h) {
  Domain2D d;
  BoundaryLoop l;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    const int n = std::max(1, int(std::lround(norm(b - a) / h)));
    for (int k = 0; k < n; ++k) {
      l.points.push_back(a + (double(k) / n) * (b - a));
      l.curve_tags.push_back(int(i) + 1);
    }
  }
  d.loops.push_back(l);
  return d;
}

/// A stepped shaft's profile (radius 1 up to z = 2, then 0.6 up to 3.5), counter-clockwise.
const std::vector<Vec2> kShaft = {{0, 0}, {1, 0}, {1, 2}, {0.6, 2}, {0.6, 3.5}, {0, 3.5}};

/// A profile on the axis twice, from z = 0 to 1 and from 2 to 3, notched to x = 0.5 between.
const std::vector<Vec2> kNotched = {{0, 0}, {1, 0}, {1, 3}, {0, 3}, {0, 2}, {0.5, 1.5}, {0, 1}};
/// A closed vessel's profile: a tube of radius 1, wall 0.2, its heads 0.2 thick (a U on the
/// axis: two cores, one in each head).
const std::vector<Vec2> kVessel = {{0, 0},   {1, 0},     {1, 3},     {0, 3},
                                   {0, 2.8}, {0.8, 2.8}, {0.8, 0.2}, {0, 0.2}};

/// Area under a polyline whose x increases, from its first x to its last.
double area_under(const std::vector<Vec2>& line) {
  double a = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    a += 0.5 * (line[i + 1].x - line[i].x) * (line[i].y + line[i + 1].y);
  return a;
}

}  // namespace

TEST(AxisCore, LimitIsTheFirstStepOrTheEquator) {
  EXPECT_NEAR(axis_core_limit(polygon(kShaft, 0.1)), 0.6, 1e-12);
  // A half disk of radius 1 (its arc in 32 chords): the band reaches the equator.
  std::vector<Vec2> half;
  for (int k = 0; k <= 32; ++k) half.push_back({std::sin(M_PI * k / 32), -std::cos(M_PI * k / 32)});
  half.front().x = half.back().x = 0;
  const Domain2D d = polygon(half, 0.1);
  EXPECT_NEAR(axis_core_limit(d), 1.0, 1e-12);
  // A profile that runs along the axis twice (two cores): the notch between them limits both.
  EXPECT_NEAR(axis_core_limit(polygon(kNotched, 0.25)), 0.5, 1e-12);
  // Touching the axis at a point, or not running along it: refused.
  EXPECT_THROW(axis_core_limit(polygon(
                   {{0, 0}, {1, 0}, {1, 3}, {0, 3}, {0, 2}, {0.4, 1.5}, {0, 1}, {0.4, 0.5}}, 0.25)),
               MeshingError);
  EXPECT_THROW(axis_core_limit(polygon({{0, 0}, {1, 0}, {1, 3}, {0, 3}, {0.5, 1.5}}, 0.25)),
               MeshingError);
}

TEST(AxisCore, CutKeepsTheAreaAndAnEvenRing) {
  const Domain2D d = polygon(kShaft, 0.1);
  for (const double r0 : {0.1, 0.3, 0.35, 0.5}) {
    SCOPED_TRACE(r0);
    const AxisCut cut = cut_about_axis(d, r0, 0.1);
    EXPECT_EQ(cut.r0, r0);
    ASSERT_EQ(cut.cores.size(), 1u);
    const AxisCore& c = cut.cores[0];
    ASSERT_EQ(cut.outer.loops.size(), 1u);
    EXPECT_EQ(cut.outer.segment_count() % 2, 0u) << "the ring's profile is even";
    for (const Vec2& p : cut.outer.loops[0].points) EXPECT_GE(p.x, r0);
    EXPECT_EQ(c.bottom.front().x, 0);
    EXPECT_EQ(c.bottom.back().x, r0);
    EXPECT_EQ(c.top.back().x, r0);
    EXPECT_EQ(c.bottom.size(), c.bottom_tags.size() + 1);
    EXPECT_EQ(c.top.size(), c.top_tags.size() + 1);
    // The cut runs from the lower to the upper boundary in `layers` segments of about 0.1.
    EXPECT_NEAR(c.top.back().y - c.bottom.back().y, 3.5, 1e-12);
    EXPECT_NEAR(c.layers, 35, 1);
    int on_cut = 0;
    for (const int t : cut.outer.loops[0].curve_tags) on_cut += t == cut.cut_tag;
    EXPECT_EQ(on_cut, c.layers);
    // Ring + core = the profile.
    EXPECT_NEAR(domain_area(cut.outer) + area_under(c.top) - area_under(c.bottom), domain_area(d),
                1e-9);
  }
  EXPECT_THROW(cut_about_axis(d, 0.6, 0.1), MeshingError);  // at the step: no band left
  // A size along the cut grades it: 0.1 below z = 2, 0.3 above (the ring's profile stays even).
  {
    const AxisCut g = cut_about_axis(d, 0.3, 0.1, [](Vec2 q) { return q.y < 2 ? 0.1 : 0.3; });
    const AxisCore& c = g.cores[0];
    ASSERT_EQ(c.heights.size(), std::size_t(c.layers) + 1);
    EXPECT_NEAR(c.layers, 20 + 5, 1);
    EXPECT_EQ(g.outer.segment_count() % 2, 0u);
    for (std::size_t k = 0; k + 1 < c.heights.size(); ++k) {
      const double z = 3.5 * c.heights[k], dz = 3.5 * (c.heights[k + 1] - c.heights[k]);
      if (z + dz < 1.9) {
        EXPECT_NEAR(dz, 0.1, 0.01);
      }
      if (z > 2.1) {
        EXPECT_NEAR(dz, 0.3, 0.03);
      }
    }
  }
  // Two cores: a closed vessel's heads.
  const Domain2D v = polygon(kVessel, 0.1);
  EXPECT_NEAR(axis_core_limit(v), 0.8, 1e-12);
  const AxisCut cut = cut_about_axis(v, 0.4, 0.1);
  ASSERT_EQ(cut.cores.size(), 2u);
  EXPECT_EQ(cut.outer.segment_count() % 2, 0u);
  double cores = 0;
  for (const AxisCore& c : cut.cores) {
    EXPECT_NEAR(c.top.back().y - c.bottom.back().y, 0.2, 1e-12);
    EXPECT_EQ(c.layers, 2);
    cores += area_under(c.top) - area_under(c.bottom);
  }
  EXPECT_NEAR(domain_area(cut.outer) + cores, domain_area(v), 1e-9);
}

TEST(AxisCore, RandomSolidsOfRevolutionAreCutMeshedAndFilled) {
  std::mt19937 rng(20261220);
  std::uniform_real_distribution<double> u(0, 1);
  const char* more = std::getenv("ILA_AXIS_TRIALS");  // more trials by hand
  const int trials = more ? std::atoi(more) : 4;
  for (int trial = 0; trial < trials; ++trial) {
    // A profile from (0, 0) out to radius 0.6-1.2, up a side of 1-3 random points, back to
    // the axis at height 1.5-3 (lines; every other trial rounds its top with an arc).
    const double height = 1.5 + 1.5 * u(rng);
    std::vector<Vec2> pts = {{0, 0}, {0.6 + 0.6 * u(rng), 0.3 * (u(rng) - 0.5)}};
    const int side = 1 + int(u(rng) * 3);
    for (int k = 1; k <= side; ++k)
      pts.push_back({0.6 + 0.8 * u(rng), height * (k - 0.1 * u(rng)) / (side + 1)});
    const bool arc = trial % 2 == 1;
    pts.push_back({0.5 + 0.5 * u(rng), height});
    std::string geo = "SetFactory(\"OpenCASCADE\");\n";
    auto point = [&geo](int i, Vec2 p) {
      geo += "Point(" + std::to_string(i) + ") = {" + std::to_string(p.x) + ", 0, " +
             std::to_string(p.y) + "};\n";
    };
    for (std::size_t i = 0; i < pts.size(); ++i) point(int(i) + 1, pts[i]);
    const int n = int(pts.size());
    for (int i = 1; i < n; ++i)
      geo += "Line(" + std::to_string(i) + ") = {" + std::to_string(i) + ", " +
             std::to_string(i + 1) + "};\n";
    if (arc) {  // a quarter ellipse from the last point to the axis, centred on the axis
      point(n + 1, {0, height});
      point(n + 2, {0, height + 0.4});
      geo += "Ellipse(" + std::to_string(n) + ") = {" + std::to_string(n) + ", " +
             std::to_string(n + 1) + ", " + std::to_string(n) + ", " + std::to_string(n + 2) +
             "};\n";
      geo += "Line(" + std::to_string(n + 1) + ") = {" + std::to_string(n + 2) + ", 1};\n";
    } else {
      point(n + 1, {0, height});
      geo += "Line(" + std::to_string(n) + ") = {" + std::to_string(n) + ", " +
             std::to_string(n + 1) + "};\n";
      geo += "Line(" + std::to_string(n + 1) + ") = {" + std::to_string(n + 1) + ", 1};\n";
    }
    geo += "Curve Loop(1) = {1:" + std::to_string(n + 1) + "};\nPlane Surface(1) = {1};\n";
    // Every third trial a sector (a partial turn: its core's disk is a sector, its ring swept
    // between the caps).
    const bool full = trial % 3 != 2;
    const double degrees = full ? 360 : 60 + 240 * u(rng);
    geo += "Extrude{ {0, 0, 1}, {0, 0, 0}, " +
           (full ? std::string("2*Pi") : std::to_string(degrees * M_PI / 180)) +
           " } { Surface{1}; }\n";
    // Every fourth trial hollow: minus its copy shrunk by 0.4 about (0, 0, height / 2), which
    // keeps inside (the profile's side stays beyond x = 0.6); the profile then runs along the
    // axis twice (two cores).
    const bool hollow = full && trial % 4 == 0;
    if (hollow)
      geo += "Dilate{ {0, 0, " + std::to_string(height / 2) +
             "}, 0.4 } { Duplicata{ Volume{1}; } }\n"
             "v() = BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; };\n";
    geo += "Rotate{ {" + std::to_string(u(rng)) + ", " + std::to_string(u(rng)) +
           ", 1}, {1, 2, 3}, " + std::to_string(u(rng) * 3) + " } { Volume{" +
           (hollow ? "v()" : "1") + "}; }\n";
    const auto path =
        std::filesystem::temp_directory_path() / ("ila_axis_" + std::to_string(trial) + ".geo");
    std::ofstream(path) << geo;
    SCOPED_TRACE(geo);
    const double h = 0.15;
    SweptSolid s;
    try {
      s = read_swept_solid(path.string(), [h](Vec3) { return h; });
      if (!std::getenv("ILA_KEEP_AXIS")) std::filesystem::remove(path);
    } catch (const InputError& e) {
      if (!std::getenv("ILA_KEEP_AXIS")) std::filesystem::remove(path);
      ADD_FAILURE() << e.what();
      continue;
    }
    ASSERT_NE(s.axis_curve, 0) << "read as a solid of revolution about an axis it runs along";
    EXPECT_NEAR(s.angle * 180 / M_PI, degrees, 1e-3);
    AxisSweep sw;
    try {
      sw = axis_sweep_surfaces(
          s, [h](Vec3) { return h; },
          [h](const Domain2D& d, bool) { return Fields::constant(h, bounding_box(d), 2); }, {});
    } catch (const MeshingError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ((sw.levels.size() - 1) % 2, 0u);
    EXPECT_GT(sw.cut.r0, 0);
    ASSERT_EQ(sw.cut.cores.size(), hollow ? 2u : 1u);
    const Mesh ring = swept_surface(sw.ring_profile, s, sw.levels);
    // The core's cylinder (tag 0) is the ring's inner wall, quad for quad at the same points.
    auto wall = [](const Mesh& m) {
      std::map<std::array<long long, 12>, int> w;
      for (std::size_t q = 0; q < m.quads.size(); ++q) {
        if (m.quad_tags[q] != 0) continue;
        std::array<std::array<long long, 3>, 4> c;
        for (int i = 0; i < 4; ++i) {
          const Vec3 p = m.nodes[std::size_t(m.quads[q][i])];
          c[i] = {std::llround(p.x * 1e7), std::llround(p.y * 1e7), std::llround(p.z * 1e7)};
        }
        std::sort(c.begin(), c.end());
        std::array<long long, 12> k;
        for (int i = 0; i < 12; ++i) k[i] = c[i / 3][i % 3];
        ++w[k];
      }
      return w;
    };
    // Each core: valid hexes whose boundary faces are its quads, the closed surface they
    // enclose; together their cylinders (tag 0) are the ring's inner walls.
    std::map<std::array<long long, 12>, int> wc;
    std::size_t wall_quads = 0;
    double volume = 0;
    for (const AxisCore& c : sw.cut.cores) {
      const Mesh core = axis_core_mesh(sw.disk, c, s, sw.levels);
      for (const auto& [key, uses] : wall(core)) wc[key] += uses;
      wall_quads += (sw.levels.size() - 1) * std::size_t(c.layers);
      Mesh core_surface = core;
      core_surface.kind = MeshKind::Surface;
      core_surface.hexes.clear();
      core_surface.hex_tags.clear();
      Mesh checked = core_surface;
      EXPECT_EQ(prepare_hex_surface(checked, {}), 0u) << "closed and outward as made";
      const QualityReport qc = test_support::check_filled(core_surface, core.nodes, core.hexes);
      EXPECT_TRUE(qc.valid);
      EXPECT_GT(qc.scaled_jacobian.min, 0.1);
      volume += qc.measure;
    }
    EXPECT_EQ(wc.size(), wall_quads);
    EXPECT_EQ(wc, wall(ring));
    Mesh checked;
    // The ring: filled by mesh_hex (the rotational sweep), its quads kept.
    checked = ring;
    EXPECT_EQ(prepare_hex_surface(checked, {}), 0u) << "closed and outward as made";
    try {
      HexOptions o;
      o.source_tag = s.source_tag;  // as ila hex tells it for a CAD sweep
      const HexResult r =
          mesh_hex(ring, Fields::constant(h, {{-10, -10, -10}, {10, 10, 10}}, 3), o);
      const QualityReport q = check_mesh(r.mesh, {});
      EXPECT_TRUE(q.valid) << r.stats.strategy;
      EXPECT_GT(q.scaled_jacobian.min, 0.1) << r.stats.strategy;
      EXPECT_EQ(r.stats.changed_quads, 0u);
      EXPECT_NE(r.stats.strategy.find("sweep"), std::string::npos) << r.stats.strategy;
      volume += q.measure;
    } catch (const MeshingError& e) {
      ADD_FAILURE() << "ring: " << e.what();
    }
    // The CAD volume up to the chords of the slices and of the profile's arc.
    EXPECT_NEAR(volume, s.cad_volume, 0.04 * s.cad_volume);
  }
}
