// The general front's strategy: layers 0..max_layers, a mapped core after each when the front is
// a logical cube, the best worst scaled Jacobian kept.
#include "front3d/general.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "front3d/advance3d.hpp"
#include "front3d/front.hpp"
#include "front3d/smooth3d.hpp"
#include "ila/quality.hpp"

namespace ila::front3d {

GeneralResult general_front(const std::vector<Vec3>& nodes, const std::vector<Quad>& faces,
                            const Fields& fields, const GeneralOptions& o) {
  GeneralResult best;
  std::vector<Vec3> x = nodes;
  std::vector<Quad> front = faces;
  std::vector<Hex> hexes;
  std::vector<int> layer_of;
  std::vector<Vec3> lock;  // per node: the height direction of a first-layer node, else 0
  std::string last_cube_reason, layer_reason, core_reason, element_reason;
  int layers = 0;
  // Finish a candidate result after l layers: relax and optimise its new nodes (Laplacian
  // passes given), measure it, and name the layers in its strategy.
  auto finish = [&](GeneralResult& r, int l, int passes) {
    if (o.optimise) {
      const std::vector<Vec3> none;
      // The first layer keeps its heights when a second one separates it from the core.
      const std::vector<Vec3>& lk = o.keep_layer_heights && l >= 2 ? lock : none;
      relax_laplacian(r.nodes, r.hexes, Index(nodes.size()), passes, o.optimiser.laplacian_floor,
                      lk);
      r.optimised = optimise_min_jacobian(r.nodes, r.hexes, Index(nodes.size()), o.optimiser, lk);
    }
    r.min_sj = worst_of(r.nodes, r.hexes);
    r.layers = l;
    r.ok = r.min_sj > 0;
    return l == 0 ? std::string() : fmt::format("{} inward ILA layer{} + ", l, l > 1 ? "s" : "");
  };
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
      // Jacobi relaxation spreads about one cell per pass: at least 3 passes per core cell.
      const std::string prefix =
          finish(r, l,
                 std::max(o.optimiser.laplacian_passes,
                          3 * std::max({cube->n[0], cube->n[1], cube->n[2]})));
      r.core = cube->n;
      r.strategy =
          fmt::format("{}mapped core {}x{}x{}", prefix, cube->n[0], cube->n[1], cube->n[2]);
      if (!r.ok)
        core_reason = fmt::format(
            "; the mapped core {}x{}x{} after {} layers folds (scaled "
            "Jacobian {:.3g})",
            cube->n[0], cube->n[1], cube->n[2], l, r.min_sj);
      if (r.ok && (!best.ok || r.min_sj > best.min_sj + 1e-9)) best = std::move(r);
    } else {
      last_cube_reason = why;
      // A layer without wrapped edges keeps the front's topology: it cannot become a cube.
      const Front fr = build_front(x, front);
      bool wraps = false;
      for (const auto& d : fr.dihedral)
        for (double a : d) wraps = wraps || a < o.layer.wrap_below;
      if (!wraps) {
        layer_reason = "; no edge to wrap, so inward layers keep that topology";
        break;
      }
    }
    if (l == o.max_layers) break;
    // A refused layer is retried with halved start heights (a local regeneration, section 4).
    LayerResult lr;
    LayerOptions lo = o.layer;
    for (int attempt = 0; attempt <= o.layer_retries; ++attempt, lo.height_scale *= 0.5) {
      lr = inward_layer(x, front, fields, lo);
      if (lr.ok) break;
    }
    if (!lr.ok) {
      layer_reason = fmt::format("; inward layer {} not made: {}", l + 1, lr.reason);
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
  // No logical cube: the element-by-element front (advance3d.hpp) on the front the layers left,
  // then on the input itself (the layers may have made the front harder to close).
  GeneralResult stuck;  // the farthest element-by-element attempt, when none finishes
  if (o.element_front) {
    std::vector<std::pair<int, std::vector<Quad>>> starts;
    starts.emplace_back(layers, front);
    if (layers > 0) starts.emplace_back(0, faces);
    for (const auto& [l, start] : starts) {
      GeneralResult r;
      r.nodes = l == layers ? x : nodes;
      const std::size_t layer_hexes = l == layers ? hexes.size() : 0;
      r.hexes.assign(hexes.begin(), hexes.begin() + std::ptrdiff_t(layer_hexes));
      r.hex_layer.assign(layer_of.begin(), layer_of.begin() + std::ptrdiff_t(layer_hexes));
      AdvanceResult a = advance_front(r.nodes, start, fields, o.advance);
      if (!a.ok) {
        element_reason += l == layers ? fmt::format("; {}", a.reason)
                                      : fmt::format(" (on the input: {})", a.reason);
        // The attempt that got farthest is what --dump-on-failure shows.
        if (r.hexes.size() + a.hexes.size() > stuck.hexes.size() || stuck.nodes.empty()) {
          stuck.nodes = r.nodes;
          stuck.hexes = r.hexes;
          stuck.hexes.insert(stuck.hexes.end(), a.hexes.begin(), a.hexes.end());
          stuck.hex_layer = r.hex_layer;
          stuck.hex_layer.insert(stuck.hex_layer.end(), a.hexes.size(), l);
          stuck.left = std::move(a.left);
          stuck.layers = l;
        }
        continue;
      }
      r.hexes.insert(r.hexes.end(), a.hexes.begin(), a.hexes.end());
      r.hex_layer.insert(r.hex_layer.end(), a.hexes.size(), l);
      const std::string prefix = finish(r, l, o.optimiser.laplacian_passes);
      r.core = a.core;
      r.strategy = fmt::format(
          "{}element-by-element front ({} hexes{}){}", prefix, a.element_hexes,
          a.undone > 0 ? fmt::format(", {} taken back", a.undone) : "",
          a.core == std::array<int, 3>{}
              ? std::string()
              : fmt::format(" + mapped core {}x{}x{}", a.core[0], a.core[1], a.core[2]));
      if (r.ok) return r;
      element_reason =
          fmt::format("; the element-by-element front folds (scaled Jacobian {:.3g})", r.min_sj);
    }
  }
  best = GeneralResult{};
  best.reason =
      last_cube_reason.empty()
          ? fmt::format("general 3-D front: {}{}", core_reason.substr(2), element_reason)
          : fmt::format(
                "general 3-D front: after {} inward layer{} the front ({} faces) is not a "
                "logical cube ({}){}{}{}",
                layers, layers == 1 ? "" : "s", front.size(), last_cube_reason, layer_reason,
                core_reason, element_reason);
  if (stuck.hexes.size() > hexes.size()) {  // what was left, for --dump-on-failure
    best.nodes = std::move(stuck.nodes);
    best.hexes = std::move(stuck.hexes);
    best.hex_layer = std::move(stuck.hex_layer);
    best.left = std::move(stuck.left);
    best.layers = stuck.layers;
    return best;
  }
  best.nodes = std::move(x);
  best.hexes = std::move(hexes);
  best.hex_layer = std::move(layer_of);
  best.left = std::move(front);
  best.layers = layers;
  return best;
}

}  // namespace ila::front3d
