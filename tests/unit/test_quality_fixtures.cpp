// Agreement with the referee: check_mesh and tools/meshcheck on the gmsh fixtures of
// tests/data/quality (read here with a test-only msh 4.1 reader, so this runs without src/io).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "ila/quality.hpp"
#include "quality_msh41.hpp"

using namespace ila;
namespace fs = std::filesystem;

namespace {

/// The referee script and the interpreter that has numpy and meshio (Debian's, not pyenv's).
const std::string kMeshcheck = std::string(ILA_SHARED_DATA) + "/../tools/meshcheck";
const std::string kPython = "/usr/bin/python3";

/// meshcheck's JSON report of a file, or null when meshcheck could not run.
nlohmann::json meshcheck(const std::string& mesh) {
  const fs::path out = fs::temp_directory_path() / ("ila_quality_" + std::to_string(::getpid()) +
                                                    "_" + fs::path(mesh).stem().string() + ".json");
  const std::string cmd =
      kPython + " " + kMeshcheck + " " + mesh + " --json " + out.string() + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  (void)rc;  // exit 1 just means invalid; a missing JSON is the failure
  std::ifstream in(out);
  if (!in) return nullptr;
  nlohmann::json j = nlohmann::json::parse(in);
  fs::remove(out);
  return j;
}

/// Fixture file names and whether meshcheck calls them valid.
struct Fixture {
  const char* name;  ///< file under tests/data/quality
  bool valid;        ///< expected verdict
};

/// The agreement test, run once per fixture.
class QualityFixture : public testing::TestWithParam<Fixture> {};

/// Expect stats objects to agree to 1e-6 (relative for large values).
void expect_stats_near(const nlohmann::json& a, const nlohmann::json& b, const std::string& key) {
  ASSERT_EQ(a.contains(key), b.contains(key)) << key;
  if (!b.contains(key)) return;
  for (const char* s : {"min", "p01", "mean", "median", "max"}) {
    ASSERT_TRUE(a[key].contains(s) && b[key].contains(s)) << key << "." << s;
    const double x = a[key][s], y = b[key][s];
    EXPECT_NEAR(x, y, 1e-6 * std::max(1.0, std::abs(y))) << key << "." << s;
  }
}

/// Check `mesh` (read from `path`) with check_mesh and meshcheck; expect the same verdict, every
/// meshcheck problem, and the same figures. Returns the report.
QualityReport expect_agreement(const std::string& path, const Mesh& mesh) {
  const nlohmann::json ref = meshcheck(path);
  EXPECT_FALSE(ref.is_null()) << "meshcheck failed on " << path;
  QualityOptions opt;
  opt.file = path;
  const QualityReport r = check_mesh(mesh, opt);
  if (ref.is_null()) return r;
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["valid"], ref["valid"]) << to_text(r) << ref.dump(1);
  EXPECT_EQ(j["dim"], ref["dim"]);
  // Every problem meshcheck reports is reported with the same words.
  for (const auto& p : ref["problems"]) {
    const auto& mine = j["problems"];
    EXPECT_NE(std::find(mine.begin(), mine.end(), p), mine.end()) << p << "\n" << to_text(r);
  }
  const std::string sj = ref["dim"] == "surface" ? "quad_scaled_jacobian" : "scaled_jacobian";
  expect_stats_near(j, ref, sj);
  for (const char* k : {"edge_ratio", "min_angle", "max_angle"})
    if (ref.contains(k)) {
      expect_stats_near(j, ref, k);
    }
  for (const char* k : {"elements", "quads", "nodes", "duplicate_nodes", "boundary_edges",
                        "boundary_quads", "inverted", "euler_characteristic"})
    if (ref.contains(k)) {
      EXPECT_EQ(j.at(k), ref[k]) << k;
    }
  for (const char* k : {"area", "volume", "enclosed_volume", "irregular_interior_vertices",
                        "irregular_interior_edges"})
    if (ref.contains(k)) {
      EXPECT_NEAR(j.at(k).get<double>(), ref[k].get<double>(), 1e-9) << k;
    }
  if (ref.contains("sj_below")) {
    for (const auto& [t, f] : ref["sj_below"].items()) {
      EXPECT_NEAR(j["sj_below"].at(t).get<double>(), f.get<double>(), 1e-12) << t;
    }
  }
  return r;
}

/// A deterministic pseudo-random number in [-1, 1) (xorshift, same on every platform).
struct Jitter {
  std::uint64_t state;  ///< generator state (non-zero)
  /// The next number.
  double operator()() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) / 4503599627370496.0 - 1.0;  // 2^52
  }
};

/// An nx x ny grid with interior nodes moved by up to `amount` (in cell units) at random.
Mesh jittered_grid(int nx, int ny, double amount, std::uint64_t seed) {
  Jitter rnd{seed};
  Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool inner = i > 0 && j > 0 && i < nx && j < ny;
      const double dx = inner ? amount * rnd() : 0, dy = inner ? amount * rnd() : 0;
      m.add_node({i + dx, 0.7 * (j + dy), 0});
    }
  auto id = [nx](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  m.normalise_tags();
  return m;
}

/// An n^3 hex grid with every node moved by up to `amount` at random.
Mesh jittered_hexes(int n, double amount, std::uint64_t seed) {
  Jitter rnd{seed};
  Mesh m;
  m.kind = MeshKind::Volume;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.add_node({i + amount * rnd(), j + amount * rnd(), 1.3 * k + amount * rnd()});
  auto id = [n](int i, int j, int k) {
    return static_cast<Index>((k * (n + 1) + j) * (n + 1) + i);
  };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
  m.normalise_tags();
  return m;
}

/// A temporary file path for this process.
std::string temp_mesh(const std::string& name) {
  return (fs::temp_directory_path() / ("ila_quality_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

}  // namespace

TEST_P(QualityFixture, AgreesWithMeshcheck) {
  if (!fs::exists(kPython) || !fs::exists(kMeshcheck)) GTEST_SKIP() << "meshcheck not available";
  const std::string path = std::string(ILA_TEST_DATA) + "/quality/" + GetParam().name;
  const QualityReport r = expect_agreement(path, test::read_msh41(path));
  EXPECT_EQ(r.valid, GetParam().valid);
}

TEST(QualityRandom, JitteredMeshesAgreeWithMeshcheck) {
  if (!fs::exists(kPython) || !fs::exists(kMeshcheck)) GTEST_SKIP() << "meshcheck not available";
  int invalid = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    // Strong jitter: non-convex and inverted quads appear, reflex angles included.
    for (double amount : {0.2, 0.6}) {
      const Mesh q = jittered_grid(14, 9, amount, seed * 7919);
      const std::string qp = temp_mesh("quads.msh");
      test::write_msh41(q, qp);
      invalid += !expect_agreement(qp, q).valid;
      fs::remove(qp);
    }
    const Mesh h = jittered_hexes(4, 0.3, seed * 104729);
    const std::string hp = temp_mesh("hexes.msh");
    test::write_msh41(h, hp);
    invalid += !expect_agreement(hp, h).valid;
    fs::remove(hp);
    // The boundary of the jittered hexes as a closed quad surface.
    Mesh s;
    s.kind = MeshKind::Surface;
    s.nodes = h.nodes;
    s.quads = boundary_faces(h.hexes);
    s.normalise_tags();
    const std::string sp = temp_mesh("surface.msh");
    test::write_msh41(s, sp);
    const QualityReport rs = expect_agreement(sp, s);
    EXPECT_TRUE(rs.valid) << to_text(rs);
    EXPECT_NEAR(rs.surface->enclosed_volume, check_mesh(h).measure, 1e-9);
    fs::remove(sp);
  }
  EXPECT_GT(invalid, 0);  // the strong jitter does produce invalid meshes to agree on
}

INSTANTIATE_TEST_SUITE_P(
    Gmsh, QualityFixture,
    testing::Values(Fixture{"quad2d.msh", true}, Fixture{"quad2d_flipped.msh", false},
                    Fixture{"quad2d_clockwise.msh", true},
                    Fixture{"quad2d_duplicate_node.msh", false},
                    Fixture{"quad2d_shared_edge.msh", false}, Fixture{"hex3d.msh", true},
                    Fixture{"hex3d_flipped.msh", false}, Fixture{"surf3d.msh", true},
                    Fixture{"surf3d_open.msh", false}, Fixture{"surf3d_odd.msh", false},
                    Fixture{"surf3d_inward.msh", false}, Fixture{"surf3d_misoriented.msh", false}),
    [](const testing::TestParamInfo<Fixture>& param_info) {
      std::string n = param_info.param.name;
      return n.substr(0, n.find('.'));
    });

TEST(QualityFixtureTopology, GmshHexBoundaryIsTheSurfaceFixture) {
  const Mesh hex = test::read_msh41(std::string(ILA_TEST_DATA) + "/quality/hex3d.msh");
  const Mesh surf = test::read_msh41(std::string(ILA_TEST_DATA) + "/quality/surf3d.msh");
  const QualityReport h = check_mesh(hex), s = check_mesh(surf);
  ASSERT_TRUE(h.surface && s.surface);
  EXPECT_EQ(h.boundary_quads, surf.quads.size());
  EXPECT_NEAR(h.surface->enclosed_volume, s.surface->enclosed_volume, 1e-12);
  EXPECT_NEAR(h.measure, s.surface->enclosed_volume, 1e-12);  // hex volume = enclosed volume
  EXPECT_EQ(s.surface->genus, 0);
  EXPECT_EQ(h.surface->genus, 0);
}
