// Quality-guarded Laplacian smoothing of the nodes a sweep created (the input surface's nodes
// never move): a node goes to the mean of its edge neighbours only when the worst scaled
// Jacobian of its hexes does not drop. Sequential and in node order, so deterministic.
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
