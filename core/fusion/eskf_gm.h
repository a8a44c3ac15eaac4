#pragma once
/// The error-state filter (eskf.h) for a tracker whose pose error is correlated in time
/// ("eskf-gm"): each controller's error is a first-order Gauss-Markov process with
/// correlation time tau = ControllerNoise::correlation_time_s (s) and the stationary
/// covariance of its samples, and is estimated beside the camera's motion. A filter
/// that takes such an error as white averages successive samples as if independent and
/// reports a covariance far below its error (E9: eskf's NEES on vive-real is in the
/// hundreds); here the averaging is limited to what the correlation allows.
/// State: eskf's 15-D error state [dp; dtheta; dv; domega; da], then e_1 and e_2 (6-D
/// each): the controllers' errors of the camera pose they give, body-frame [rho (m);
/// phi (rad)] as in T_W_C_meas = T_W_C exp(e_i). Between samples e_i' = a e_i + w with
/// a = exp(-dt / tau), Cov(w) = (1 - a^2) Sigma_i, Sigma_i the covariance of controller
/// i's newest sample (CameraMeasurement::covariance); a sample of controller i has the
/// residual [p_meas - p - R rho_i; log(R^T R_meas) - phi_i] and no white part. The error
/// states are first order: their products with the pose error are dropped (both are
/// millimetres and tenths of a degree). Gated as eskf; the estimate is eskf's pose block.
#include <Eigen/Core>
#include <array>

#include "core/fusion/eskf.h"

namespace camstick::fusion {

class EskfGm : public PoseFilter {
 public:
  static constexpr int kN = 27;  ///< error-state size
  static constexpr int kE1 = 15, kE2 = 21;  ///< offsets of e_1 and e_2
  using VectorN = Eigen::Matrix<double, kN, 1>;
  using MatrixN = Eigen::Matrix<double, kN, kN>;

  /// InputError unless options.controller_noise.correlation_time_s > 0.
  explicit EskfGm(const FusionOptions& options);

  std::string name() const override { return "eskf-gm"; }
  bool initialized() const override { return initialized_; }
  double time_s() const override { return t_s_; }
  void predict(double t_s) override;
  UpdateOutcome update(const CameraMeasurement& z) override;
  CameraEstimate estimate(double t_s) const override;
  void reset() override { initialized_ = false; }
  std::unique_ptr<PoseFilter> clone() const override { return std::make_unique<EskfGm>(*this); }
  void assign(const PoseFilter& other) override { *this = static_cast<const EskfGm&>(other); }
  bool gates_measurements() const override { return motion_.gates_measurements(); }

  /// The estimated error of controller `device` (1 or 2), body-frame [rho; phi] of its
  /// camera pose, and the full error covariance.
  Vector6d controller_error(int device) const { return e_.segment<6>(6 * (device - 1)); }
  const MatrixN& covariance() const { return P_; }

 private:
  void initialize(const CameraMeasurement& z);
  /// Starts controller i's error at its stationary covariance, uncorrelated with the rest.
  void seed(int index, const Matrix6d& sigma);

  Eskf motion_;  ///< the motion model (process noise, transition) and gate of eskf
  double tau_s_;
  bool initialized_ = false;
  double t_s_ = 0.0;
  Eskf::State x_;
  Eigen::Matrix<double, 12, 1> e_ = Eigen::Matrix<double, 12, 1>::Zero();
  MatrixN P_ = MatrixN::Identity();
  std::array<bool, 2> seeded_{};
  std::array<Matrix6d, 2> sigma_{Matrix6d::Identity(), Matrix6d::Identity()};  ///< newest Sigma_i
};

}  // namespace camstick::fusion
