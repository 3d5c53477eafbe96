// Quality optimisation of the nodes the general front made (the paper never smooths, section
// 4; docs/ila-notes.md asks to measure a light, quality-guarded smoothing): a per-node ascent of
// the worst scaled Jacobian of the node's hexes. Input-surface nodes never move.
#pragma once
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front3d {

/// Parameters of the relaxation and the ascent.
struct OptimiseOptions {
  int laplacian_passes = 30;      ///< Jacobi Laplacian passes first (0 = none)
  double laplacian_floor = 0.05;  ///< a pass is kept only when every hex stays above this SJ
  int sweeps = 8;                 ///< passes over the free nodes, in node order
  double first_step = 0.2;        ///< first trial step / the node's mean edge length
  int halvings = 4;               ///< step halvings after a pass of no improvement at a node
};

/// Smallest scaled Jacobian of the hexes at node positions x (2 for no hexes).
double worst_of(const std::vector<Vec3>& x, const std::vector<Hex>& hexes);

/// Relax the nodes >= first_free: Jacobi passes moving each to the mean of its edge neighbours,
/// a pass kept only while every hex's scaled Jacobian stays above `floor` (a global,
/// deterministic relaxation: it lets the corners of a mapped core stand out of a curved front,
/// which no single-node move can). Returns the passes kept.
/// `lock` (empty, or one vector per node): a node with a non-zero unit vector moves only
/// perpendicular to it (the layer height of an inward-layer node is kept).
int relax_laplacian(std::vector<Vec3>& nodes, const std::vector<Hex>& hexes, Index first_free,
                    int passes, double floor, const std::vector<Vec3>& lock = {});

/// Move every node >= first_free, one at a time, to the best of its Laplacian point and six
/// axis steps when that raises the worst scaled Jacobian of its hexes (ties: raises their sum).
/// Sequential and in node order, so deterministic. `lock` as for relax_laplacian. Returns the
/// number of accepted moves.
std::size_t optimise_min_jacobian(std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                                  Index first_free, const OptimiseOptions& options = {},
                                  const std::vector<Vec3>& lock = {});

}  // namespace ila::front3d
