#pragma once
/// E2R, the hand-eye experiment in rendered mode, as a run step and a report step. The
/// run step simulates the paper_handeye datasets again from paper_handeye_rendered.yaml,
/// renders their images in air, detects the target in them and computes E2's table and
/// E5's chain on the detected T_C_B, beside E2's oracle mode; the report step sets the
/// two modes side by side and explains the difference.
#include <map>
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"
#include "experiments/handeye_experiment.h"

namespace camstick::experiments {

/// E5's chain on one dataset with the next dataset's combined calibration: T_W_B against
/// the truth, the optical camera pose against the tracked one through each controller and
/// against the truth (mean translation norm m, mean angle rad), over `samples` samples.
struct ChainErrors {
  double target_m = 0, target_rad = 0;
  double optical_vs_m[2] = {0, 0}, optical_vs_rad[2] = {0, 0};
  double optical_truth_m = 0, optical_truth_rad = 0;
  long samples = 0;
};

/// One dataset of E2R: the detection (images, those with a pose, the others by reason,
/// the T_C_B error mean and max in mm and deg, the median corner RMS in px), E2's table in
/// both modes (HandEyeTable, m and rad; numbers only) and E5's chain in both modes.
struct RenderedHandEyeRow {
  int id = 0;             ///< from 1
  int calibrated_on = 0;  ///< the dataset whose calibration the chain uses
  long images = 0, detected = 0;
  std::map<std::string, long> skipped;
  double target_in_camera_error_mean_mm = 0, target_in_camera_error_max_mm = 0;
  double target_in_camera_error_mean_deg = 0, target_in_camera_error_max_deg = 0;
  double corner_error_rms_median_px = 0;
  HandEyeTable oracle, rendered;
  ChainErrors chain_oracle, chain_rendered;
};

/// What E2R measured: the facts of the rendered scenario, the oracle scenario's name and
/// file, the renderer's supersampling (samples per pixel side) and sensor noise (fraction
/// of full scale), the calibration procedure, the oracle's T_C_B noise per axis (m, rad),
/// one row per dataset and the detection error over all images (mean and max, mm and deg).
struct RenderedHandEyeResult {
  ScenarioFacts scenario;
  std::string oracle_name, oracle_file;
  int supersampling = 0;
  double sensor_noise_sigma = 0;
  ProcedureFacts procedure;
  double oracle_vision_sigma_m = 0, oracle_vision_sigma_rad = 0;
  std::vector<RenderedHandEyeRow> datasets;
  double detection_translation_mean_mm = 0, detection_translation_max_mm = 0;
  double detection_rotation_mean_deg = 0, detection_rotation_max_deg = 0;
};

RenderedHandEyeResult run_vision_handeye_rendered(const ReproduceOptions& options);

/// E2R's JSON and Markdown from `result` alone.
ExperimentResult report_vision_handeye_rendered(const RenderedHandEyeResult& result);

}  // namespace camstick::experiments
