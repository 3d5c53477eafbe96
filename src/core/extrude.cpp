// extrude_surface: the closed quad surface of a planar quad mesh swept along +z (the input of
// `ila hex` for prismatic examples, made by the project itself).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "ila/error.hpp"
#include "ila/hex.hpp"

namespace ila {

Mesh extrude_surface(const Mesh& planar, double height, int layers) {
  if (!(height > 0) || !std::isfinite(height))
    throw InputError(fmt::format("--height: must be a finite number > 0, got {:g}", height));
  if (layers < 1) throw InputError(fmt::format("--layers: must be >= 1, got {}", layers));
  if (!planar.hexes.empty() || planar.quads.empty())
    throw InputError("not a planar quad mesh (needs quads and no hexes)");
  for (const Quad& q : planar.quads)
    for (Index v : q)
      if (v < 0 || std::size_t(v) >= planar.nodes.size())
        throw InputError("a quad uses a node that does not exist");
  // Orientation: counter-clockwise from +z expected; a clockwise mesh is taken reversed.
  double area = 0;
  for (const Quad& q : planar.quads)
    for (int i = 0; i < 4; ++i)
      area += cross(xy(planar.nodes[q[i]]), xy(planar.nodes[q[(i + 1) % 4]]));
  std::vector<Quad> quads = planar.quads;
  if (area < 0)
    for (Quad& q : quads) std::swap(q[1], q[3]);
  for (const Vec3& p : planar.nodes)
    if (std::fabs(p.z) > 1e-9 * (1 + std::fabs(p.x) + std::fabs(p.y)))
      throw InputError("not a planar mesh (nodes off z = 0)");
  // Boundary edges: directed edges whose reverse is not used.
  std::map<std::pair<Index, Index>, int> directed;
  for (const Quad& q : quads)
    for (int i = 0; i < 4; ++i) ++directed[{q[i], q[(i + 1) % 4]}];
  std::vector<std::pair<Index, Index>> boundary;
  for (const auto& [e, n] : directed) {
    if (n > 1) throw InputError("not a conforming quad mesh (an edge used twice the same way)");
    if (!directed.count({e.second, e.first})) boundary.push_back(e);
  }
  // Nodes: layer k of node v is v + k * N (only boundary nodes are used in the middle layers,
  // unused ones are dropped at the end).
  const Index n = Index(planar.nodes.size());
  Mesh s;
  s.kind = MeshKind::Surface;
  for (int k = 0; k <= layers; ++k)
    for (const Vec3& p : planar.nodes) s.nodes.push_back({p.x, p.y, height * k / layers});
  for (const Quad& q : quads) {
    s.quads.push_back({q[0], q[3], q[2], q[1]});  // bottom faces -z
    s.quad_tags.push_back(1);
  }
  for (const Quad& q : quads) {
    s.quads.push_back({q[0] + layers * n, q[1] + layers * n, q[2] + layers * n, q[3] + layers * n});
    s.quad_tags.push_back(2);
  }
  for (int k = 0; k < layers; ++k)
    for (const auto& [a, b] : boundary) {
      // The domain is on the left of a -> b, so (a, b, b', a') faces outwards.
      s.quads.push_back({a + k * n, b + k * n, b + (k + 1) * n, a + (k + 1) * n});
      s.quad_tags.push_back(3);
    }
  // Compact the nodes.
  std::vector<Index> renum(s.nodes.size(), kNone);
  std::vector<Vec3> kept;
  for (Quad& q : s.quads)
    for (Index& v : q) {
      if (renum[v] == kNone) {
        renum[v] = Index(kept.size());
        kept.push_back(s.nodes[v]);
      }
      v = renum[v];
    }
  s.nodes = std::move(kept);
  s.names = {{{2, 1}, "bottom"}, {{2, 2}, "top"}, {{2, 3}, "side"}};
  s.normalise_tags();
  return s;
}

}  // namespace ila
