#pragma once
/// The hand-eye calibration refined from a recording's own images (`camstick refine`):
/// wherever the target is detected, X_1 = T_H1_C, X_2 = T_H2_C, the target T_W_B and the
/// camera's time offset d are estimated jointly with the camera's trajectory, by batch
/// least squares (Ceres) over both controllers' poses, the IMUs' gyroscopes when present,
/// and the target observations, with the separate calibration as a prior.
///
/// Trajectory: one camera pose T_W_C,i per image, at its stamp t_i on the tracking clock
/// (an image stamped t_i was exposed at t_i - d). Each controller, interpolated to t_i
/// from its two neighbouring tracking samples, measures T_W_Hk(t_i) = T_W_C,i X_k^-1
/// exp(e_k,i), e_k,i the tracker's body-frame error. The camera at the exposure is pose i
/// moved back by d along the velocity between its neighbouring poses,
/// T_W_C(t_i - d) = T_W_C,i exp(-d xi_i) (first order in d; a hand-held motion within tens
/// of ms is smooth). Why d enters through the poses' velocity and not by interpolating the
/// controllers to t_i - d: a tracker's error is rough at its own rate (a Gauss-Markov
/// error's increments between 4 ms samples are as large as the motion's), so the
/// derivative of an interpolated controller pose in d is mostly noise and the cost in d
/// has a local minimum in every tracking interval; the poses' velocity over two image
/// intervals is smooth.
/// Why poses at the images and not at the 250 Hz tracking stamps: the target is seen at
/// the images only, and the tracker's error is correlated over its correlation time tau
/// (about 1 s for the `vive-real` tracker): for a first-order Gauss-Markov error the
/// information on a constant (the calibration) per second of samples spaced dt is
/// (1 - phi) / ((1 + phi) dt), phi = exp(-dt / tau), which at the paper's 7.7 Hz
/// images (dt = 0.13 s) is 99.9 % of the dense limit 1 / (2 tau): the samples between the
/// images add almost nothing, and the problem has 30 times fewer poses. For a white
/// tracker error (tau = 0) they would add rigidity information on X_1 X_2^-1 that this
/// problem leaves unused.
///
/// Residuals (each whitened by its covariance, so the cost is a chi-square):
/// - tracker: per controller, the error e_k,i as a first-order Gauss-Markov process
///   between consecutive poses: e_k,i - phi e_k,i-1 ~ N(0, (1 - phi^2) Sigma_k) (and
///   e_k,first ~ N(0, Sigma_k)); with tau = 0 each e_k,i is white, its variance scaled by
///   the interpolation ((1 - a)^2 + a^2 for weight a of the later neighbour);
/// - target: T_C_B,i measured = (T_W_C(t_i - d)^-1 T_W_B) exp(n_i), n_i with the observation's
///   covariance (the detector's, vision/target_in_camera_covariance.csv) or the stated
///   vision sigmas;
/// - gyroscope (device 0 in C, 1 and 2 in H1, H2): the rotation integrated between
///   consecutive image stamps against R_W_I,i^T R_W_I,i+1 with R_W_I = R_W_C R_I_C^T
///   (R_Hk_C from X_k), white noise of the stated density, a bias per segment of
///   gyro_bias_segment_s joined by the bias random walk (accelerometers are not used);
/// - prior: X_k against the separate calibration with its covariance (body frame of C);
///   d against its starting value when a prior sigma is given.
///
/// What the data determine (the gauge is the tracker's world W, which the controllers
/// measure: no free frame). X_1 X_2^-1 (6 of X's 12 degrees of freedom) from both
/// controllers at every image, target or not (the stick is rigid). The camera's pose in
/// the stick (the other 6) and T_W_B only from the target views, and X's part only as far
/// as the camera rotates about two non-parallel axes while it sees the target (otherwise
/// the prior keeps it). d only from the camera's motion during the target views: a
/// constant velocity v shifts the camera by v d, which a shift of T_W_B along v would
/// explain as well, so d needs the velocity to change direction (or a rotation) while
/// the target is seen. T_W_B has no prior (the target may have moved since the
/// calibration); d has one only when asked. A direction the data and the prior leave
/// open makes the covariance rank deficient: DegenerateInputError.
///
/// Outliers: a first solve with a robust loss; then every target observation and every
/// controller sample whose whitened squared residual exceeds the chi-square(6) quantile of
/// gate_probability is removed and counted, and the problem is solved again without the
/// loss; the covariance is the Gaussian one at that optimum (marginal_covariance.h: J^T J of
/// the solver's Jacobian, the camera poses and biases marginalised, as ceres::Covariance).
///
/// Memory: the dataset as load_dataset holds it, plus per image a pose block and a few
/// residual blocks with their Jacobians and the sparse normal equations: it grows with the
/// recording's images, at most 40 KB each (bench/refine_bench.cpp: 10 minutes, 4620
/// images, at most 172 MB above the recording's 305 MB). Units: m, rad, s throughout.
#include <map>
#include <string>
#include <vector>

#include "core/geometry/types.h"
#include "core/io/tum.h"
#include "core/stream/imu_sample.h"

namespace camstick::handeye {

/// The tracker's error of a controller pose, T_meas = T_true exp([rho; phi]) in H, per
/// axis, stationary standard deviations (m, rad) and its correlation time (s; 0: white).
struct TrackerErrorModel {
  double translation_sigma_m = 0.001;
  double rotation_sigma_rad = 0.1 * 3.14159265358979323846 / 180.0;
  double correlation_time_s = 0.0;
  /// Multiplies a white error's variance (>= 1; the statistical inefficiency of a
  /// correlated error taken as white, fusion's sample_covariance_scale). 1 for tau > 0.
  double variance_scale = 1.0;
};

/// A gyroscope's noise (the Allan/Kalibr convention of core/fusion/imu_navigation.h).
struct GyroNoise {
  double noise_density_rad_s_sqrt_hz = 0.014 * 3.14159265358979323846 / 180.0;
  double bias_walk_rad_s2_sqrt_hz = 1e-4;
  double initial_bias_sigma_rad_s = 0.2 * 3.14159265358979323846 / 180.0;
};

struct RecordingRefinementOptions {
  TrackerErrorModel tracker;
  GyroNoise gyro;
  bool use_imu = true;               ///< use the gyroscopes given in the observations
  /// The bias is constant over segments this long (s): its random walk within one (sigma_bw
  /// sqrt(L), 1e-4 rad/s for L = 1 s with a consumer part) integrates to less than the white
  /// noise over it (sigma_g sqrt(L), 2.4e-4 rad), so the residuals stay close to white.
  double gyro_bias_segment_s = 1.0;
  /// Consecutive images farther apart than this are not joined by a gyro residual (s).
  double max_imu_interval_s = 1.0;
  /// Noise of a target observation without a covariance of its own, per axis (m, deg).
  double vision_translation_sigma_m = 0.001;
  double vision_rotation_sigma_deg = 0.1;
  /// Largest time between the two tracking samples a controller is interpolated between (s).
  double max_tracking_gap_s = 0.02;
  /// Largest time between an image and a neighbouring image its camera velocity comes from (s).
  double max_motion_interval_s = 0.5;
  bool estimate_time_offset = true;
  /// d stays within d_0 +- this (s), where the motion within d is close to first order.
  double max_time_offset_change_s = 0.05;
  /// Prior standard deviation of d around d_0 (s); 0: none (the motion must determine it).
  double time_offset_prior_sigma_s = 0.0;
  /// Loss of the first solve on each whitened 6-vector: "huber", "cauchy" or "none";
  /// scale sqrt(chi2_6 at 0.99) = 4.2: 99 % of inliers stay in the quadratic region.
  std::string robust_loss = "huber";
  double robust_scale = 4.2;
  /// Probability mass of chi-square(6) an inlier's whitened squared residual lies below;
  /// beyond its quantile (27.9 at 0.9999) the observation is removed and counted.
  double gate_probability = 0.9999;
  int max_iterations = 50;
  /// Throws InputError naming the field ("refine.FIELD") when a value is out of range.
  void validate() const;
};

/// The separate calibration the refinement starts from and is tied to.
struct RefinementPrior {
  Pose T_H1_C = Pose::Identity(), T_H2_C = Pose::Identity();  ///< X_1, X_2 (m)
  /// Their covariances, body-frame [rho; phi] in C (m^2, rad^2); positive definite.
  Matrix6d covariance_H1_C = Matrix6d::Identity(), covariance_H2_C = Matrix6d::Identity();
  double time_offset_s = 0.0;  ///< d_0: the starting value of d (s)
};

/// What the refinement reads; the pointers must outlive the call.
struct RecordingObservations {
  const Trajectory* controller_1 = nullptr;       ///< measured T_W_H1, increasing stamps
  const Trajectory* controller_2 = nullptr;       ///< measured T_W_H2
  const Trajectory* target_in_camera = nullptr;   ///< measured T_C_B at image stamps
  /// One covariance per observation of target_in_camera (body-frame [rho; phi] of T_C_B,
  /// m^2, rad^2), or null for the stated vision sigmas.
  const std::vector<Matrix6d>* target_covariances = nullptr;
  /// Every image's stamp (s, increasing); empty: the observations' stamps.
  std::vector<double> image_stamps_s;
  /// IMU streams by device (0 camera, 1 and 2 the controllers), time order.
  std::map<int, const std::vector<ImuSample>*> imu;
};

/// Rejection reasons (RecordingRefinement::rejected), each counted once per item.
namespace refine_reason {
inline constexpr const char* kTargetNotDetected = "target_not_detected";  ///< an image without T_C_B
inline constexpr const char* kImageNoTracking = "image_no_tracking";  ///< no controller pose at the stamp
inline constexpr const char* kTargetNoTracking = "target_no_tracking";  ///< the same, for a target view
inline constexpr const char* kTargetNonFinite = "target_non_finite";
inline constexpr const char* kTargetGated = "target_gated";
/// "controller_K_no_tracking", "controller_K_tracking_gap", "controller_K_non_finite",
/// "controller_K_gated" (K = 1, 2), "imu_D_outside_exposures" (D = 0, 1, 2: samples not
/// between two consecutive image stamps joined by a gyro residual): made by these.
std::string controller(int k, const char* what);
std::string imu(int device, const char* what);
}  // namespace refine_reason

struct RecordingRefinement {
  Pose T_H1_C = Pose::Identity(), T_H2_C = Pose::Identity(), T_W_B = Pose::Identity();  ///< (m)
  double time_offset_s = 0.0;  ///< d (s)
  /// Covariance of [X_1 (6); X_2 (6); T_W_B (6); d (1)], poses in their body frames
  /// ([rho; phi]: m^2, rad^2, s^2); d's row and column are zero when it is not estimated.
  Eigen::Matrix<double, 19, 19> covariance = Eigen::Matrix<double, 19, 19>::Zero();
  Matrix6d covariance_H1_C() const { return covariance.block<6, 6>(0, 0); }
  Matrix6d covariance_H2_C() const { return covariance.block<6, 6>(6, 6); }
  Matrix6d covariance_W_B() const { return covariance.block<6, 6>(12, 12); }
  double time_offset_variance_s2() const { return covariance(18, 18); }
  bool time_offset_estimated = false;

  std::map<int, Eigen::Vector3d> mean_gyro_bias_rad_s;  ///< per IMU used, over its segments
  long images = 0;            ///< image stamps (and observations' stamps without an image)
  long exposures = 0;         ///< camera poses estimated (one per image with tracking)
  long target_used = 0;       ///< target observations in the final solve
  long controller_used[2] = {0, 0};
  long gyro_intervals = 0;    ///< gyro residuals
  long target_without_motion = 0;  ///< target views with no neighbour for a velocity (d does not enter)
  long imu_samples_used = 0;
  std::map<std::string, long> rejected;  ///< reason -> count (refine_reason)
  double chi2 = 0.0;          ///< of the final solve (whitened, priors included)
  long dof = 0;               ///< residuals minus estimated tangent dimensions
  int iterations = 0;         ///< both solves
  bool converged = false;     ///< the final solve
  /// RMS of the target residuals (m, rad) and of the controllers' errors e_k (m, rad).
  double target_rms_translation_m = 0.0, target_rms_rotation_rad = 0.0;
  double controller_rms_translation_m[2] = {0.0, 0.0}, controller_rms_rotation_rad[2] = {0.0, 0.0};
};

/// Refines from `prior`. InputError for options out of range, a prior covariance that is
/// not positive definite, or observations without a target view inside the tracking;
/// DegenerateInputError when the covariance is rank deficient (the message says which
/// motion is missing).
RecordingRefinement refine_from_recording(const RecordingObservations& observations, const RefinementPrior& prior,
                                          const RecordingRefinementOptions& options);

}  // namespace camstick::handeye
