#pragma once
/// E8, IMU-aided fusion (issue 10), as a run step and a report step. The run step fuses
/// dataset 1 of two scenarios with and without the controllers' IMUs and scores every
/// tracking stamp against the simulator's truth:
///   - paper_square.yaml with its IMU on each controller (sim/imu defaults: a consumer MEMS
///     part), and the same with ten times less IMU noise (what a better IMU would give);
///   - lighthouse_square.yaml (the physical tracker) with controller 1 covered by the
///     operator's hand for 2 s, so the fusion runs on controller 2 and the IMU alone.
/// Filters: eskf (no IMU), imu-eskf (both controllers' IMUs, as one at their midpoint),
/// and the RTS smoother over each (offline). On the lighthouse tracker, whose poses already
/// hold the controllers' IMUs, imu-eskf and its smoother fuse the tracker's optical fixes
/// (fusion::fusion_input). The report step writes the table, the sentences and the figure.
#include <limits>
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"

namespace camstick::experiments {

/// One filter on one case: errors over the valid tracking stamps after the burn-in
/// (mean and max translation in mm, mean rotation in deg), the mean the filter's covariance
/// predicts (mm), the same inside the occlusion
/// window (NaN without one), the stamps without a valid pose, and the NEES summary
/// (consistency.h: samples 1 s apart after the burn-in, 95 % bounds of the mean).
struct ImuFusionRow {
  std::string case_key;  ///< "consumer_imu", "low_noise_imu", "camera_imu", "lighthouse_occlusion"
  std::string filter;    ///< "eskf", "imu-eskf", "rts-eskf", "rts-imu-eskf"
  bool causal = true;    ///< false for the smoother
  /// What it fused (fusion::FusionInput::source): the controllers' poses, or the tracker's
  /// optical fixes (an IMU-aided filter on the lighthouse tracker).
  std::string poses = "controller poses";
  double translation_mean_mm = 0, translation_max_mm = 0, rotation_mean_deg = 0;
  double occluded_translation_mean_mm = std::numeric_limits<double>::quiet_NaN();
  double occluded_translation_max_mm = std::numeric_limits<double>::quiet_NaN();
  long invalid = 0, stamps = 0;
  /// What the filter's own covariance says its mean translation error is: E|e| of the
  /// position block at valid stamps 0.1 s apart after the burn-in, averaged (mm).
  double predicted_translation_mean_mm = std::numeric_limits<double>::quiet_NaN();
  double nees_mean = 0, nees_lower = 0, nees_upper = 0;
  long nees_samples = 0;
  long imu_not_used = 0;  ///< the case's IMU samples the filter did not use (all, for eskf)
};

/// One scenario case: what it is, the IMU noise densities simulated (and assumed by
/// imu-eskf: gyro deg/s/sqrt(Hz), accelerometer m/s^2/sqrt(Hz)), its duration (s) and
/// the occlusion window (s, NaN without one).
struct ImuFusionCase {
  std::string key, label, scenario_file;
  double duration_s = 0;
  double gyro_noise_deg_s_sqrt_hz = 0, accel_noise_m_s2_sqrt_hz = 0;
  double occlusion_from_s = std::numeric_limits<double>::quiet_NaN();
  double occlusion_to_s = std::numeric_limits<double>::quiet_NaN();
};

struct ImuFusionResult {
  std::vector<ImuFusionCase> cases;
  std::vector<ImuFusionRow> rows;
  double burn_in_s = 0;
  std::vector<std::string> scenario_files;
  std::vector<std::string> figures;  ///< relative to the output directory
};

ImuFusionResult run_imu_fusion(const ReproduceOptions& options);

/// E8's JSON and Markdown from `result` alone.
ExperimentResult report_imu_fusion(const ImuFusionResult& result);

}  // namespace camstick::experiments
