// The mapped mesh of an annulus whose two loops have equally many segments (outcome.hpp
// map_annulus): scheme selection as Cubit's "auto" does it, a mappable surface is mapped.
#include <algorithm>
#include <cmath>
#include <vector>

#include "front2d/outcome.hpp"
#include "fuzzy/quad_shape.hpp"

namespace ila::front2d {

namespace {

/// The mapped mesh is taken only when its worst quad reaches this: otherwise the front does
/// better (an eccentric ring's skewed trapezoids).
constexpr double kMinMappedQuality = 0.7;
/// At most this many layers (a guard against a size far below the gap).
constexpr double kMaxLayers = 10000;

}  // namespace

std::optional<Outcome> map_annulus(const Domain2D& d, const Fields& fields, double* quality) {
  if (d.loops.size() != 2) return std::nullopt;
  const auto& o = d.loops[0].points;
  const auto& h = d.loops[1].points;
  const std::size_t n = o.size();
  if (n < 4 || h.size() != n) return std::nullopt;
  // r: the hole counter-clockwise, r(j) = h[(n - j) % n]; outer vertex i pairs with r(i + k).
  auto r = [&](std::size_t j) { return h[(n - j % n) % n]; };
  std::size_t k0 = 0;
  for (std::size_t j = 1; j < n; ++j)
    if (norm(r(j) - o[0]) < norm(r(k0) - o[0])) k0 = j;
  // The offset near the closest vertex with the least sum of squared distances.
  std::size_t k = k0;
  double best = -1;
  for (std::size_t t = 0; t < 5 && t < n; ++t) {
    const std::size_t c = (k0 + n + t - 2) % n;
    double cost = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = r(i + c) - o[i];
      cost += dot(e, e);
    }
    if (best < 0 || cost < best) best = cost, k = c;
  }
  // Layers: the mean gap over the mean size at the pairs' midpoints.
  double gap = 0, size = 0;
  for (std::size_t i = 0; i < n; ++i) {
    gap += norm(r(i + k) - o[i]) / double(n);
    size += fields.size(lift(0.5 * (o[i] + r(i + k)))) / double(n);
  }
  if (!(gap > 0) || !(size > 0)) return std::nullopt;
  const std::size_t m = std::size_t(std::clamp(std::round(gap / size), 1.0, kMaxLayers));
  // Nodes: the outer loop (ids 0 .. n-1) and the hole (n .. 2n-1), both in domain order, then
  // layers t = 1 .. m-1 interpolated between the pairs, in the outer loop's order.
  Outcome out;
  out.nodes.reserve(n * (m + 1));
  out.nodes.insert(out.nodes.end(), o.begin(), o.end());
  out.nodes.insert(out.nodes.end(), h.begin(), h.end());
  out.boundary.resize(2);
  for (std::size_t i = 0; i < n; ++i) {
    out.boundary[0].push_back(Index(i));
    out.boundary[1].push_back(Index(n + i));
  }
  for (std::size_t t = 1; t < m; ++t)
    for (std::size_t i = 0; i < n; ++i)
      out.nodes.push_back(o[i] + (double(t) / double(m)) * (r(i + k) - o[i]));
  auto id = [&](std::size_t t, std::size_t i) -> Index {
    i %= n;
    if (t == 0) return Index(i);
    if (t == m) return Index(n + (n - (i + k) % n) % n);
    return Index(2 * n + (t - 1) * n + i);
  };
  // Each quad lies left of the outer loop's direction, one layer in.
  double worst = 1;
  out.quads.reserve(n * m);
  for (std::size_t t = 0; t < m; ++t)
    for (std::size_t i = 0; i < n; ++i) {
      const Quad q = {id(t, i), id(t, i + 1), id(t + 1, i + 1), id(t + 1, i)};
      worst = std::min(worst, fuzzy::quad_scaled_jacobian(
                                  {out.nodes[std::size_t(q[0])], out.nodes[std::size_t(q[1])],
                                   out.nodes[std::size_t(q[2])], out.nodes[std::size_t(q[3])]}));
      out.quads.push_back(q);
    }
  if (quality) *quality = worst;
  if (worst < kMinMappedQuality) return std::nullopt;
  out.stats.mapped_layers = m;
  return out;
}

}  // namespace ila::front2d
