#include <Eigen/Eigenvalues>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "core/handeye/solvers.h"

namespace camstick::handeye {

Pose solve_park_martin(const std::vector<MotionPair>& pairs) {
  // R_A R_X = R_X R_B gives log(R_A) = R_X log(R_B): with M = sum(beta alpha^T),
  // M = R_X^T S for S = sum(alpha alpha^T), so (M^T M)^(-1/2) M^T = S^-1 S R_X = R_X.
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (const MotionPair& pair : pairs) {
    M += so3::log(pair.B.linear()) * so3::log(pair.A.linear()).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(M.transpose() * M);
  const Eigen::Matrix3d inverse_sqrt = eigen.eigenvectors() *
                                       eigen.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() *
                                       eigen.eigenvectors().transpose();
  const Eigen::Matrix3d R_H_C = so3::project_to_rotation(inverse_sqrt * M.transpose());
  return se3::from_rt(R_H_C, solve_translation(pairs, R_H_C));
}

}  // namespace camstick::handeye
