#pragma once
/// The paper's UKF as robot_localization (ROS noetic) ran it, beside paper-ukf
/// (paper_ukf.h): the same 15-D state [p (m), q_xyz (1), v (m/s), angular velocity in W
/// (rad/s), a (m/s^2)], motion model, sigma points, weights and additive process noise
/// diag(process_noise_per_s) * dt, but robot_localization's order of operations when its
/// node feeds it two pose inputs per step:
///   - predict() draws sigma points from (x, P), propagates them, sets x and P from them
///     and then adds the process noise to P; the propagated sigma points are kept.
///   - the first correction after a predict reuses those propagated sigma points, so its
///     predicted measurement covariance Pzz and cross-covariance Pxz leave out the
///     process noise of that step; every later correction draws fresh sigma points from
///     the current (x, P);
///   - every correction updates P -= K Pzz K^T with Pzz the sigma points' measurement
///     covariance alone, leaving out the measurement noise R (the Kalman form is
///     K (Pzz + R) K^T).
///   - the measurement covariance is the controllers' own pose covariance: robot_localization
///     only rotates a pose's covariance into the frame it fuses in, so the lever arm from
///     controller to camera (camera_measurement.h), which turns the controller's rotation
///     noise into camera translation noise, never reaches it. The controller noise of the
///     options (per-axis isotropic, so unchanged by that rotation) stands for it; a
///     measurement's own, lever-arm-propagated covariance is not used.
/// With the paper's settings the first correction thus barely shrinks P, and the second
/// one, seeing the full predicted covariance, takes nearly all of its own measurement:
/// the first controller is all but overwritten (tests/core/fusion/rl_ukf_test.cpp
/// measures the weights). Written from that description of the behaviour, not from
/// robot_localization's source. Like paper-ukf: no outlier gating, for orientations well
/// inside the q_w > 0 hemisphere; a covariance that stops being positive definite leaves
/// the filter uninitialised (counted as a divergence by the driver).
#include <Eigen/Core>
#include <vector>

#include "core/fusion/filter.h"
#include "core/fusion/options.h"
#include "core/fusion/paper_ukf.h"

namespace camstick::fusion {

class RlUkf : public TimedPoseFilter<RlUkf> {
 public:
  static constexpr int kN = PaperUkf::kN;
  using Vector15 = PaperUkf::Vector15;
  using Matrix15 = PaperUkf::Matrix15;
  using SigmaPoints = PaperUkf::SigmaPoints;

  explicit RlUkf(const FusionOptions& options);

  std::string name() const override { return "rl-ukf"; }
  void predict(double t_s) override;
  /// One robot_localization correction with this measurement.
  UpdateOutcome update(const CameraMeasurement& z) override;
  /// One correction with all of `measurements` (same stamp, time_s()) stacked into one
  /// measurement vector: what robot_localization does with a single input that carries
  /// both poses. Each must come from a distinct controller; the filter must be initialised.
  UpdateOutcome update_jointly(const std::vector<CameraMeasurement>& measurements);
  CameraEstimate estimate(double t_s) const override;

  /// True between a predict and the first correction after it: the kept sigma points
  /// (without that step's process noise) are what the next correction uses.
  bool reuses_predicted_sigma_points() const { return sigma_points_from_predict_; }

 private:
  friend class TimedPoseFilter<RlUkf>;  // its state() and covariance() read x_ and P_
  UpdateOutcome correct(const Eigen::VectorXd& z, const Eigen::MatrixXd& R, int rows);

  FusionOptions options_;
  PaperUkf model_;  ///< motion model, measurement vector, sigma points and weights
  bool sigma_points_from_predict_ = false;
  Vector15 x_ = Vector15::Zero();
  Matrix15 P_ = Matrix15::Identity();
  SigmaPoints X_ = SigmaPoints::Zero();
  Matrix6d received_covariance_;  ///< body-frame [rho; phi] covariance every correction uses
};

}  // namespace camstick::fusion
