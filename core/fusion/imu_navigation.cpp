#include "core/fusion/imu_navigation.h"

#include <cmath>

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
  // dtheta' = -hat(omega) dtheta - db_g; biases random walks.
  Matrix15 F = Matrix15::Identity();
  F.block<3, 3>(kP, kV) = Eigen::Matrix3d::Identity() * dt;
  F.block<3, 3>(kP, kTheta) = -0.5 * R * so3::hat(f) * dt * dt;
  F.block<3, 3>(kV, kTheta) = -R * so3::hat(f) * dt;
  F.block<3, 3>(kV, kBa) = -R * dt;
  F.block<3, 3>(kTheta, kTheta) = so3::exp(-omega * dt);
  F.block<3, 3>(kTheta, kBg) = -Eigen::Matrix3d::Identity() * dt;
  Matrix15 Q = Matrix15::Zero();
  const double sa2 = std::pow(noise_.accel_noise_density, 2), sg2 = std::pow(noise_.gyro_noise_density, 2);
  // Velocity random walk integrated into position (the exact white-acceleration blocks).
  Q.block<3, 3>(kP, kP) = sa2 * dt * dt * dt / 3.0 * Eigen::Matrix3d::Identity();
  Q.block<3, 3>(kP, kV) = sa2 * dt * dt / 2.0 * Eigen::Matrix3d::Identity();
  Q.block<3, 3>(kV, kP) = Q.block<3, 3>(kP, kV);
  Q.block<3, 3>(kV, kV) = sa2 * dt * Eigen::Matrix3d::Identity();
  Q.block<3, 3>(kTheta, kTheta) = sg2 * dt * Eigen::Matrix3d::Identity();
  Q.block<3, 3>(kBg, kBg) = std::pow(noise_.gyro_bias_walk, 2) * dt * Eigen::Matrix3d::Identity();
  Q.block<3, 3>(kBa, kBa) = std::pow(noise_.accel_bias_walk, 2) * dt * Eigen::Matrix3d::Identity();
  P_ = F * P_ * F.transpose() + Q;
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  t_s_ = t_s;
}

Pose ImuNavigation::T_W_I() const { return se3::from_rt(x_.R_W_I, x_.p_W); }

Eigen::Matrix<double, 6, 15> ImuNavigation::measurement_jacobian(const Pose& T_I_X) const {
  // Body-frame error of I is [R^T dp; dtheta]; that of X is Ad(T_I_X^-1) of it.
  Eigen::Matrix<double, 6, 15> S = Eigen::Matrix<double, 6, 15>::Zero();
  S.block<3, 3>(0, kP) = x_.R_W_I.transpose();
  S.block<3, 3>(3, kTheta) = Eigen::Matrix3d::Identity();
  return se3::adjoint(T_I_X.inverse()) * S;
}

Vector6d ImuNavigation::residual(const Pose& T_W_X, const Pose& T_I_X) const {
  return se3::log((T_W_I() * T_I_X).inverse() * T_W_X);
}

double ImuNavigation::mahalanobis2(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X) const {
  const Eigen::Matrix<double, 6, 15> H = measurement_jacobian(T_I_X);
  const Matrix6d S = H * P_ * H.transpose() + covariance_X;
  const Vector6d r = residual(T_W_X, T_I_X);
  return r.dot(S.ldlt().solve(r));
}

double ImuNavigation::update(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X) {
  const Eigen::Matrix<double, 6, 15> H = measurement_jacobian(T_I_X);
  const Matrix6d S = H * P_ * H.transpose() + covariance_X;
  const Vector6d r = residual(T_W_X, T_I_X);
  const Eigen::LDLT<Matrix6d> ldlt(S);
  const double d2 = r.dot(ldlt.solve(r));
  const Eigen::Matrix<double, 15, 6> K = (ldlt.solve(H * P_)).transpose();
  const Vector15 dx = K * r;
  x_.p_W += dx.segment<3>(kP);
  x_.v_W += dx.segment<3>(kV);
  x_.R_W_I = so3::project_to_rotation(x_.R_W_I * so3::exp(dx.segment<3>(kTheta)));
  x_.b_g += dx.segment<3>(kBg);
  x_.b_a += dx.segment<3>(kBa);
  // Joseph form keeps P symmetric positive definite.
  const Matrix15 I_KH = Matrix15::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * covariance_X * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  return d2;
}

Matrix6d ImuNavigation::pose_covariance(const Pose& T_I_X) const {
  const Eigen::Matrix<double, 6, 15> H = measurement_jacobian(T_I_X);
  return H * P_ * H.transpose();
}

}  // namespace camstick::fusion
