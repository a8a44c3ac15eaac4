#include <Eigen/Dense>

#include "core/handeye/solvers.h"

namespace camstick::handeye {

Eigen::Vector3d solve_translation(const std::vector<MotionPair>& pairs, const Eigen::Matrix3d& R_H_C) {
  // From A X = X B: R_A t_X + t_A = R_X t_B + t_X.
  const Eigen::Index k = static_cast<Eigen::Index>(pairs.size());
  Eigen::MatrixXd lhs(3 * k, 3);
  Eigen::VectorXd rhs(3 * k);
  for (Eigen::Index p = 0; p < k; ++p) {
    const MotionPair& pair = pairs[static_cast<size_t>(p)];
    lhs.block<3, 3>(3 * p, 0) = pair.A.linear() - Eigen::Matrix3d::Identity();
    rhs.segment<3>(3 * p) = R_H_C * pair.B.translation() - pair.A.translation();
  }
  return lhs.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(rhs);
}

}  // namespace camstick::handeye
