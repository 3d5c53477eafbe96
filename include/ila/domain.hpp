// A discretised planar domain: the initial front of 2-D ILA (paper section 3.1).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "ila/geometry.hpp"

namespace ila {

/// One closed boundary loop, already split into segments.
/// Segment i runs from points[i] to points[(i + 1) % n] and lies on input curve curve_tags[i].
struct BoundaryLoop {
  std::vector<Vec2> points;     ///< loop vertices, not repeated at the end
  std::vector<int> curve_tags;  ///< curve tag of each segment (same size as points)
};

/// A planar domain: loops[0] is the outer boundary (counter-clockwise), the rest are holes
/// (clockwise), so the domain is always on the left of every segment.
/// Invariant after read_geometry_2d: every loop has an even number of segments (an all-quad mesh
/// needs it), loops are simple and disjoint.
struct Domain2D {
  std::vector<BoundaryLoop> loops;         ///< outer loop first, then holes
  std::map<int, std::string> curve_names;  ///< curve tag -> physical name (may be empty)
  std::string source;                      ///< where it came from, for messages
  /// Total number of boundary segments over all loops.
  std::size_t segment_count() const {
    std::size_t n = 0;
    for (const auto& l : loops) n += l.points.size();
    return n;
  }
};

/// Signed area of a closed polygon (> 0 counter-clockwise).
double signed_area(const std::vector<Vec2>& pts);
/// Crossing-number test: true when p is inside the closed polygon (either orientation; a point
/// on the boundary may go either way).
bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p);
/// True when p is inside the outer loop and inside no hole (crossing-number tests as above).
bool point_in_domain(const Domain2D& d, Vec2 p);
/// Area enclosed by a domain: outer area minus hole areas.
double domain_area(const Domain2D& d);

}  // namespace ila
