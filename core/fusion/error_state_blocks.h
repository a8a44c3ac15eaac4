#pragma once
/// Pieces the error-state filters share (eskf, eskf-gm, the IMU navigation behind
/// imu-eskf and imu-eskf-gm): the map of a body-frame pose error [rho (m); phi (rad)] to
/// their [dp (m, world axes); dtheta (rad, body axes)], and the restart of a 6-D
/// measurement-error state at its source's first sample.
#include <Eigen/Core>

#include "core/geometry/types.h"

namespace camstick::fusion {

/// diag(R_W_B, I): [rho; phi] of body B to [dp; dtheta] (dp = R_W_B rho).
inline Matrix6d body_to_filter_error(const Eigen::Matrix3d& R_W_B) {
  Matrix6d M = Matrix6d::Identity();
  M.topLeftCorner<3, 3>() = R_W_B;
  return M;
}

/// The 6-D state at `offset` of covariance P back to N(0, sigma), uncorrelated with the
/// rest: a source's error that no measurement so far has seen (sigma in m^2, rad^2).
template <class Derived>
void restart_error_block(Eigen::MatrixBase<Derived>& P, int offset, const Matrix6d& sigma) {
  P.template middleRows<6>(offset).setZero();
  P.template middleCols<6>(offset).setZero();
  P.template block<6, 6>(offset, offset) = sigma;
}

}  // namespace camstick::fusion
