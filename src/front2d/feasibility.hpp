// Validity of a would-be element against the front (paper section 5 (1): "it is necessary to
// inspect intersection of front boundaries"), with exact predicates over the bucketed neighbours.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "front2d/local_info.hpp"

namespace ila::front2d {

/// A would-be quad and which of its edges are new.
struct ElementCheck {
  std::array<Vec2, 4> q;   ///< corners, counter-clockwise
  unsigned new_edges = 0;  ///< bit i: edge q[i] -> q[i+1] is not on the front yet
  std::array<Index, 4> consumed{kNone, kNone, kNone, kNone};  ///< front segments it removes
};

/// Smallest scaled Jacobian accepted for any element made (guards against slivers; input corners
/// sharper than asin(kMinScaledJacobian) cannot be met anyway).
inline constexpr double kMinScaledJacobian = 0.02;

/// True when the quad is convex, not degenerate, its new edges cross no front segment and no front
/// node lies inside it.
bool feasible(const Front& front, const LocalInfo& li, const ElementCheck& e);

/// The nearby front segments an element does not consume, as flat end-point pairs with their
/// bounding boxes: built once per grid search and read at every grid point, so clearance() does
/// not go through the front's vertex -> node -> position indirections each time.
struct OpenSegments {
  /// One segment: its ends and its bounding box (lo, hi).
  struct Seg {
    Vec2 a, b, lo, hi;
  };
  std::vector<Seg> segs;  ///< in the order of LocalInfo::nearby
};

/// The alive segments of li.nearby that are not in `consumed`.
OpenSegments open_segments(const Front& front, const LocalInfo& li,
                           const std::array<Index, 4>& consumed);

/// Distance from p to the nearest of the segments, or `limit` when none is nearer (callers whose
/// membership is 1 beyond a distance pass it: segments farther away are then skipped by their
/// bounding boxes).
double clearance(const OpenSegments& open, Vec2 p, double limit = INFINITY);

/// Interior angle (radians, (0, 2 pi]) at `at` of a front running prev -> at -> next.
double front_angle(Vec2 prev, Vec2 at, Vec2 next);

}  // namespace ila::front2d
