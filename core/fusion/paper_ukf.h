#pragma once
/// The paper's filter as written (Winkel et al. 2023, Sec. 3.5): an unscented Kalman
/// filter (Julier and Uhlmann 1997; scaled sigma points and weights of Wan and van der
/// Merwe 2000) over the 15-D state
///   x = [p_x p_y p_z, q_x q_y q_z, v_x v_y v_z, av_x av_y av_z, a_x a_y a_z]
/// of the camera in the world: position (m), the imaginary part of the unit quaternion
/// q_W_C (its real part q_w = sqrt(1 - |q_xyz|^2) >= 0 is recovered after every step),
/// velocity (m/s), angular velocity in W (rad/s) and linear acceleration (m/s^2).
/// Motion model (Newton): p += v dt + a dt^2 / 2, v += a dt, q = exp(av dt) * q, av and
/// a constant; additive process noise diag(process_noise_per_s) * dt. Each camera-pose
/// measurement observes z = [p; q_xyz] (the measured quaternion taken with q_w >= 0);
/// its covariance is the body-frame one mapped to these coordinates. 2n + 1 = 31 sigma
/// points carry every prediction; the update's unscented transform of this linear
/// measurement is exact and equals the Kalman update, which is computed in closed form.
/// No outlier gating (the paper has none). The vector-part parametrisation is singular at q_w = 0 (rotations of 180
/// deg from W): this filter is for orientations well inside that hemisphere, as in the
/// paper's experiments. When its covariance stops being positive definite (it diverged,
/// typically there) predict() leaves it uninitialised, so that the next measurement
/// starts it again; the driver counts that as a divergence.
#include <Eigen/Core>

#include "core/fusion/filter.h"
#include "core/fusion/options.h"

namespace camstick::fusion {

class PaperUkf : public TimedPoseFilter<PaperUkf> {
 public:
  static constexpr int kN = 15;
  static constexpr int kSigma = 2 * kN + 1;
  using Vector15 = Eigen::Matrix<double, kN, 1>;
  using Matrix15 = Eigen::Matrix<double, kN, kN>;
  using SigmaPoints = Eigen::Matrix<double, kN, kSigma>;

  explicit PaperUkf(const FusionOptions& options);

  std::string name() const override { return "paper-ukf"; }
  void predict(double t_s) override;
  UpdateOutcome update(const CameraMeasurement& z) override;
  CameraEstimate estimate(double t_s) const override;

  /// Weights of the mean and of the covariance, sigma point 0 first.
  const Eigen::Matrix<double, kSigma, 1>& mean_weights() const { return wm_; }
  const Eigen::Matrix<double, kSigma, 1>& covariance_weights() const { return wc_; }
  /// Sigma points of (x, P): x, x + columns of sqrt((n + lambda) P), x - columns
  /// (std::invalid_argument when P is not positive definite).
  SigmaPoints sigma_points(const Vector15& x, const Matrix15& P) const;
  /// The motion model on one state vector.
  static Vector15 motion(const Vector15& x, double dt);
  /// [p; q_xyz] of a camera pose with q_w >= 0, and the Jacobian of that vector with
  /// respect to a body-frame perturbation [rho; phi] of the pose.
  static Vector6d measurement_vector(const Pose& T_W_C, Matrix6d* J_z_xi = nullptr);
  /// The state of a first measurement zv with covariance Rz (of zv): pose from it, motion
  /// zero with the initial standard deviations of `sigma` (robot_localization's start).
  static void initial_state(const Vector6d& zv, const Matrix6d& Rz, const InitialSigma& sigma, Vector15& x,
                            Matrix15& P);

 private:
  friend class TimedPoseFilter<PaperUkf>;  // its state() and covariance() read x_ and P_
  bool draw_sigma_points(const Vector15& x, const Matrix15& P, SigmaPoints& X) const;

  FusionOptions options_;
  Eigen::Matrix<double, kSigma, 1> wm_, wc_;
  double spread_ = 1.0;  ///< n + lambda
  Vector15 x_ = Vector15::Zero();
  Matrix15 P_ = Matrix15::Identity();
};

}  // namespace camstick::fusion
