// The general front's strategy: layers 0..max_layers, a mapped core after each when the front is
// a logical cube, the best worst scaled Jacobian kept.
#include "front3d/general.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "ila/quality.hpp"

namespace ila::front3d {

namespace {

double worst_sj(const std::vector<Vec3>& x, const std::vector<Hex>& hexes) {
  double w = 2;
  for (const Hex& h : hexes) {
    HexCorners c;
    for (int i = 0; i < 8; ++i) c[i] = x[h[i]];
    w = std::min(w, hex_scaled_jacobian(c));
  }
  return w;
}

}  // namespace

GeneralResult general_front(const std::vector<Vec3>& nodes, const std::vector<Quad>& faces,
                            const Fields& fields, const GeneralOptions& o) {
  GeneralResult best;
  std::vector<Vec3> x = nodes;
  std::vector<Quad> front = faces;
  std::vector<Hex> hexes;
  std::vector<int> layer_of;
  std::vector<Vec3> lock;  // per node: the height direction of a first-layer node, else 0
  std::string last_cube_reason, layer_reason;
  int layers = 0;
  for (int l = 0; l <= o.max_layers; ++l) {
    std::string why;
    if (auto cube = find_logical_cube(front, &why)) {
      GeneralResult r;
      r.nodes = x;
      r.hexes = hexes;
      r.hex_layer = layer_of;
      const std::vector<Hex> core = mapped_fill(r.nodes, *cube, o.mapped);
      r.hexes.insert(r.hexes.end(), core.begin(), core.end());
      r.hex_layer.insert(r.hex_layer.end(), core.size(), l);
      if (o.optimise) {
        const std::vector<Vec3> none;
        const std::vector<Vec3>& lk = o.keep_layer_heights ? lock : none;
        relax_laplacian(r.nodes, r.hexes, Index(nodes.size()), o.optimiser.laplacian_passes,
                        o.optimiser.laplacian_floor, lk);
        r.optimised = optimise_min_jacobian(r.nodes, r.hexes, Index(nodes.size()), o.optimiser, lk);
      }
      r.min_sj = worst_sj(r.nodes, r.hexes);
      r.layers = l;
      r.core = cube->n;
      r.ok = r.min_sj > 0;
      r.strategy = fmt::format(
          "{}mapped core {}x{}x{}",
          l == 0 ? std::string() : fmt::format("{} inward ILA layer{} + ", l, l > 1 ? "s" : ""),
          cube->n[0], cube->n[1], cube->n[2]);
      if (r.ok && (!best.ok || r.min_sj > best.min_sj + 1e-9)) best = std::move(r);
    } else {
      last_cube_reason = why;
    }
    if (l == o.max_layers) break;
    LayerResult lr = inward_layer(x, front, fields, o.layer);
    if (!lr.ok) {
      layer_reason = fmt::format("inward layer {} not made: {}", l + 1, lr.reason);
      break;
    }
    ++layers;
    if (layers == 1) {  // the boundary layer (section 3.5 (2b): aspect matters near the wall)
      lock.resize(x.size() - lr.new_nodes);
      lock.insert(lock.end(), lr.height_dir.begin(), lr.height_dir.end());
    }
    hexes.insert(hexes.end(), lr.hexes.begin(), lr.hexes.end());
    layer_of.insert(layer_of.end(), lr.hexes.size(), l);
    front = std::move(lr.front);
  }
  if (best.ok) return best;
  best.ok = false;
  best.reason = fmt::format(
      "general 3-D front: after {} inward layer{} the front ({} faces) is not a logical cube "
      "({}){}",
      layers, layers == 1 ? "" : "s", front.size(), last_cube_reason,
      layer_reason.empty() ? std::string() : "; " + layer_reason);
  return best;
}

}  // namespace ila::front3d
