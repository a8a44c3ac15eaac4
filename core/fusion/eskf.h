#pragma once
/// Error-state Kalman filter of the camera pose with the orientation on SO(3) ("eskf"),
/// the better causal filter beside the paper's UKF. Nominal state: R_W_C, p_W (camera
/// origin in W, m), v_W (m/s), omega_C (body angular velocity, rad/s), a_W (m/s^2).
/// Error state (15-D, the paper's order): [dp (W, m); dtheta (body, rad), R_true =
/// R exp(dtheta); dv; domega; da]. Motion: constant acceleration driven by white jerk,
/// constant angular velocity driven by white angular acceleration (EskfOptions), with the
/// exact discrete transition and process noise of those models. Each camera-pose
/// measurement T_W_C_meas = T_W_C exp(xi), xi ~ N(0, covariance), gives the residual
/// [p_meas - p; log(R^T R_meas)] with Jacobian [I, Jl^-1(r_theta)] and is gated when its
/// squared Mahalanobis distance exceeds the chi-square(6) quantile of gate_probability.
/// Fixed-size Eigen throughout: no allocation per step.
#include <Eigen/Core>

#include "core/fusion/filter.h"
#include "core/fusion/options.h"

namespace camstick::fusion {

class Eskf : public TimedPoseFilter<Eskf> {
 public:
  using Vector15 = Eigen::Matrix<double, 15, 1>;
  using Matrix15 = Eigen::Matrix<double, 15, 15>;
  /// Offsets of the error-state blocks.
  static constexpr int kP = 0, kTheta = 3, kV = 6, kOmega = 9, kA = 12;

  struct State {
    Eigen::Matrix3d R_W_C = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d omega_C = Eigen::Vector3d::Zero();
    Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  };

  explicit Eskf(const FusionOptions& options);

  std::string name() const override { return "eskf"; }
  void predict(double t_s) override;
  UpdateOutcome update(const CameraMeasurement& z) override;
  CameraEstimate estimate(double t_s) const override;

  const FusionOptions& options() const { return options_; }
  /// Squared Mahalanobis distance above which a measurement is gated (+inf when off).
  double gate_threshold() const { return gate_threshold_; }

  /// The pieces of the model, for the smoother and the tests.
  static State propagate(const State& x, double dt);
  static Matrix15 transition(const State& x, double dt);  ///< d(error after)/d(error before)
  /// F P F^T for F = transition(x, dt) over dt (s), exploiting F's sparsity; with `FP`,
  /// also F P (what the smoother's gain needs).
  static Matrix15 propagate_covariance(const State& x, const Matrix15& P, double dt, Matrix15* FP = nullptr);
  Matrix15 process_noise(double dt) const;
  static State boxplus(const State& x, const Vector15& dx);
  static Vector15 boxminus(const State& a, const State& b);  ///< a [-] b, so b [+] (a [-] b) = a
  /// The camera pose and its body-frame covariance of a state and error covariance.
  static CameraEstimate to_estimate(double t_s, const State& x, const Matrix15& P);
  /// The start from a first measurement: the pose at it with its covariance (in error-
  /// state coordinates), the motion at zero with the initial sigmas (eskf_gm.h starts so too).
  static void start_from(const CameraMeasurement& z, const InitialSigma& initial, State& x, Matrix15& P);
  /// Overwrites time, state and covariance (the smoother's output).
  void set(double t_s, const State& x, const Matrix15& P);

 private:
  friend class TimedPoseFilter<Eskf>;  // its state() and covariance() read x_ and P_
  void initialize(const CameraMeasurement& z);

  FusionOptions options_;
  double gate_threshold_;
  State x_;
  Matrix15 P_ = Matrix15::Identity();
};

}  // namespace camstick::fusion
