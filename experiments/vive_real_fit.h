#pragma once
/// E9, the `vive-real` tracker noise fitted to the paper's real tables (issue 10), as a
/// run step and a report step. The model is sim/noise.h's CorrelatedPoseNoise (a
/// Gauss-Markov body-frame error per controller: translation, tilt and yaw sigmas and a
/// correlation time). The fit chooses its four parameters by least squares (Ceres) so
/// that, on the paper's square (paper_square.yaml's motion, its datasets and seeds), five
/// statistics match the means of the paper's real per-dataset values: E1's distance std
/// and max deviation and angle std (Table 2), E3's camera-to-camera mean translation and
/// rotation with the true hand-eye transforms (Table 4). Residuals are relative. Then the
/// fitted scenario, vive_real_square.yaml, is fused (single controllers, their average,
/// the paper's UKF, eskf, eskf-gm, imu-eskf, imu-eskf-gm and the smoother over eskf and
/// over eskf-gm) and scored against the truth at the image stamps, beside
/// the paper's real Table 5 (against its optical camera pose).
#include <array>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/fusion/chi_square.h"
#include "experiments/common.h"
#include "experiments/experiment.h"
#include "sim/noise.h"

namespace camstick::experiments {

/// The five fitted statistics, each a mean over datasets: distance std and max deviation
/// (mm), angle std (deg), camera-to-camera mean translation (mm) and rotation (deg).
struct ViveRealStatistics {
  std::array<double, 5> values{};
  static constexpr std::array<const char*, 5> kKeys = {"distance_std_mm", "distance_max_dev_mm", "angle_std_deg",
                                                       "cameras_mean_mm", "cameras_mean_deg"};
};

/// One estimator on vive_real_square: mean translation (mm) and rotation (deg) error at
/// the image stamps over all datasets, the images without a valid pose, and the NEES of
/// its covariance against the truth, pooled over the datasets (each decimated as
/// ViveRealFitResult::nees_spacing_s says).
struct ViveRealFusionRow {
  std::string filter;
  double mean_mm = 0, mean_deg = 0;
  long invalid = 0, images = 0;
  std::map<std::string, long> invalid_by_status;  ///< the invalid poses by status (fusion::to_string)
  long nees_samples = 0;
  double nees_mean = std::numeric_limits<double>::quiet_NaN();  ///< NaN without samples
  fusion::MeanBounds nees_bounds;  ///< 95 % bounds of nees_mean for a consistent filter
};

struct ViveRealFitResult {
  std::string square_file, fitted_file;  ///< paper_square.yaml, vive_real_square.yaml
  int datasets = 0;
  sim::CorrelatedPoseNoise start, fitted, in_scenario;  ///< the fit's start, its result, the scenario's values
  ViveRealStatistics target;        ///< the paper's real means
  ViveRealStatistics target_min, target_max;  ///< the paper's real per-dataset range
  ViveRealStatistics at_start, at_fit, at_scenario;
  int iterations = 0;
  bool converged = false;
  std::vector<ViveRealFusionRow> fusion;
  /// The fusion's validity bounds on the pose's standard deviations (m, rad): beyond them
  /// a pose is `uncertain` (docs/valid_pose.md).
  double max_position_sigma_m = 0.0, max_rotation_sigma_rad = 0.0;
  /// paper-ukf's smallest position process noise (m^2/s, Q = diag(...) dt) and the
  /// tracking interval (s): between samples its covariance grows by that product.
  double paper_ukf_position_q_m2_s = 0.0, tracking_interval_s = 0.0;
  /// The NEES samples: after nees_burn_in_s, one every nees_spacing_s (s): five of the
  /// scenario tracker's correlation times (at least 1 s), so that they are independent.
  double nees_burn_in_s = 0.0, nees_spacing_s = 0.0;
  /// The correlation time eskf-gm is given (vive_real_square.yaml's fusion section, s).
  double fusion_correlation_time_s = 0.0;
};

ViveRealFitResult run_vive_real_fit(const ReproduceOptions& options);

/// The five statistics of `noise` on the square datasets of `square` (true hand-eye).
ViveRealStatistics vive_real_statistics(const sim::Scenario& square, const sim::CorrelatedPoseNoise& noise);

/// E9's JSON and Markdown from `result` alone.
ExperimentResult report_vive_real_fit(const ViveRealFitResult& result);

}  // namespace camstick::experiments
