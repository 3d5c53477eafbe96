// ila hex's CAD route on random revolved solids: random star-shaped profiles (some with a hole)
// off the axis, revolved by random angles or a full turn and then turned in space, written as a
// user's OpenCASCADE .geo and read through Gmsh. The reader must find the revolution (its
// angle), and the swept surface must be closed, outward, and filled by a valid hex mesh whose
// volume is the CAD volume up to the chords (8 trials; ILA_REVOLVED_TRIALS=N runs N, and
// ILA_KEEP_REVOLVED=1 keeps the .geo files in the temp directory).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "domains.hpp"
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
    // (A full turn of a holed profile, trial 7, is a ring with a ring-shaped cavity: refused
    // before 2026-12-20, now swept with the hole in its cross-section.)
    try {
      s = read_swept_solid(path.string(), [h](Vec3) { return h; });
      if (!std::getenv("ILA_KEEP_REVOLVED")) std::filesystem::remove(path);
    } catch (const InputError& e) {
      if (!std::getenv("ILA_KEEP_REVOLVED")) std::filesystem::remove(path);
      ADD_FAILURE() << e.what();
      continue;
    }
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

// Several volumes extruded from one section: a 10 x 6 plate fragmented by 1-3 random disks
// (BooleanFragments), all faces extruded by 2 at once (OpenCASCADE volumes sharing side faces).
// The volumes must be read as extrusions by one translation from one plane, with caps whose
// shared curves match; their swept surfaces must each be filled by valid hexes, the volumes must
// add up to 120, and every surface quad must be either on the outside (once) or an interface
// met by exactly two volumes at the same points (so the joined mesh conforms). 4 trials;
// ILA_FRAGMENTS3D_TRIALS=N runs N.
TEST(CadSweep, RandomFragmentsExtrudedJoinConformingly) {
  std::mt19937 rng(20261220);
  const char* more = std::getenv("ILA_FRAGMENTS3D_TRIALS");  // more trials by hand
  const int trials = more ? std::atoi(more) : 4;
  for (int trial = 0; trial < trials; ++trial) {
    const std::string geo =
        shapes::fragment_plate_geo(rng, 3, 0.6) + "Extrude{0, 0, 2} { Surface{:}; }\n";
    const auto path = std::filesystem::temp_directory_path() /
                      ("ila_fragments3d_" + std::to_string(trial) + ".geo");
    std::ofstream(path) << geo;
    SCOPED_TRACE(geo);
    const double h = 0.4;
    std::vector<SweptSolid> solids;
    try {
      solids = read_swept_solids(path.string(), [h](Vec3) { return h; });
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    std::filesystem::remove(path);
    ASSERT_GE(solids.size(), 2u);
    std::vector<Domain2D> caps;
    std::vector<int> tags;
    for (const SweptSolid& s : solids) {
      EXPECT_FALSE(s.revolution);
      EXPECT_NEAR(norm(s.sweep - solids[0].sweep), 0, 1e-9);
      caps.push_back(s.cap);
      tags.push_back(s.source_tag);
    }
    const QuadResult cap =
        mesh_quad_faces(caps, tags, Fields::constant(h, {{-1, -1, 0}, {11, 7, 0}}, 2), {});
    const std::vector<double> levels = sweep_levels(solids[0], {}, h);
    double volume = 0;
    std::map<std::vector<std::array<double, 3>>, std::vector<std::size_t>> seen;
    for (std::size_t i = 0; i < solids.size(); ++i) {
      Mesh mine = cap.mesh;
      mine.quads.clear();
      mine.quad_tags.clear();
      for (std::size_t q = 0; q < cap.mesh.quads.size(); ++q)
        if (cap.mesh.quad_tags[q] == solids[i].source_tag) {
          mine.quads.push_back(cap.mesh.quads[q]);
          mine.quad_tags.push_back(solids[i].source_tag);
        }
      const Mesh surface = swept_surface(mine, solids[i], levels);
      for (const Quad& q : surface.quads) {
        std::vector<std::array<double, 3>> key;
        for (Index v : q)
          key.push_back({surface.nodes[v].x, surface.nodes[v].y, surface.nodes[v].z});
        std::sort(key.begin(), key.end());
        seen[key].push_back(i);
      }
      HexOptions o;
      o.source_tag = solids[i].source_tag;
      const HexResult r = mesh_hex(surface, Fields::constant(h, {{-1, -1, -1}, {11, 7, 3}}, 3), o);
      const QualityReport q = check_mesh(r.mesh, {});
      EXPECT_TRUE(q.valid) << "volume " << solids[i].volume_tag;
      volume += q.measure;
    }
    EXPECT_NEAR(volume, 120, 1e-6);
    for (const auto& [key, who] : seen)
      EXPECT_TRUE(who.size() == 1 || (who.size() == 2 && who[0] != who[1]))
          << "a quad met " << who.size() << " times";
  }
}
