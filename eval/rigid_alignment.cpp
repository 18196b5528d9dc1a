#include "eval/rigid_alignment.hpp"

#include <Eigen/SVD>
#include <algorithm>

namespace mvp::eval {

std::optional<SE3> alignRigid(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target) {
  if (source.size() != target.size() || source.size() < 3) return std::nullopt;
  const double n = static_cast<double>(source.size());
  Eigen::Vector3d mean_source = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_target = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < source.size(); ++i) {
    mean_source += source[i];
    mean_target += target[i];
  }
  mean_source /= n;
  mean_target /= n;
  // Cross-covariance of the centred sets; its SVD gives the rotation.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double spread = 0.0;
  for (std::size_t i = 0; i < source.size(); ++i) {
    covariance += (target[i] - mean_target) * (source[i] - mean_source).transpose();
    spread += (source[i] - mean_source).squaredNorm();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d singular = svd.singularValues();
  // Collinear (or coincident) points leave the second singular value at zero: no unique rotation.
  if (!(spread > 0.0) || singular(1) <= 1e-12 * std::max(1.0, singular(0))) {
    return std::nullopt;
  }
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  // Reflection guard: force det(R) = +1.
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) S(2, 2) = -1.0;
  const Eigen::Matrix3d R = svd.matrixU() * S * svd.matrixV().transpose();
  return SE3(R, mean_target - R * mean_source);
}

}  // namespace mvp::eval
