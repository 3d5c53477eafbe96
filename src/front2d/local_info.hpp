// Collection of local geometric information around the chosen place (paper section 3.2): the
// chain of neighbouring front vertices with their angles and segment lengths, the field values
// there, and every front segment near enough to matter for intersection checks.
#pragma once
#include <vector>

#include "front2d/front.hpp"
#include "ila/fields.hpp"

namespace ila::front2d {

/// What a step knows about its neighbourhood.
struct LocalInfo {
  Index v = kNone;                ///< the chosen front vertex
  std::vector<Index> chain;       ///< front vertices v-k .. v .. v+k (k = neighbourhood)
  std::vector<double> angle_deg;  ///< interior angle at each chain vertex (degrees)
  std::vector<double> length;     ///< length of the segment starting at each chain vertex
  int centre = 0;                 ///< index of v in chain
  double size = 1;                ///< target size l0 at v
  double aspect = 1;              ///< target height/width at v
  std::vector<Index> nearby;      ///< front segments (start vertex ids) within reach of the step
  geom::Rect reach;               ///< the rectangle `nearby` was collected in
  /// Chain vertex at offset o from v (o in [-k, k]).
  Index at(int o) const { return chain[std::size_t(centre + o)]; }
  /// Angle (degrees) at offset o.
  double angle_at(int o) const { return angle_deg[std::size_t(centre + o)]; }
};

/// Gather the local information at v. `reach` is how far (in multiples of the local size) the
/// nearby-segment search extends around the chain's neighbourhood of v.
/// `size_scale` multiplies the size field (the last-resort closure meshes at twice the size).
LocalInfo collect_local_info(const Front& front, const Fields& fields, Index v, int neighbourhood,
                             double reach, double size_scale = 1.0);

}  // namespace ila::front2d
