// Shape parameters of a (virtual) quadrilateral (paper section 3.5 (1), Figure 8) and their fuzzy
// product: how good a would-be element is, 1 for a rectangle of the target size and aspect.
#pragma once
#include <array>

#include "fuzzy/membership.hpp"
#include "ila/geometry.hpp"

namespace ila::fuzzy {

/// What the step wants the element to look like.
struct ShapeTarget {
  double size = 1;          ///< l0: target element size from the size field
  double aspect = 1;        ///< target height/width; width runs along side S1 (p[0] -> p[1])
  bool weight_size = true;  ///< false: ignore the size terms (closure templates)
};

/// Widths of the membership functions (documented in docs/algorithm.md).
struct MembershipWidths {
  double opposite_edges = 0.55;   ///< S1/S3, S2/S4
  double diagonals = 0.5;         ///< l1/l2
  double size = 0.45;             ///< sqrt(A) / sqrt(aspect * l0^2)
  double height = 0.45;           ///< mean of S2, S4 against aspect * l0
  double opposite_angles = 0.35;  ///< theta1/theta3, theta2/theta4
  double mean_edge_ratio = 0.5;   ///< (S1/S3 + S2/S4) / 2
  double sum_ratio = 0.5;         ///< (S1 + S2) / (S3 + S4)
  double right_angle = 1.0;       ///< radians: each corner against 90 degrees
};

/// Product of the memberships of the paper's six parameter kinds (eight numbers) of quad p[0..3]
/// (counter-clockwise): side lengths S1..S4 (S_i from p[i] to p[i+1]), the diagonal ratio l1/l2,
/// sqrt of the area, the corner angles; plus each corner against 90 degrees. 0 for a quad that
/// is not strictly convex or has no positive area.
double quad_membership(const std::array<Vec2, 4>& p, const ShapeTarget& target,
                       const MembershipWidths& w = {});

/// quad_membership, or 0 as soon as the product is sure to be below floor.value (the same value
/// whenever it is not).
double quad_membership(const std::array<Vec2, 4>& p, const ShapeTarget& target,
                       const MembershipWidths& w, const Floor& floor);

/// Minimum over corners of the sine of the corner angle (Verdict's scaled Jacobian for quads).
double quad_scaled_jacobian(const std::array<Vec2, 4>& p);

}  // namespace ila::fuzzy
