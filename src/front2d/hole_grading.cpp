// Graded O-grid rings around small holes (outcome.hpp grade_small_holes): the front starts from
// the outermost ring, whose segments already have about the size of the surroundings, instead of
// a hole far finer than them (docs/algorithm.md "Small holes in a coarse field").
#include <cmath>

#include "front2d/outcome.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/predicates.hpp"

namespace ila::front2d {

namespace {

/// Ring segments may grow up to this share of the size around the hole: the front then meets
/// the ring with elements a little larger than the ring's (0.55-0.98 of the size around meshed
/// well by hand-made rings of 8 and 12 segments in a 10 x 10 plate of 1.25 segments; min
/// 0.74-0.82).
constexpr double kReach = 0.7;
/// The smallest gap from a ring to other loops and rings, in ring segments (as the last resort's
/// frames: the front needs at least one element across it).
constexpr double kGap = 1.5;
/// Ring quads below this scaled Jacobian end the growth (a hole too far from round about its
/// centroid: the scaled copies of a long slot make thin trapezoids).
constexpr double kMinQuality = 0.5;
/// Rings per hole at most (a safeguard: growth by at least 1.02 per ring reaches any size
/// ratio below 10^8 within it).
constexpr int kMaxRings = 1000;

/// Area centroid of a polygon (either orientation).
Vec2 centroid(const std::vector<Vec2>& p) {
  double a = 0;
  Vec2 c{0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 u = p[i], v = p[(i + 1) % p.size()];
    const double w = cross(u, v);
    a += w;
    c = c + w * (u + v);
  }
  return (1.0 / (3.0 * a)) * c;
}

/// The size around hole `l` seen from its centre c: the length-weighted mean of every other
/// loop's segment lengths with the weight l / r^3 of boundary_size_field (r softened by half the
/// segment), i.e. the default size field of the domain without this hole.
double size_around(const Domain2D& d, std::size_t l, Vec2 c) {
  double wsum = 0, lsum = 0;
  for (std::size_t m = 0; m < d.loops.size(); ++m) {
    if (m == l) continue;
    const auto& p = d.loops[m].points;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i], b = p[(i + 1) % p.size()];
      const double len = norm(b - a);
      if (!(len > 0)) continue;
      const double r2 = geom::dist2_point_segment(c, a, b) + 0.25 * len * len;
      const double w = len / (r2 * std::sqrt(r2));
      wsum += w;
      lsum += w * len;
    }
  }
  return wsum > 0 ? lsum / wsum : 0;
}

}  // namespace

FramedHoles grade_small_holes(const Domain2D& domain) {
  FramedHoles out;
  out.domain = domain;
  std::vector<std::vector<Vec2>> placed;  // outer rings of the holes framed so far (clockwise)
  for (std::size_t l = 1; l < domain.loops.size(); ++l) {
    const auto& hole = domain.loops[l].points;
    const std::size_t k = hole.size();
    if (k < 4 || signed_area(hole) >= 0) continue;
    // r: the hole counter-clockwise, r[j] = hole[rid[j]] (the order of make_frame's rings).
    std::vector<Vec2> r(k);
    std::vector<int> rid(k);
    for (std::size_t j = 0; j < k; ++j) {
      rid[j] = int((k - j) % k);
      r[j] = hole[std::size_t(rid[j])];
    }
    const Vec2 c = centroid(r);
    double seg = 0;
    for (std::size_t j = 0; j < k; ++j) seg += norm(r[(j + 1) % k] - r[j]) / double(k);
    const double around = size_around(domain, l, c);
    const double g = 1.0 + 2.0 * std::sin(M_PI / double(k));
    // Rings 1..n, ring i at g^i about c; ring 0 is the hole.
    std::vector<std::vector<Vec2>> rings = {r};
    for (int i = 1; i <= kMaxRings && seg * std::pow(g, i) <= kReach * around; ++i) {
      const double s = std::pow(g, i);
      std::vector<Vec2> next(k);
      for (std::size_t j = 0; j < k; ++j) next[j] = c + s * (r[j] - c);
      const auto& in = rings.back();
      bool ok = true;
      for (std::size_t j = 0; j < k && ok; ++j) {
        const std::size_t n = (j + 1) % k;
        ok = fuzzy::quad_scaled_jacobian({next[j], next[n], in[n], in[j]}) >= kMinQuality;
      }
      std::vector<Vec2> cw(next.rbegin(), next.rend());
      if (!ok || !ring_fits(domain, l, cw, placed, kGap)) break;
      rings.push_back(std::move(next));
    }
    const std::size_t n = rings.size() - 1;
    if (n == 0) continue;
    // The frame: nodes of ring n (the new loop), then rings n-1 .. 1, then the hole.
    FramedHoles::Frame f;
    f.loop = l;
    f.ring = k;
    for (std::size_t i = n + 1; i-- > 0;)
      for (std::size_t j = 0; j < k; ++j) {
        f.node.push_back(rings[i][j]);
        f.hole_vertex.push_back(i == 0 ? rid[j] : -1);
      }
    // Ring i sits at node offset k (n - i); the quad between rings i + 1 (outer) and i, ccw.
    for (std::size_t i = 0; i < n; ++i) {
      const int outer = int(k * (n - i - 1)), inner = int(k * (n - i));
      for (std::size_t j = 0; j < k; ++j) {
        const int a = int(j), b = int((j + 1) % k);
        f.quads.push_back({outer + a, outer + b, inner + b, inner + a});
      }
    }
    BoundaryLoop bl;
    for (std::size_t j = k; j-- > 0;) {
      bl.points.push_back(rings[n][j]);
      bl.curve_tags.push_back(domain.loops[l].curve_tags[0]);
    }
    placed.push_back(bl.points);
    out.domain.loops[l] = std::move(bl);
    out.frames.push_back(std::move(f));
  }
  return out;
}

}  // namespace ila::front2d
