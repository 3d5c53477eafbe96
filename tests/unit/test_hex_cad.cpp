// ila hex's CAD route on random revolved solids: random star-shaped profiles (some with a hole)
// off the axis, revolved by random angles or a full turn and then turned in space, written as a
// user's OpenCASCADE .geo and read through Gmsh. The reader must find the revolution (its
// angle), and the swept surface must be closed, outward, and filled by a valid hex mesh whose
// volume is the CAD volume up to the chords (8 trials; ILA_REVOLVED_TRIALS=N runs N, and
// ILA_KEEP_REVOLVED=1 keeps the .geo files in the temp directory).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"

using namespace ila;

TEST(CadSweep, RandomRevolvedProfilesAreFoundAndFilled) {
  std::mt19937 rng(20261219);
  std::uniform_real_distribution<double> u(0, 1);
  const char* more = std::getenv("ILA_REVOLVED_TRIALS");  // more trials by hand
  const int trials = more ? std::atoi(more) : 8;
  for (int trial = 0; trial < trials; ++trial) {
    // A star-shaped profile of 5-9 vertices around (cx, cy), radii 0.6-1.0: off the y axis.
    const int n = 5 + int(u(rng) * 5);
    const double cx = 1.5 + 2 * u(rng), cy = u(rng);
    std::string geo = "SetFactory(\"OpenCASCADE\");\n";
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * (i + 0.3 * u(rng)) / n, r = 0.6 + 0.4 * u(rng);
      geo += "Point(" + std::to_string(i + 1) + ") = {" + std::to_string(cx + r * std::cos(t)) +
             ", " + std::to_string(cy + r * std::sin(t)) + ", 0};\n";
    }
    for (int i = 0; i < n; ++i)
      geo += "Line(" + std::to_string(i + 1) + ") = {" + std::to_string(i + 1) + ", " +
             std::to_string((i + 1) % n + 1) + "};\n";
    geo += "Curve Loop(1) = {1:" + std::to_string(n) + "};\nPlane Surface(1) = {1};\n";
    if (trial % 3 == 1) {  // a hole in the profile
      geo += "Disk(2) = {" + std::to_string(cx) + ", " + std::to_string(cy) + ", 0, 0.25};\n";
      geo += "BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }\n";
    }
    const bool full = trial % 4 == 3;
    const double degrees = full ? 360 : 30 + 300 * u(rng);
    geo += "Extrude{ {0, 1, 0}, {0, 0, 0}, " +
           (full ? std::string("2*Pi") : std::to_string(degrees * M_PI / 180)) +
           " } { Surface{1}; }\n";
    geo += "Rotate{ {" + std::to_string(u(rng)) + ", " + std::to_string(u(rng)) +
           ", 1}, {1, 2, 3}, " + std::to_string(u(rng) * 3) + " } { Volume{1}; }\n";
    const auto path =
        std::filesystem::temp_directory_path() / ("ila_revolved_" + std::to_string(trial) + ".geo");
    std::ofstream(path) << geo;
    SCOPED_TRACE(geo);
    const double h = 0.2;
    SweptSolid s;
    const bool cavity = full && trial % 3 == 1;  // a full turn of a holed profile
    try {
      s = read_swept_solid(path.string(), [h](Vec3) { return h; });
      if (!std::getenv("ILA_KEEP_REVOLVED")) std::filesystem::remove(path);
    } catch (const InputError& e) {
      if (!std::getenv("ILA_KEEP_REVOLVED")) std::filesystem::remove(path);
      if (cavity)
        EXPECT_NE(std::string(e.what()).find("ring-shaped cavity"), std::string::npos) << e.what();
      else
        ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_FALSE(cavity) << "a ring with a ring-shaped cavity was not refused";
    EXPECT_TRUE(s.revolution);
    EXPECT_NEAR(s.angle * 180 / M_PI, degrees, 1e-3);
    EXPECT_GT(s.cad_volume, 0);
    // As `ila hex` does it: the cap by 2-D ILA, swept through the levels, filled.
    const QuadResult cap = mesh_quad(s.cap, Fields::constant(h, bounding_box(s.cap), 2), {});
    const std::vector<double> levels = sweep_levels(
        s, [h](Vec3) { return h; }, h);
    EXPECT_GE(levels.size(), std::size_t(std::ceil(degrees / 15 - 1e-9)) + 1);
    const Mesh surface = swept_surface(cap.mesh, s, levels);
    Mesh checked = surface;
    EXPECT_EQ(prepare_hex_surface(checked, {}), 0u) << "closed and outward as made";
    HexResult r;
    HexOptions o;
    o.source_tag = s.source_tag;
    try {
      r = mesh_hex(surface, Fields::constant(h, {{-10, -10, -10}, {10, 10, 10}}, 3), o);
    } catch (const MeshingError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const QualityReport q = check_mesh(r.mesh, {});
    EXPECT_TRUE(q.valid);
    EXPECT_NEAR(q.measure, s.cad_volume, 0.03 * s.cad_volume) << r.stats.strategy;
  }
}
