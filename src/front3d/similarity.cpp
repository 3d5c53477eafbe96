// fit_similarity (see similarity.hpp).
#include "front3d/similarity.hpp"

namespace ila::front3d {

Similarity fit_similarity(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const std::size_t n = a.size();
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    ca += Eigen::Vector3d(a[i].x, a[i].y, a[i].z);
    cb += Eigen::Vector3d(b[i].x, b[i].y, b[i].z);
  }
  ca /= double(n);
  cb /= double(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double var = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x = Eigen::Vector3d(a[i].x, a[i].y, a[i].z) - ca;
    const Eigen::Vector3d y = Eigen::Vector3d(b[i].x, b[i].y, b[i].z) - cb;
    cov += y * x.transpose();
    var += x.squaredNorm();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1;
  const Eigen::Matrix3d r = svd.matrixU() * d * svd.matrixV().transpose();
  const double s = var > 0 ? (svd.singularValues().asDiagonal() * d).trace() / var : 1.0;
  Similarity out;
  out.rs = s * r;
  out.t = cb - out.rs * ca;
  return out;
}

}  // namespace ila::front3d
