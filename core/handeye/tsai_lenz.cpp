#include <Eigen/Dense>
#include <cmath>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "core/handeye/solvers.h"

namespace camstick::handeye {
namespace {

/// 2 sin(theta/2) n: twice the vector part of the unit quaternion with w >= 0. Unlike
/// theta n / |theta n| scaled afterwards it has no division, so near-zero rotations
/// are harmless.
Eigen::Vector3d modified_rodrigues(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return 2.0 * q.vec();
}

}  // namespace

Pose solve_tsai_lenz(const std::vector<MotionPair>& pairs) {
  const Eigen::Index k = static_cast<Eigen::Index>(pairs.size());
  Eigen::MatrixXd lhs(3 * k, 3);
  Eigen::VectorXd rhs(3 * k);
  for (Eigen::Index p = 0; p < k; ++p) {
    const MotionPair& pair = pairs[static_cast<size_t>(p)];
    const Eigen::Vector3d P_A = modified_rodrigues(pair.A.linear());
    const Eigen::Vector3d P_B = modified_rodrigues(pair.B.linear());
    // Tsai-Lenz eq. 12: skew(P_A + P_B) P' = P_B - P_A with P' = P_X / sqrt(4 - |P_X|^2).
    lhs.block<3, 3>(3 * p, 0) = so3::hat(P_A + P_B);
    rhs.segment<3>(3 * p) = P_B - P_A;
  }
  const Eigen::Vector3d P_prime = lhs.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(rhs);
  const Eigen::Vector3d P_X = 2.0 * P_prime / std::sqrt(1.0 + P_prime.squaredNorm());
  // P_X = 2 sin(theta/2) n, so P_X / 2 is the quaternion's vector part.
  const Eigen::Vector3d v = 0.5 * P_X;
  const Eigen::Quaterniond q_H_C(std::sqrt(std::max(0.0, 1.0 - v.squaredNorm())), v.x(), v.y(), v.z());
  const Eigen::Matrix3d R_H_C = q_H_C.normalized().toRotationMatrix();
  return se3::from_rt(R_H_C, solve_translation(pairs, R_H_C));
}

}  // namespace camstick::handeye
