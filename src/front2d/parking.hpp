// Parking of failed places (paper section 3.3's "postponed" places, made cheap): a place where no
// step could be made is not planned again until the front changes where its attempt reads.
// Retrying such places was most of the time of big runs (280k failed plans, 20 of 46 s at 513k
// quads); skipping them gives exactly the same run.
#pragma once
#include <vector>

#include "front2d/front.hpp"
#include "front2d/local_info.hpp"
#include "geometry/bucket_grid.hpp"

namespace ila::front2d {

/// The region a failed attempt at f read: a place's attempt (small loop, sewing, plan) is a pure
/// function of the front within it (the local information's reach, the chain and its neighbours,
/// the ends of every nearby segment, the sewing's reach, and the loop when it is small), the
/// fields and the parameters.
geom::Rect attempt_region(const Front& front, const LocalInfo& li, Index f);

/// Places known to fail, each with the region its attempt read (in a bucket grid of the front's
/// geometry, so a change finds the places it may affect).
class ParkedPlaces {
 public:
  /// Empty, over the front's extent and cell size.
  ParkedPlaces(geom::Rect extent, double cell) : grid_(extent, cell) {}
  /// Park f with the region of its failed attempt (replaces an earlier one).
  void park(Index f, const geom::Rect& region);
  /// True while f is parked: nothing its attempt reads has changed since it failed.
  bool contains(Index f) const { return grid_.contains(f); }
  /// Unpark the places whose region's cells meet the change `r`.
  void wake(const geom::Rect& r);
  /// Unpark every place (a seam changes the loop parities that seams elsewhere read).
  void wake_all();

 private:
  geom::BucketGrid grid_;        ///< parked places by their regions
  std::vector<Index> list_;      ///< parked places (may hold ids no longer parked), for wake_all
  std::vector<Index> woken_;     ///< scratch of wake()
  std::size_t compact_at_ = 64;  ///< list_ size that triggers dropping stale ids
};

}  // namespace ila::front2d
