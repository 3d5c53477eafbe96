// Membership functions of the fuzzy evaluation (paper section 3.5 (3), Figure 9): each maps a shape
// parameter to a degree of appropriateness in [0, 1], 1 at the ideal value.
#pragma once
#include <cmath>
#include <limits>

namespace ila::fuzzy {

/// Membership of a positive ratio r whose ideal is 1: exp(-(ln r / w)^2).
/// Gaussian in log-ratio, so r and 1/r are judged alike (a side twice too long is as bad as one
/// half too long); equals 1/e at r = e^w. Non-positive or non-finite r gives 0.
inline double ratio_membership(double r, double w) {
  if (!(r > 0) || !std::isfinite(r)) return 0.0;
  const double t = std::log(r) / w;
  return std::exp(-t * t);
}

/// Membership of an angle (radians) against an ideal angle: exp(-((a - ideal) / w)^2).
inline double angle_membership(double a, double ideal, double w) {
  const double t = (a - ideal) / w;
  return std::exp(-t * t);
}

/// Membership that only penalises small values: 1 for a >= good, falling smoothly to 0 at 0
/// ((a/good)^2 (3 - 2 a/good), a smoothstep). Used for clearances and remaining front angles.
inline double lower_membership(double a, double good) {
  if (!(a > 0)) return 0.0;
  if (a >= good) return 1.0;
  const double t = a / good;
  return t * t * (3 - 2 * t);
}

/// A score that a grid point must reach to matter: the score of a feasible point already known
/// (the centre of the grid). A bounded score may stop early and return 0 for a point once it is
/// sure the point scores strictly less (every membership is <= 1, so a partial product bounds
/// the whole from above); such a point can never be the argmax.
struct Floor {
  double value = 0;  ///< known feasible score; 0: nothing may be skipped
  /// Largest sum of squared membership exponents (exp(-sum) is the quad membership) that can
  /// still reach `value`: -ln(value) plus a margin far above the rounding of log and exp.
  double max_exponent = std::numeric_limits<double>::infinity();
  /// The floor of a known feasible score s.
  static Floor of(double s) {
    Floor f;
    if (s > 0) {
      f.value = s;
      f.max_exponent = -std::log(s) + 1e-9;
    }
    return f;
  }
  /// True when a partial product mu (an upper bound of the point's score) already proves the
  /// point scores below the floor.
  bool beaten(double mu) const { return mu < value; }
};

}  // namespace ila::fuzzy
