#pragma once
/// E3, the paper's camera-pose analysis (Sec. 4.2), as a run step and a report step. The
/// run step propagates the camera pose through controller 1 and controller 2 over each
/// square dataset, TF_Cams = T_C1_C2, with the combined, the jointly refined and the true
/// calibration; the report step sets the numbers beside the paper's.
#include <optional>
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"
#include "experiments/handeye_experiment.h"

namespace camstick::experiments {

/// One square dataset of E3: the statistics of T_C1_C2 over its tracking stamps with the
/// combined calibration of the paper_handeye dataset it was calibrated on (translation
/// norm in mm, angle in deg; `max dev` the largest deviation from the mean), its mean
/// with the joint (when there is one) and the true calibration, the RMS with the true
/// calibration and its first-order prediction from the tracker noise.
struct HandEyeE3Row {
  int id = 0;                                    ///< dataset number, from 1
  int calibrated_on_paper_handeye_dataset = 0;  ///< from 1
  long stamps = 0, unmatched = 0;  ///< controller-1 stamps used / without a controller-2 pose
  double cams_mean_mm = 0, cams_max_mm = 0, cams_max_dev_mm = 0, cams_std_mm = 0;
  double cams_mean_deg = 0, cams_max_deg = 0, cams_max_dev_deg = 0, cams_std_deg = 0;
  std::optional<double> cams_joint_mean_mm, cams_joint_mean_deg;
  double cams_truth_mean_mm = 0, cams_truth_mean_deg = 0, cams_truth_rms_mm = 0, cams_truth_rms_deg = 0;
  double predicted_truth_rms_mm = 0, predicted_truth_rms_deg = 0;  ///< 0 without Gaussian tracker noise
};

/// What E3 measured: the square scenario's facts, the hand-eye scenario file, the
/// calibration procedure, the camera's lever below controller 1 (m), one row per square
/// dataset and the figure written (relative to the output directory).
struct HandEyeE3Result {
  ScenarioFacts scenario;
  std::string handeye_scenario_file;
  ProcedureFacts procedure;
  double lever_m = 0.0;  ///< |t_H1_C| of dataset 1
  std::vector<HandEyeE3Row> datasets;
  std::vector<std::string> figures;
};

HandEyeE3Result run_handeye_e3(const ReproduceOptions& options);

/// E3's JSON and Markdown from `result` alone.
ExperimentResult report_handeye_e3(const HandEyeE3Result& result);

}  // namespace camstick::experiments
