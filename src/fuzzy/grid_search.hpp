// Fuzzy node placement on a local xi-eta grid (paper section 3.5 (3a), Figure 10): a virtual node
// at every grid point, the superposed membership evaluated there, the node put at the argmax, then
// the grid refined around it. Shared by 2-D steps and by the 3-D mapped planes (section 3.5 (3b)).
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

#include "fuzzy/membership.hpp"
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
  int points = 11;         ///< grid points per axis (odd, >= 3)
  int refine_points = 5;   ///< grid points per axis of each zoomed grid (odd, >= 3)
  int refinements = 2;     ///< zoom-ins around the best point, each to the neighbouring cells
  std::size_t grain = 64;  ///< TBB grain: grid points per task
  /// Grids of at most this many points stay serial: the default 11 x 11 grid (121 points, ~10 us
  /// with the floor) ran slower on 2 threads than on 1 (plate at 100k quads: 4.02 s wall and
  /// 6.3 s CPU against 3.83 s and 3.8 s); the fine grids where threads pay (41 x 41 and up) split.
  std::size_t serial_up_to = 256;
};

/// Best point found and its superposed membership.
struct Placement {
  Vec2 point;        ///< where the new node goes
  double score = 0;  ///< superposed membership there (> 0)
};

/// Maximise score(point) over the feasible points of the grid of `frame`, refined `refinements`
/// times. score must be thread-safe; feasible(point) says whether a new node may go there
/// (no intersection, inside, not inverted): infeasible points count as 0 (paper section 3.5).
/// Scores are computed in parallel; feasibility is then tested in descending order of score, so
/// the first feasible point is the argmax of the zeroed distribution while only a few points pay
/// for the intersection test. Ties go to the lowest grid index, so the result is the same for any
/// thread count. Empty when no point with a positive score is feasible.
///
/// score may also take a Floor (score(point, floor)): then the centre of each grid is scored and
/// tested first and, when feasible, its score is the floor of every other point of that grid
/// (at a refinement the centre is the best point so far, feasible by construction). The argmax
/// is the same: it scores at least the centre, so it is never skipped, and every point that
/// would be popped before it scores at least as much, so is exact too. When the centre is not
/// feasible, every point is tested first and only the feasible ones are scored (same argmax).
template <class Score, class Feasible>
std::optional<Placement> grid_search(const LocalFrame& frame, const GridOptions& opt, Score&& score,
                                     Feasible&& feasible) {
  std::vector<double> values;
  std::vector<std::uint32_t> order;
  LocalFrame f = frame;
  std::optional<Placement> best;
  for (int level = 0; level <= opt.refinements; ++level) {
    const int n = std::max(3, level == 0 ? opt.points : opt.refine_points);
    values.assign(std::size_t(n) * n, 0.0);
    order.resize(values.size());
    const double step = 2.0 / (n - 1);
    auto point = [&](std::size_t k) {
      return f.at(-1.0 + int(k % n) * step, -1.0 + int(k / n) * step);
    };
    constexpr bool bounded = std::is_invocable_v<Score&, Vec2, const Floor&>;
    Floor floor;
    std::size_t centre = values.size();  // no centre scored first
    bool centre_feasible = false;        // tested once (when scored > 0), reused below
    if constexpr (bounded) {
      centre = values.size() / 2;  // (n/2, n/2): xi = eta = 0 for odd n
      const Vec2 pc = point(centre);
      values[centre] = score(pc, Floor{});
      const bool known = best && pc.x == best->point.x && pc.y == best->point.y;
      if (values[centre] > 0) centre_feasible = known || feasible(pc);
      if (centre_feasible) floor = Floor::of(values[centre]);
    }
    // Without a feasible centre nothing bounds the scores, and most such grids (places where
    // fronts meet) have no feasible point at all: every positive point would be scored, then
    // tested. There the feasibility is tested first and only feasible points are scored: the
    // argmax over feasible points (ties: lowest index) is the same either way. At 513k quads
    // the failing searches of pattern 3 were a quarter of the run, 60 % of it in scoring.
    const bool test_first = bounded && !centre_feasible;
    auto eval = [&](std::size_t k) {
      if (k == centre) return;
      if constexpr (bounded) {
        if (test_first) {
          const Vec2 p = point(k);
          values[k] = feasible(p) ? score(p, floor) : 0.0;
        } else {
          values[k] = score(point(k), floor);
        }
      } else {
        values[k] = score(point(k));
      }
    };
    if (values.size() > std::max(opt.grain, opt.serial_up_to))
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, values.size(), opt.grain),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t k = r.begin(); k != r.end(); ++k) eval(k);
                        });
    else
      for (std::size_t k = 0; k < values.size(); ++k) eval(k);
    std::size_t m = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
      if (values[k] > 0) order[m++] = std::uint32_t(k);
    // Candidates in descending order of score (ties: lowest index) from a heap: the best is
    // usually feasible, so this is O(n) where sorting them all was O(n log n) and serial (a
    // third of a 201 x 201 search on 2 threads). The order popped is the sorted order exactly.
    auto worse = [&](std::uint32_t a, std::uint32_t b) {
      return values[a] != values[b] ? values[a] < values[b] : a > b;
    };
    std::make_heap(order.begin(), order.begin() + std::ptrdiff_t(m), worse);
    std::optional<Placement> here;
    for (std::size_t left = m; left > 0; --left) {
      const std::uint32_t k = order[0];
      const Vec2 p = point(k);
      if (k == centre ? centre_feasible : test_first || feasible(p)) {
        here = Placement{p, values[k]};
        break;
      }
      std::pop_heap(order.begin(), order.begin() + std::ptrdiff_t(left), worse);
    }
    if (!here) break;  // nothing feasible at this level: keep the coarser best
    if (!best || here->score > best->score) best = here;
    // Zoom onto the cells around the best point.
    f.origin = best->point;
    f.e1 = step * f.e1;
    f.e2 = step * f.e2;
  }
  return best;
}

/// grid_search where every point is feasible.
template <class Score>
std::optional<Placement> grid_search(const LocalFrame& frame, const GridOptions& opt,
                                     Score&& score) {
  return grid_search(frame, opt, score, [](Vec2) { return true; });
}

}  // namespace ila::fuzzy
