#pragma once
/// Options of the fusion core (core/fusion): the noise assumed for controller samples
/// that carry no covariance, the fault handling (timeout, re-initialisation), and the
/// parameters of each filter. Every field has a default and validate() names the field
/// that breaks its rule. A scenario's `fusion:` section sets them (fusion_yaml.h).
/// Units: SI (m, rad, s) inside; the YAML keys carry their unit in the name.
#include <array>
#include <string>

#include "core/fusion/imu_navigation.h"

namespace camstick::fusion {

/// Per-axis standard deviations of a controller pose sample as a body-frame
/// perturbation T_meas = T_true * exp([rho; phi]) (the tracker model of sim/noise.h).
struct ControllerNoise {
  double translation_sigma_m = 0.001;                                ///< per axis (m)
  double rotation_sigma_rad = 0.1 * 3.14159265358979323846 / 180.0;  ///< per axis (rad)
  /// Multiplies the covariance a sample carries itself (dimensionless, >= 1). A tracker's
  /// poses at its output rate are its own filter's state, correlated from sample to
  /// sample; a filter that takes each as independent counts one error many times. The
  /// scale is the number of samples per independent one (the statistical inefficiency
  /// 1 + 2 sum_k rho_k of the tracker's error, rho_k its autocorrelation at lag k).
  double sample_covariance_scale = 1.0;
  /// Correlation time of the tracker's pose error (s): 0 for white noise, which every
  /// filter but eskf-gm and imu-eskf-gm assumes; those two (eskf_gm.h, imu_eskf.h) need
  /// it > 0 and take the sigmas above as the stationary ones of a Gauss-Markov error plus
  /// a white part.
  double correlation_time_s = 0.0;
  /// For eskf-gm and imu-eskf-gm: the fraction of the sample covariance that is white (dimensionless,
  /// [0, 1)); the rest is the Gauss-Markov error's. A real tracker has both (the drop of
  /// its error's autocorrelation from lag 0 to lag 1 is this fraction); without a white
  /// part a correlation time set too long makes the filter refuse most samples.
  double white_fraction = 0.0;
};

/// Standard deviations of the motion states at initialisation (the pose comes from the
/// first measurement with its own covariance; the motion starts at zero).
struct InitialSigma {
  double velocity_m_s = 0.5;            ///< linear velocity (m/s), per axis
  double angular_velocity_rad_s = 0.5;  ///< angular velocity (rad/s), per axis
  double acceleration_m_s2 = 1.0;       ///< linear acceleration (m/s^2), per axis
};

/// The paper's 15-D UKF (paper_ukf.h): scaled unscented transform parameters of Wan and
/// van der Merwe (lambda = alpha^2 (n + kappa) - n) and an additive process noise whose
/// per-step covariance is diag(process_noise_per_s) * dt, in the state's units:
/// [p (m^2), q_x q_y q_z (1), v (m^2/s^2), angular velocity (rad^2/s^2), a (m^2/s^4)],
/// per second of prediction.
struct PaperUkfOptions {
  double alpha = 1e-3;
  double beta = 2.0;
  double kappa = 0.0;
  std::array<double, 15> process_noise_per_s = {0.05, 0.05, 0.06, 0.0075, 0.0075, 0.015, 0.025, 0.025,
                                                0.04, 0.01, 0.01, 0.02,   0.01,   0.01,  0.015};
};

/// The error-state Kalman filter on SO(3) (eskf.h): constant acceleration driven by
/// white jerk, constant angular velocity driven by white angular acceleration, and
/// chi-square gating of each camera-pose measurement (6 degrees of freedom).
struct EskfOptions {
  double jerk_psd_m2_s5 = 1e-4;                    ///< white-jerk power spectral density (m^2/s^5)
  double angular_acceleration_psd_rad2_s3 = 1e-4;  ///< (rad^2/s^3)
  /// Probability mass of chi-square(6) kept by the gate: a measurement whose squared
  /// Mahalanobis innovation exceeds its quantile is rejected as an outlier. 1 disables.
  double gate_probability = 0.9999;
};

struct FusionOptions {
  ControllerNoise controller_noise;
  /// IMU noise the IMU filters (imu-eskf, imu-eskf-gm) assume (imu_navigation.h).
  ImuNoise imu;
  InitialSigma initial_sigma;
  /// An estimate more than this after the last accepted measurement is flagged invalid
  /// (s); the filter keeps predicting, the output says it is no longer trustworthy.
  double timeout_s = 0.1;
  /// When every measurement for this long (s) was gated as an outlier, the filter is
  /// re-initialised from the next one: its state, not all the measurements, is wrong
  /// (e.g. the tracking system re-localised both controllers).
  double reinitialize_after_s = 0.25;
  /// The per-sample average baseline averages the latest sample of each controller when
  /// their stamps differ by at most this (s); otherwise it uses the newest alone.
  double average_max_skew_s = 0.002;
  /// Number of past filter states kept so that estimates can be asked for times before
  /// the newest sample (live use: an image arriving late); one per distinct stamp (both
  /// controllers' samples of a stamp share it), so 250 keep 1 s at 250 Hz. 0 keeps none.
  long history_size = 0;
  /// The smoother (rts_smoother.h) holds the nodes of one segment of this many distinct
  /// stamps at a time, with a checkpoint of the forward pass at the start of each segment:
  /// for N stamps, the memory of about K + N / K nodes (K this value) instead of N, for a
  /// second run of the forward pass over all segments but the last. 0: the square root of
  /// N, rounded up. N or more keeps every node: one segment, the forward pass run once.
  long smoother_segment_stamps = 0;
  /// A pose is valid only while its covariance is finite and its largest per-axis
  /// standard deviation is at most these bounds (m, rad); beyond them the estimate says
  /// "uncertain" (10x the tracker's 1 mm / 0.1 deg: a filter that has coasted that far
  /// no longer knows where the camera is).
  double max_position_sigma_m = 0.01;
  double max_rotation_sigma_rad = 1.0 * 3.14159265358979323846 / 180.0;
  /// Initialising, and resuming after a timeout, from one controller needs the other
  /// one's camera pose within this many seconds of it, agreeing within the gate (s).
  double agreement_window_s = 0.005;
  /// True for a stream of one device only (a controller smoothed on its own, as the time
  /// offset estimator does): no other controller exists to confirm a start, so none is asked.
  bool single_device = false;
  /// The fastest a hand-held stick moves, per axis (m/s, rad/s). Every controller sample
  /// must lie within this motion (as one standard deviation) of the same controller's
  /// previous sample (else "discontinuous"); the driver's gate for filters without their
  /// own (filter_registry.h gates_itself) also allows it since the last accepted measurement.
  double max_speed_m_s = 1.5;
  double max_angular_speed_rad_s = 2.0 * 3.14159265358979323846;
  PaperUkfOptions paper_ukf;
  EskfOptions eskf;

  /// Throws InputError "fusion option 'FIELD' is VALUE (expected RULE)".
  void validate() const;
};

/// For a filter that models the tracker's error as a Gauss-Markov process (eskf-gm,
/// imu-eskf-gm): InputError naming `filter` unless controller_noise.correlation_time_s
/// > 0 (the message names `white_filter`, the same filter for a white error), and for a
/// sample_covariance_scale other than 1 (a stand-in for that correlation, which would
/// count it twice).
void require_correlated_error_model(const FusionOptions& options, const std::string& filter,
                                    const std::string& white_filter);

}  // namespace camstick::fusion
