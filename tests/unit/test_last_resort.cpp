// The 2-D mesher's last resort (coarse ILA pass, leftovers triangulated, everything split, then
// the flat boundary corners re-split and the split untangled) run alone on random domains:
// QuadOptions::last_resort_only skips the front's own run, which finishes these domains by
// itself. The last resort is what must finish when the front cannot, so it is measured here on
// domains where it has no help: straight sides split into equal segments (flat boundary nodes),
// sharp corners, holes of 4, 6, 8 and 12 segments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "domains.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

namespace {

using namespace ila;

/// Random domain k of a fixed sequence (std::mt19937 and % only: the same on every platform): a
/// 5-13 corner polygon, radii 5-9, jittered angles, and 0-2 circular holes of 4-12 segments.
Domain2D random_domain(std::mt19937& rng, double& h) {
  h = 0.4 + 0.1 * double(rng() % 5);
  std::vector<Vec2> outer;
  const int m = 5 + int(rng() % 9);
  for (int i = 0; i < m; ++i) {
    const double a = 2 * M_PI * (i + 0.1 * (int(rng() % 7) - 3)) / m;
    const double r = 5.0 + 0.5 * double(rng() % 9);
    outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  Domain2D d;
  d.source = "last-resort";
  d.loops.push_back(shapes::polygon_loop(outer, h, 1));
  const int holes = int(rng() % 3);
  for (int j = 0; j < holes; ++j) {
    const int segs[4] = {4, 6, 8, 12};
    const int sg = segs[rng() % 4];
    const double a = 2 * M_PI * j / std::max(1, holes) + 0.3;
    const Vec2 c = holes == 1 ? Vec2{0.3, -0.2} : Vec2{2.4 * std::cos(a), 2.4 * std::sin(a)};
    d.loops.push_back(shapes::circle_loop(c, 0.6 + 0.1 * double(rng() % 6), sg, true, 100 + j));
  }
  return d;
}

// Measured 2026-12-18 on the first 300 domains of this sequence (ILA_LAST_RESORT_DOMAINS=300):
// the last resort failed on 217 of them before the flat-corner re-split, the Coons centres of the
// split cells, the coarse pass without regeneration and the round frames (with max_regenerations
// = 0 for that count), on 6 before the hexagon frames (second attempt), on 2 before the coarse
// passes at 3 and 1.6 times the size (third and fourth attempts) and on none now (every success
// a valid mesh of the domain's area). On the 80 below it failed on 1 with two attempts and fails
// on none now. The bound (1) keeps room for one; the state of 2026-12-17 failed on about 58.
TEST(LastResort, FinishesAloneOnMostRandomDomains) {
  std::mt19937 rng(7);
  int tried = 0, failed = 0;
  // ILA_LAST_RESORT_DOMAINS=300 reproduces the measurement above (the bound is for 80).
  const char* count = std::getenv("ILA_LAST_RESORT_DOMAINS");
  const int domains = count ? std::atoi(count) : 80;
  for (int k = 0; k < domains; ++k) {
    double h = 0;
    Domain2D d = random_domain(rng, h);
    if (d.segment_count() % 2) continue;
    ++tried;
    QuadOptions opt;
    opt.last_resort_only = true;
    try {
      const QuadResult r = mesh_quad(d, Fields::constant(h, bounding_box(d), 2), opt);
      EXPECT_TRUE(r.stats.subdivision_closure) << k;
      d.source = "last-resort domain " + std::to_string(k);
      test_support::expect_valid_cover(d, r.mesh);
    } catch (const MeshingError& e) {
      ++failed;     // a clean failure: counted
      if (count) {  // the measurement run names its failures (hole segment counts, the reason)
        std::string holes;
        for (std::size_t l = 1; l < d.loops.size(); ++l)
          holes += " " + std::to_string(d.loops[l].points.size());
        std::fprintf(stderr, "domain %d (holes:%s) failed: %s\n", k, holes.c_str(), e.what());
      }
    }
  }
  std::fprintf(stderr, "last resort alone: %d of %d domains failed\n", failed, tried);
  if (count) return;
  EXPECT_GT(tried, 60);
  EXPECT_LE(failed, 1) << "of " << tried;
}

// The second attempt of the last resort (6-segment holes framed too) finishes domain 280 of the
// sequence (a hexagonal and an octagonal hole), where the first (4-segment holes only) leaves a
// split quad inverted next to the hexagon's coarse triangle.
TEST(LastResort, SecondAttemptFramesAHexagonalHole) {
  std::mt19937 rng(7);
  double h = 0;
  Domain2D d;
  for (int k = 0; k <= 280; ++k) d = random_domain(rng, h);
  ASSERT_EQ(d.loops.size(), 3u);
  ASSERT_EQ(d.loops[1].points.size(), 6u);
  QuadOptions opt;
  opt.last_resort_only = true;
  const QuadResult r = mesh_quad(d, Fields::constant(h, bounding_box(d), 2), opt);
  EXPECT_TRUE(r.stats.subdivision_closure);
  EXPECT_EQ(r.stats.last_resort_attempts, 2);
  EXPECT_GT(test_support::expect_valid_cover(d, r.mesh).scaled_jacobian.min, 0.0);
}

}  // namespace
