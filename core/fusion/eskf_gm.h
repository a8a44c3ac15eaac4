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
/// phi (rad)] as in T_W_C_meas = T_W_C exp(e_i) exp(w). A sample's covariance C
/// (CameraMeasurement::covariance) is split into the white part W = f C of w and the
/// stationary Sigma = (1 - f) C of e_i, f = ControllerNoise::white_fraction. Between
/// samples e_i' = a e_i + q with a = exp(-dt / tau), Cov(q) = (1 - a^2) Sigma_i, Sigma_i
/// from controller i's newest sample (until its first, from the sample the filter started
/// from; at that first sample e_i restarts from N(0, Sigma_i)); a sample of controller i
/// has the residual [p_meas - p - R rho_i; log(R^T R_meas) - phi_i]. The error states
/// are first order: their products with the pose error are dropped (both are millimetres
/// and tenths of a degree). Gated as eskf; the estimate is eskf's pose block. The pieces
/// of the model are public for the RTS smoother (rts_smoother.h, `--smooth --filter
/// eskf-gm`), as eskf's are.
#include <Eigen/Core>
#include <array>

#include "core/fusion/eskf.h"

namespace camstick::fusion {

class EskfGm : public TimedPoseFilter<EskfGm> {
 public:
  static constexpr int kN = 27;             ///< error-state size
  static constexpr int kE1 = 15, kE2 = 21;  ///< offsets of e_1 and e_2
  using VectorN = Eigen::Matrix<double, kN, 1>;
  using MatrixN = Eigen::Matrix<double, kN, kN>;

  struct State {
    Eskf::State motion;                                                     ///< eskf's nominal state
    Eigen::Matrix<double, 12, 1> e = Eigen::Matrix<double, 12, 1>::Zero();  ///< [e_1; e_2]
    /// Sigma_1, Sigma_2 (m^2, rad^2): the process noise of the errors after this state.
    std::array<Matrix6d, 2> sigma{Matrix6d::Identity(), Matrix6d::Identity()};
  };

  /// InputError unless options.controller_noise.correlation_time_s > 0, and for a
  /// sample_covariance_scale other than 1 (a stand-in for the correlation modelled here).
  explicit EskfGm(const FusionOptions& options);

  std::string name() const override { return "eskf-gm"; }
  void predict(double t_s) override;
  UpdateOutcome update(const CameraMeasurement& z) override;
  CameraEstimate estimate(double t_s) const override;

  /// The estimated error of controller `device` (1 or 2), body-frame [rho; phi] of its
  /// camera pose.
  Vector6d controller_error(int device) const { return x_.e.segment<6>(6 * (device - 1)); }

  /// The pieces of the model over dt (s), for the smoother and the tests: the nominal
  /// state's propagation, F P F^T (with `FP`, also F P), the process noise after `x`.
  State propagate(const State& x, double dt) const;
  MatrixN propagate_covariance(const State& x, const MatrixN& P, double dt, MatrixN* FP = nullptr) const;
  MatrixN process_noise(const State& x, double dt) const;
  static State boxplus(const State& x, const VectorN& dx);  ///< keeps x.sigma
  static VectorN boxminus(const State& a, const State& b);  ///< a [-] b, so b [+] (a [-] b) = a
  static CameraEstimate to_estimate(double t_s, const State& x, const MatrixN& P);

 private:
  friend class TimedPoseFilter<EskfGm>;  // its state() and covariance() read x_ and P_
  void initialize(const CameraMeasurement& z);

  Eskf motion_;  ///< the motion model (process noise, transition) and gate of eskf
  double tau_s_;
  double white_fraction_;  ///< of a sample's covariance: W = f covariance, Sigma = (1 - f) covariance
  State x_;
  MatrixN P_ = MatrixN::Identity();
  std::array<bool, 2> seen_{};  ///< a sample of controller 1, 2 since the start
};

}  // namespace camstick::fusion
