#pragma once
/// Inertial navigation of one rigid body with an error-state Kalman filter: the IMU
/// (frame I) propagates the state, pose measurements of a frame X rigidly attached at
/// T_I_X correct it. This is what a tracker does inside (its optical poses corrected by
/// the IMU between sweeps) and what the IMU camera filters ("imu-eskf", "imu-eskf-gm")
/// do with the controllers' poses.
/// Nominal state: R_W_I, p_W (I's origin, m), v_W (m/s), gyro bias b_g (rad/s),
/// accelerometer bias b_a (m/s^2). Error state (15-D): [dp (W); dv (W); dtheta (body,
/// R_true = R exp(dtheta)); db_g; db_a]. Propagation integrates omega - b_g and
/// f - b_a with gravity (0, 0, -9.81) over each IMU interval (zero-order hold); the
/// error transition is the first-order discretisation of the continuous error dynamics
/// with the IMU densities as process noise (ImuNoise). A pose measurement
/// T_W_X_meas = T_W_X exp(xi), xi ~ N(0, covariance), gives the residual
/// log(T_W_X_pred^-1 T_W_X_meas) with Jacobian Ad(T_I_X^-1) [R^T dp; dtheta].
/// With kErrorStates = K > 0 ("imu-eskf-gm") the error state also holds K 6-D errors e_k
/// of the pose measurements of K sources (a tracker's controllers), each a first-order
/// Gauss-Markov process of correlation time tau (s): a measurement of source k is
/// T_W_X_meas = T_W_X exp(e_k) exp(w), w ~ N(0, covariance_X) white, with the residual
/// log(T_W_X_pred^-1 T_W_X_meas) - e_k and Jacobian [that of the pose; I at e_k] (first
/// order: the products of e_k with the pose error, both millimetres and tenths of a
/// degree, are dropped). Over dt, e_k' = a e_k + q, a = exp(-dt / tau), Cov(q) = (1 - a^2)
/// Sigma_k, Sigma_k (m^2, rad^2) the stationary covariance set_error_sigma gives.
/// ImuNavigation (K = 0) is the plain filter.
/// For the RTS smoother (rts_smoother.h), propagate, update and restart_error can keep a
/// Transition: the error transition over the steps since its mark, composed step by step,
/// and the state just before the first correction since then.
#include <Eigen/Core>
#include <array>

#include "core/geometry/types.h"
#include "core/stream/imu_sample.h"

namespace camstick::fusion {

/// Continuous-time IMU noise the filter assumes (see sim/imu/imu_model.h for the units).
struct ImuNoise {
  double gyro_noise_density = 0.014 * 3.14159265358979323846 / 180.0;     ///< rad/s/sqrt(Hz)
  double gyro_bias_walk = 1e-4;                                           ///< rad/s^2/sqrt(Hz)
  double accel_noise_density = 1.5e-3;                                    ///< m/s^2/sqrt(Hz)
  double accel_bias_walk = 2e-4;                                          ///< m/s^3/sqrt(Hz)
  double initial_gyro_bias_sigma = 0.2 * 3.14159265358979323846 / 180.0;  ///< rad/s
  double initial_accel_bias_sigma = 0.02;                                 ///< m/s^2
  double initial_velocity_sigma = 0.1;                                    ///< m/s
};

template <int kErrorStates>
class BasicImuNavigation {
 public:
  static constexpr int kN = 15 + 6 * kErrorStates;  ///< error-state size
  using VectorN = Eigen::Matrix<double, kN, 1>;
  using MatrixN = Eigen::Matrix<double, kN, kN>;
  using MatrixN6 = Eigen::Matrix<double, kN, 6>;
  static constexpr int kP = 0, kV = 3, kTheta = 6, kBg = 9, kBa = 12;
  static constexpr int kE = 15;        ///< offset of e_0 (e_k at kE + 6 k)
  static constexpr int kNoError = -1;  ///< a measurement with no error state

  struct State {
    Eigen::Matrix3d R_W_I = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d b_g = Eigen::Vector3d::Zero();
    Eigen::Vector3d b_a = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 6 * kErrorStates, 1> e = Eigen::Matrix<double, 6 * kErrorStates, 1>::Zero();  ///< [e_0; ...]
  };

  /// What the smoother needs of the chain between two of its nodes (rts_smoother.h): the
  /// IMU propagation steps since mark() as one error transition Phi (x_err' = Phi x_err +
  /// noise, the product of every step's F), and the prior the first correction since
  /// mark() started from. A restarted error state k (restart_error) enters the chain anew:
  /// its rows of Phi are zero, and restarted[k] says so with the Sigma_k it restarted at.
  struct Transition {
    MatrixN Phi = MatrixN::Identity();
    bool corrected = false;  ///< update() came since mark(); x_prior, P_prior hold its prior
    State x_prior;
    MatrixN P_prior = MatrixN::Zero();
    std::array<bool, kErrorStates> restarted{};
    std::array<Matrix6d, kErrorStates> restart_sigma{};
    void mark() {
      Phi.setIdentity();
      corrected = false;
      restarted = {};
    }
  };

  /// `error_correlation_time_s`: tau of the error states (s, > 0 when there are any).
  explicit BasicImuNavigation(const ImuNoise& noise = {}, double error_correlation_time_s = 0.0)
      : noise_(noise), tau_s_(error_correlation_time_s) {
    sigma_.fill(Matrix6d::Zero());
  }

  bool initialized() const { return initialized_; }
  double time_s() const { return t_s_; }
  /// Starts from a pose T_W_I with its body-frame covariance, at rest-velocity unknown;
  /// error states at zero, uncorrelated with the rest, each at the Sigma_k that
  /// set_error_sigma gave before the call.
  void initialize(double t_s, const Pose& T_W_I, const Matrix6d& covariance_I);
  /// Sigma_k (m^2, rad^2, body frame of X): the stationary covariance of e_k from now on
  /// (std::out_of_range for k outside [0, kErrorStates)).
  void set_error_sigma(int k, const Matrix6d& sigma);
  /// (This and the next: std::out_of_range for k outside [0, kErrorStates).)
  /// e_k back to N(0, sigma), uncorrelated with the rest (before a source's first
  /// measurement, which no state has seen), and sigma its Sigma_k from now on.
  /// `transition`: the smoother's record of the chain (null: none).
  void restart_error(int k, const Matrix6d& sigma, Transition* transition = nullptr);
  /// Right after initialize from a measurement of source k of X = I T_I_X: the start
  /// pose's error is minus that measurement's, so it is correlated with e_k (-Sigma_k
  /// moved to the filter's coordinates).
  void correlate_start_with_error(int k, const Pose& T_I_X);
  /// Remembers the newest IMU sample (used from its stamp on until the next one).
  void set_imu(const ImuSample& sample) {
    imu_ = sample;
    has_imu_ = true;
  }
  bool has_imu() const { return has_imu_; }
  /// Propagates to t_s >= time_s() with the held IMU sample (a no-op without one or
  /// before initialisation); the step's transition is composed into `transition` (when given).
  void propagate(double t_s, Transition* transition = nullptr);
  /// The squared Mahalanobis distance (6 dof) of a measurement of T_W_X, X = I * T_I_X,
  /// of source `error` (its error state; kNoError for none; std::out_of_range for another
  /// index outside [0, kErrorStates)), without using it.
  double mahalanobis2(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X, int error = kNoError) const;
  /// Corrects the state with a measurement of T_W_X; returns its squared Mahalanobis
  /// distance. The first correction since `transition`'s mark keeps its prior there.
  double update(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X, int error = kNoError,
                Transition* transition = nullptr);

  Pose T_W_I() const;
  /// Body-frame covariance [rho; phi] of T_W_X = T_W_I T_I_X (m^2, rad^2).
  Matrix6d pose_covariance(const Pose& T_I_X) const;
  /// The state and covariance propagated to t_s on a copy.
  BasicImuNavigation predicted(double t_s) const {
    BasicImuNavigation copy = *this;
    copy.propagate(t_s);
    return copy;
  }
  const State& state() const { return x_; }
  const MatrixN& covariance() const { return P_; }
  /// Sets the state and its covariance at t_s (a smoothed one, to read its pose from);
  /// the held IMU sample and the noise stay.
  void restore(double t_s, const State& x, const MatrixN& P);
  /// The true state x [+] dx for an error dx in the order above (dtheta in the body frame).
  static State boxplus(const State& x, const VectorN& dx);
  /// The error dx with b [+] dx = a.
  static VectorN boxminus(const State& a, const State& b);

 private:
  /// M H^T and H M for the measurement Jacobian H of X = I T_I_X, Ad = Ad(T_I_X^-1), of
  /// source `error`.
  /// F M for the transition F of one propagation step (its non-zero blocks, dt and the
  /// errors' decay a): the row operations F applies.
  static MatrixN transition_times(const MatrixN& M, double dt, const Eigen::Matrix3d& F_p_theta,
                                  const Eigen::Matrix3d& F_v_theta, const Eigen::Matrix3d& F_v_ba,
                                  const Eigen::Matrix3d& F_theta_theta, double a);
  MatrixN6 times_jacobian_transpose(const MatrixN& M, const Matrix6d& Ad, int error) const;
  Matrix6d jacobian_times(const MatrixN6& M, const Matrix6d& Ad, int error) const;
  Vector6d residual(const Pose& T_W_X, const Pose& T_I_X, int error) const;
  /// std::out_of_range unless k is in [0, kErrorStates).
  static void check_source(int k);

  ImuNoise noise_;
  double tau_s_;
  std::array<Matrix6d, kErrorStates> sigma_{};
  State x_;
  MatrixN P_ = MatrixN::Identity();
  double t_s_ = 0.0;
  bool initialized_ = false;
  ImuSample imu_;
  bool has_imu_ = false;
};

/// The plain inertial navigation (no measurement error states).
using ImuNavigation = BasicImuNavigation<0>;
/// With the errors of a tracker's two controllers as states (imu-eskf-gm).
using ImuNavigationGm = BasicImuNavigation<2>;

}  // namespace camstick::fusion
