#include "core/fusion/imu_navigation.h"

#include <cmath>

#include "core/fusion/symmetrize.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::fusion {

void ImuNavigation::initialize(double t_s, const Pose& T_W_I, const Matrix6d& covariance_I) {
  x_ = State{};
  x_.R_W_I = T_W_I.linear();
  x_.p_W = T_W_I.translation();
  P_.setZero();
  // Body-frame [rho; phi] to the filter's [dp (W); dtheta]: dp = R rho.
  Eigen::Matrix<double, 6, 6> to_filter = Eigen::Matrix<double, 6, 6>::Identity();
  to_filter.topLeftCorner<3, 3>() = x_.R_W_I;
  const Matrix6d c = to_filter * covariance_I * to_filter.transpose();
  P_.block<3, 3>(kP, kP) = c.topLeftCorner<3, 3>();
  P_.block<3, 3>(kP, kTheta) = c.topRightCorner<3, 3>();
  P_.block<3, 3>(kTheta, kP) = c.bottomLeftCorner<3, 3>();
  P_.block<3, 3>(kTheta, kTheta) = c.bottomRightCorner<3, 3>();
  P_.block<3, 3>(kV, kV) = std::pow(noise_.initial_velocity_sigma, 2) * Eigen::Matrix3d::Identity();
  P_.block<3, 3>(kBg, kBg) = std::pow(noise_.initial_gyro_bias_sigma, 2) * Eigen::Matrix3d::Identity();
  P_.block<3, 3>(kBa, kBa) = std::pow(noise_.initial_accel_bias_sigma, 2) * Eigen::Matrix3d::Identity();
  t_s_ = t_s;
  initialized_ = true;
}

void ImuNavigation::propagate(double t_s) {
  if (!initialized_ || !has_imu_ || !(t_s > t_s_)) {
    if (initialized_ && t_s > t_s_) t_s_ = t_s;  // without an IMU sample nothing moves
    return;
  }
  const double dt = t_s - t_s_;
  const Eigen::Vector3d omega = imu_.gyro_rad_s - x_.b_g;
  const Eigen::Vector3d f = imu_.accel_m_s2 - x_.b_a;
  const Eigen::Vector3d g(0.0, 0.0, -kGravity_m_s2);
  const Eigen::Matrix3d R = x_.R_W_I;
  const Eigen::Vector3d a_W = R * f + g;
  x_.p_W += x_.v_W * dt + 0.5 * a_W * dt * dt;
  x_.v_W += a_W * dt;
  x_.R_W_I = so3::project_to_rotation(R * so3::exp(omega * dt));

  // Continuous error dynamics: dp' = dv, dv' = -R hat(f) dtheta - R db_a,
  // dtheta' = -hat(omega) dtheta - db_g; biases random walks. F = I + the blocks below,
  // and P <- F P F^T + Q is formed block by block: F has five non-zero off-diagonal
  // blocks, and the dense 15 x 15 products cost several times more at 1 kHz.
  const Eigen::Matrix3d Rf = R * so3::hat(f);
  const Eigen::Matrix3d F_p_theta = -0.5 * dt * dt * Rf, F_v_theta = -dt * Rf, F_v_ba = -dt * R;
  const Eigen::Matrix3d F_theta_theta = so3::exp(-omega * dt);  // F_p_v = dt I, F_theta_bg = -dt I
  Matrix15 A = P_;  // F P, by row blocks
  A.middleRows<3>(kP) += dt * P_.middleRows<3>(kV) + F_p_theta.lazyProduct(P_.middleRows<3>(kTheta));
  A.middleRows<3>(kV) += F_v_theta.lazyProduct(P_.middleRows<3>(kTheta)) + F_v_ba.lazyProduct(P_.middleRows<3>(kBa));
  A.middleRows<3>(kTheta) = F_theta_theta.lazyProduct(P_.middleRows<3>(kTheta)) - dt * P_.middleRows<3>(kBg);
  P_ = A;  // (F P) F^T, by column blocks
  P_.middleCols<3>(kP) += dt * A.middleCols<3>(kV) + A.middleCols<3>(kTheta).lazyProduct(F_p_theta.transpose());
  P_.middleCols<3>(kV) +=
      A.middleCols<3>(kTheta).lazyProduct(F_v_theta.transpose()) + A.middleCols<3>(kBa).lazyProduct(F_v_ba.transpose());
  P_.middleCols<3>(kTheta) = A.middleCols<3>(kTheta).lazyProduct(F_theta_theta.transpose()) - dt * A.middleCols<3>(kBg);
  // Q: the velocity random walk integrated into position (the exact white-acceleration
  // blocks), the angle random walk and the biases' random walks.
  const double sa2 = std::pow(noise_.accel_noise_density, 2), sg2 = std::pow(noise_.gyro_noise_density, 2);
  P_.block<3, 3>(kP, kP).diagonal().array() += sa2 * dt * dt * dt / 3.0;
  P_.block<3, 3>(kP, kV).diagonal().array() += sa2 * dt * dt / 2.0;
  P_.block<3, 3>(kV, kP).diagonal().array() += sa2 * dt * dt / 2.0;
  P_.block<3, 3>(kV, kV).diagonal().array() += sa2 * dt;
  P_.block<3, 3>(kTheta, kTheta).diagonal().array() += sg2 * dt;
  P_.block<3, 3>(kBg, kBg).diagonal().array() += std::pow(noise_.gyro_bias_walk, 2) * dt;
  P_.block<3, 3>(kBa, kBa).diagonal().array() += std::pow(noise_.accel_bias_walk, 2) * dt;
  symmetrize(P_);
  t_s_ = t_s;
}

Pose ImuNavigation::T_W_I() const { return se3::from_rt(x_.R_W_I, x_.p_W); }

// The measurement of X = I T_I_X has the Jacobian H = Ad(T_I_X^-1) [R^T at the position
// columns; I at the angle columns] (the body-frame error of I is [R^T dp; dtheta]). Six
// of its fifteen columns are non-zero, so the products below take H apart instead of
// multiplying by it: the dense 6 x 15 and 15 x 15 products were most of imu-eskf's time.

Eigen::Matrix<double, 15, 6> ImuNavigation::times_jacobian_transpose(const Matrix15& M, const Matrix6d& Ad) const {
  Eigen::Matrix<double, 15, 6> MS;  // M S^T
  MS.leftCols<3>() = M.middleCols<3>(kP).lazyProduct(x_.R_W_I);
  MS.rightCols<3>() = M.middleCols<3>(kTheta);
  return MS.lazyProduct(Ad.transpose());
}

Matrix6d ImuNavigation::jacobian_times(const Eigen::Matrix<double, 15, 6>& M, const Matrix6d& Ad) const {
  Matrix6d SM;  // S M
  SM.topRows<3>() = x_.R_W_I.transpose().lazyProduct(M.middleRows<3>(kP));
  SM.bottomRows<3>() = M.middleRows<3>(kTheta);
  return Ad.lazyProduct(SM);
}

Vector6d ImuNavigation::residual(const Pose& T_W_X, const Pose& T_I_X) const {
  return se3::log((T_W_I() * T_I_X).inverse() * T_W_X);
}

double ImuNavigation::mahalanobis2(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X) const {
  const Matrix6d S = pose_covariance(T_I_X) + covariance_X;
  const Vector6d r = residual(T_W_X, T_I_X);
  return r.dot(S.ldlt().solve(r));
}

double ImuNavigation::update(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X) {
  const Matrix6d Ad = se3::adjoint(T_I_X.inverse());
  const Eigen::Matrix<double, 15, 6> PHt = times_jacobian_transpose(P_, Ad);
  const Matrix6d S = jacobian_times(PHt, Ad) + covariance_X;
  const Vector6d r = residual(T_W_X, T_I_X);
  const Eigen::LDLT<Matrix6d> ldlt(S);
  const double d2 = r.dot(ldlt.solve(r));
  const Eigen::Matrix<double, 15, 6> K = ldlt.solve(PHt.transpose()).transpose();  // P H^T S^-1
  // Joseph form, (I - K H) P (I - K H)^T + K R K^T, keeps P symmetric positive definite;
  // with A = (I - K H) P = P - K (P H^T)^T it is A - (A H^T - K R) K^T. H is the one of
  // the state before the correction, so P is updated first.
  const Matrix15 A = P_ - K.lazyProduct(PHt.transpose());
  P_ = A - (times_jacobian_transpose(A, Ad) - K.lazyProduct(covariance_X)).lazyProduct(K.transpose());
  const Vector15 dx = K * r;
  x_.p_W += dx.segment<3>(kP);
  x_.v_W += dx.segment<3>(kV);
  x_.R_W_I = so3::project_to_rotation(x_.R_W_I * so3::exp(dx.segment<3>(kTheta)));
  x_.b_g += dx.segment<3>(kBg);
  x_.b_a += dx.segment<3>(kBa);
  symmetrize(P_);
  return d2;
}

Matrix6d ImuNavigation::pose_covariance(const Pose& T_I_X) const {
  const Matrix6d Ad = se3::adjoint(T_I_X.inverse());
  return jacobian_times(times_jacobian_transpose(P_, Ad), Ad);
}

}  // namespace camstick::fusion
