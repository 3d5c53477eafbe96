// Quality-guarded Laplacian smoothing of the nodes a sweep created (the input surface's nodes
// never move): a node goes to the mean of its edge neighbours only when the worst scaled
// Jacobian of its hexes does not drop. Sequential and in node order, so deterministic.
#include "front3d/smooth3d.hpp"

#include <algorithm>
#include <vector>

#include "ila/hex.hpp"
#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila {

std::size_t smooth_hexes(Mesh& mesh, Index first_free, int iterations) {
  using quality_detail::kHexEdges;
  const std::size_t n = mesh.nodes.size();
  if (iterations <= 0 || first_free < 0 || std::size_t(first_free) >= n) return 0;
  std::vector<std::vector<Index>> hexes_of(n), nbr(n);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    const Hex& x = mesh.hexes[h];
    for (Index v : x)
      if (v >= first_free) hexes_of[v].push_back(Index(h));
    for (const auto& e : kHexEdges) {
      if (x[e[0]] >= first_free) nbr[x[e[0]]].push_back(x[e[1]]);
      if (x[e[1]] >= first_free) nbr[x[e[1]]].push_back(x[e[0]]);
    }
  }
  for (auto& l : nbr) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  auto worst = [&](Index v) {
    double w = 2;
    for (Index h : hexes_of[v]) w = std::min(w, hex_scaled_jacobian(corners(mesh, mesh.hexes[h])));
    return w;
  };
  std::size_t moves = 0;
  for (int it = 0; it < iterations; ++it)
    for (std::size_t v = std::size_t(first_free); v < n; ++v) {
      if (nbr[v].empty()) continue;
      Vec3 c{};
      for (Index u : nbr[v]) c = c + mesh.nodes[u];
      c = (1.0 / double(nbr[v].size())) * c;
      const Vec3 old = mesh.nodes[v];
      const double before = worst(Index(v));
      mesh.nodes[v] = c;
      if (worst(Index(v)) < before)
        mesh.nodes[v] = old;
      else if (norm(c - old) > 1e-12 * (1 + norm(old)))
        ++moves;
    }
  return moves;
}

}  // namespace ila

namespace ila::front3d {

namespace {

/// Edge neighbours of the nodes >= first_free (sorted, unique); empty lists for the others.
std::vector<std::vector<Index>> edge_neighbours(std::size_t n, const std::vector<Hex>& hexes,
                                                Index first_free) {
  using quality_detail::kHexEdges;
  std::vector<std::vector<Index>> nbr(n);
  for (const Hex& h : hexes)
    for (const auto& e : kHexEdges) {
      const Index a = h[e[0]], b = h[e[1]];
      if (a >= first_free) nbr[a].push_back(b);
      if (b >= first_free) nbr[b].push_back(a);
    }
  for (auto& l : nbr) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return nbr;
}

/// Displacement d of node v with its component along lock[v] removed (when v is locked).
Vec3 locked(const std::vector<Vec3>& lock, std::size_t v, Vec3 d) {
  if (v >= lock.size()) return d;
  const Vec3 a = lock[v];
  return d - dot(d, a) * a;
}

}  // namespace

double worst_of(const std::vector<Vec3>& x, const std::vector<Hex>& hexes) {
  double w = 2;
  for (const Hex& h : hexes) {
    HexCorners c;
    for (int i = 0; i < 8; ++i) c[i] = x[h[i]];
    w = std::min(w, hex_scaled_jacobian(c));
  }
  return w;
}

int relax_laplacian(std::vector<Vec3>& x, const std::vector<Hex>& hexes, Index first_free,
                    int passes, double floor, const std::vector<Vec3>& lock) {
  if (passes <= 0 || first_free < 0 || std::size_t(first_free) >= x.size()) return 0;
  const auto nbr = edge_neighbours(x.size(), hexes, first_free);
  int kept = 0;
  std::vector<Vec3> next;
  for (int it = 0; it < passes; ++it) {
    next = x;
    for (std::size_t v = std::size_t(first_free); v < x.size(); ++v) {
      if (nbr[v].empty()) continue;
      Vec3 c{};
      for (Index u : nbr[v]) c = c + x[u];
      next[v] = x[v] + locked(lock, v, (1.0 / double(nbr[v].size())) * c - x[v]);
    }
    if (worst_of(next, hexes) <= floor) break;
    x.swap(next);
    ++kept;
  }
  return kept;
}

std::size_t optimise_min_jacobian(std::vector<Vec3>& x, const std::vector<Hex>& hexes,
                                  Index first_free, const OptimiseOptions& o,
                                  const std::vector<Vec3>& lock) {
  using quality_detail::kHexEdges;
  const std::size_t n = x.size();
  if (o.sweeps <= 0 || first_free < 0 || std::size_t(first_free) >= n) return 0;
  std::vector<std::vector<Index>> hexes_of(n), nbr(n);
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    for (Index v : hexes[h])
      if (v >= first_free) hexes_of[v].push_back(Index(h));
    for (const auto& e : kHexEdges) {
      const Index a = hexes[h][e[0]], b = hexes[h][e[1]];
      if (a >= first_free) nbr[a].push_back(b);
      if (b >= first_free) nbr[b].push_back(a);
    }
  }
  for (auto& l : nbr) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  // (worst, sum) of the scaled Jacobians of v's hexes.
  auto quality = [&](Index v) {
    double w = 2, s = 0;
    for (Index h : hexes_of[v]) {
      HexCorners c;
      for (int i = 0; i < 8; ++i) c[i] = x[hexes[h][i]];
      const double q = hex_scaled_jacobian(c);
      w = std::min(w, q);
      s += q;
    }
    return std::pair<double, double>{w, s};
  };
  auto better = [](std::pair<double, double> a, std::pair<double, double> b) {
    return a.first > b.first + 1e-12 || (a.first >= b.first - 1e-12 && a.second > b.second + 1e-12);
  };
  std::vector<double> step(n, 0);
  for (std::size_t v = std::size_t(first_free); v < n; ++v) {
    double e = 0;
    for (Index u : nbr[v]) e += norm(x[u] - x[v]);
    step[v] = nbr[v].empty() ? 0 : o.first_step * e / double(nbr[v].size());
  }
  std::vector<int> halved(n, 0);
  std::size_t moves = 0;
  const Vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int it = 0; it < o.sweeps; ++it)
    for (std::size_t v = std::size_t(first_free); v < n; ++v) {
      if (nbr[v].empty() || halved[v] > o.halvings) continue;
      const Vec3 old = x[v];
      auto best = quality(Index(v));
      Vec3 best_x = old;
      Vec3 lap{};
      for (Index u : nbr[v]) lap = lap + x[u];
      lap = (1.0 / double(nbr[v].size())) * lap;
      std::vector<Vec3> trials = {old + locked(lock, v, lap - old)};
      for (const Vec3& d : dirs) trials.push_back(old + step[v] * locked(lock, v, d));
      for (const Vec3& t : trials) {
        x[v] = t;
        const auto q = quality(Index(v));
        if (better(q, best)) {
          best = q;
          best_x = t;
        }
      }
      x[v] = best_x;
      if (best_x == old) {
        step[v] *= 0.5;
        ++halved[v];
      } else {
        ++moves;
      }
    }
  return moves;
}

}  // namespace ila::front3d
