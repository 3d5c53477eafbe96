// Quality optimisation of the nodes the general front made (the paper never smooths, section
// 4; docs/ila-notes.md asks to measure a light, quality-guarded smoothing): a per-node ascent of
// the worst scaled Jacobian of the node's hexes. Input-surface nodes never move.
#pragma once
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front3d {

/// Parameters of the ascent.
struct OptimiseOptions {
  int sweeps = 8;           ///< passes over the free nodes, in node order
  double first_step = 0.2;  ///< first trial step / the node's mean edge length
  int halvings = 4;         ///< step halvings after a pass of no improvement at a node
};

/// Move every node >= first_free, one at a time, to the best of its Laplacian point and six
/// axis steps when that raises the worst scaled Jacobian of its hexes (ties: raises their sum).
/// Sequential and in node order, so deterministic. Returns the number of accepted moves.
std::size_t optimise_min_jacobian(std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                                  Index first_free, const OptimiseOptions& options = {});

}  // namespace ila::front3d
