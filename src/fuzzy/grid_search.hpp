// Fuzzy node placement on a local xi-eta grid (paper section 3.5 (3a), Figure 10): a virtual node
// at every grid point, the superposed membership evaluated there, the node put at the argmax, then
// the grid refined around it. Shared by 2-D steps and by the 3-D mapped planes (section 3.5 (3b)).
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <optional>
#include <vector>

#include "ila/geometry.hpp"

namespace ila::fuzzy {

/// The mapping from grid coordinates to the plane: x = origin + xi * e1 + eta * e2, xi, eta in
/// [-1, 1].
struct LocalFrame {
  Vec2 origin;  ///< centre of the grid (usually the ideal node position)
  Vec2 e1;      ///< half-extent vector along xi
  Vec2 e2;      ///< half-extent vector along eta
  /// Point of grid coordinates (xi, eta).
  Vec2 at(double xi, double eta) const { return origin + xi * e1 + eta * e2; }
};

/// Resolution of the search.
struct GridOptions {
  int points = 11;        ///< grid points per axis (odd, >= 3)
  int refinements = 2;    ///< zoom-ins around the best point, each to the neighbouring cells
  std::size_t grain = 64; ///< TBB grain: grid points per task (small grids stay serial)
};

/// Best point found and its superposed membership.
struct Placement {
  Vec2 point;        ///< where the new node goes
  double score = 0;  ///< superposed membership there (> 0)
};

/// Maximise score(point) over the grid of `frame`, refined `refinements` times. score must be
/// thread-safe and return 0 for infeasible points (intersection, outside, inverted). Scores are
/// computed in parallel; the argmax is taken serially with the lowest grid index winning ties, so
/// the result is the same for any thread count. Empty when every point scores 0.
template <class Score>
std::optional<Placement> grid_search(const LocalFrame& frame, const GridOptions& opt,
                                     Score&& score) {
  const int n = opt.points < 3 ? 3 : opt.points;
  std::vector<double> values(std::size_t(n) * n);
  LocalFrame f = frame;
  std::optional<Placement> best;
  for (int level = 0; level <= opt.refinements; ++level) {
    const double step = 2.0 / (n - 1);
    auto eval = [&](std::size_t k) {
      const int i = int(k % n), j = int(k / n);
      values[k] = score(f.at(-1.0 + i * step, -1.0 + j * step));
    };
    if (values.size() > opt.grain)
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, values.size(), opt.grain),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t k = r.begin(); k != r.end(); ++k) eval(k);
                        });
    else
      for (std::size_t k = 0; k < values.size(); ++k) eval(k);
    std::size_t arg = values.size();
    double v = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
      if (values[k] > v) v = values[k], arg = k;
    if (arg == values.size()) break;  // nothing feasible at this level: keep the coarser best
    const Vec2 p = f.at(-1.0 + int(arg % n) * step, -1.0 + int(arg / n) * step);
    if (!best || v > best->score) best = Placement{p, v};
    // Zoom onto the cells around the best point.
    f.origin = best->point;
    f.e1 = step * f.e1;
    f.e2 = step * f.e2;
  }
  return best;
}

}  // namespace ila::fuzzy
