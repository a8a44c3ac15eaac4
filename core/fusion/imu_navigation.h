#pragma once
/// Inertial navigation of one rigid body with an error-state Kalman filter: the IMU
/// (frame I) propagates the state, pose measurements of a frame X rigidly attached at
/// T_I_X correct it. This is what a tracker does inside (its optical poses corrected by
/// the IMU between sweeps) and what the "imu-eskf" camera filter does with the
/// controllers' poses.
/// Nominal state: R_W_I, p_W (I's origin, m), v_W (m/s), gyro bias b_g (rad/s),
/// accelerometer bias b_a (m/s^2). Error state (15-D): [dp (W); dv (W); dtheta (body,
/// R_true = R exp(dtheta)); db_g; db_a]. Propagation integrates omega - b_g and
/// f - b_a with gravity (0, 0, -9.81) over each IMU interval (zero-order hold); the
/// error transition is the first-order discretisation of the continuous error dynamics
/// with the IMU densities as process noise (ImuNoise). A pose measurement
/// T_W_X_meas = T_W_X exp(xi), xi ~ N(0, covariance), gives the residual
/// log(T_W_X_pred^-1 T_W_X_meas) with Jacobian Ad(T_I_X^-1) [R^T dp; dtheta].
#include <Eigen/Core>

#include "core/geometry/types.h"
#include "core/stream/imu_sample.h"

namespace camstick::fusion {

/// Continuous-time IMU noise the filter assumes (see sim/imu/imu_model.h for the units).
struct ImuNoise {
  double gyro_noise_density = 0.014 * 3.14159265358979323846 / 180.0;  ///< rad/s/sqrt(Hz)
  double gyro_bias_walk = 1e-4;                                          ///< rad/s^2/sqrt(Hz)
  double accel_noise_density = 1.5e-3;                                   ///< m/s^2/sqrt(Hz)
  double accel_bias_walk = 2e-4;                                         ///< m/s^3/sqrt(Hz)
  double initial_gyro_bias_sigma = 0.2 * 3.14159265358979323846 / 180.0; ///< rad/s
  double initial_accel_bias_sigma = 0.02;                                ///< m/s^2
  double initial_velocity_sigma = 0.1;                                   ///< m/s
};

class ImuNavigation {
 public:
  using Vector15 = Eigen::Matrix<double, 15, 1>;
  using Matrix15 = Eigen::Matrix<double, 15, 15>;
  static constexpr int kP = 0, kV = 3, kTheta = 6, kBg = 9, kBa = 12;

  struct State {
    Eigen::Matrix3d R_W_I = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d b_g = Eigen::Vector3d::Zero();
    Eigen::Vector3d b_a = Eigen::Vector3d::Zero();
  };

  explicit ImuNavigation(const ImuNoise& noise = {}) : noise_(noise) {}

  bool initialized() const { return initialized_; }
  double time_s() const { return t_s_; }
  /// Starts from a pose T_W_I with its body-frame covariance, at rest-velocity unknown.
  void initialize(double t_s, const Pose& T_W_I, const Matrix6d& covariance_I);
  /// Remembers the newest IMU sample (used from its stamp on until the next one).
  void set_imu(const ImuSample& sample) { imu_ = sample; has_imu_ = true; }
  bool has_imu() const { return has_imu_; }
  /// Propagates to t_s >= time_s() with the held IMU sample (a no-op without one or
  /// before initialisation).
  void propagate(double t_s);
  /// The squared Mahalanobis distance (6 dof) of a measurement of T_W_X, X = I * T_I_X,
  /// without using it.
  double mahalanobis2(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X) const;
  /// Corrects the state with a measurement of T_W_X; returns its squared Mahalanobis distance.
  double update(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X);

  Pose T_W_I() const;
  /// Body-frame covariance [rho; phi] of T_W_X = T_W_I T_I_X (m^2, rad^2).
  Matrix6d pose_covariance(const Pose& T_I_X) const;
  /// The state and covariance propagated to t_s on a copy.
  ImuNavigation predicted(double t_s) const {
    ImuNavigation copy = *this;
    copy.propagate(t_s);
    return copy;
  }
  const State& state() const { return x_; }
  const Matrix15& covariance() const { return P_; }

 private:
  /// M H^T and H M for the measurement Jacobian H of X = I T_I_X, Ad = Ad(T_I_X^-1).
  Eigen::Matrix<double, 15, 6> times_jacobian_transpose(const Matrix15& M, const Matrix6d& Ad) const;
  Matrix6d jacobian_times(const Eigen::Matrix<double, 15, 6>& M, const Matrix6d& Ad) const;
  Vector6d residual(const Pose& T_W_X, const Pose& T_I_X) const;

  ImuNoise noise_;
  State x_;
  Matrix15 P_ = Matrix15::Identity();
  double t_s_ = 0.0;
  bool initialized_ = false;
  ImuSample imu_;
  bool has_imu_ = false;
};

}  // namespace camstick::fusion
