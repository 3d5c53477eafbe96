// Least-squares similarity transforms between matched point sets: how a sweep carries a cap's
// interior nodes along with its boundary (the ring sweep around a torus, the straight and
// curved sweeps of prismatic surfaces), exact for rigid motions and uniform scalings.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "ila/geometry.hpp"

namespace ila::front3d {

/// Similarity transform x -> s R x + t.
struct Similarity {
  Eigen::Matrix3d rs = Eigen::Matrix3d::Identity();  ///< s R
  Eigen::Vector3d t = Eigen::Vector3d::Zero();       ///< translation
  /// Image of p.
  Vec3 operator()(Vec3 p) const {
    const Eigen::Vector3d y = rs * Eigen::Vector3d(p.x, p.y, p.z) + t;
    return {y.x(), y.y(), y.z()};
  }
};

/// Least-squares similarity (rotation, uniform scale, translation) taking a[i] to b[i] (Umeyama
/// 1991: SVD of the cross-covariance, with the reflection removed). a and b have the same size.
Similarity fit_similarity(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

}  // namespace ila::front3d
