#pragma once
/// E5, the target in the world through the chain of transforms and the optical camera
/// pose against the tracked one (the paper's Sec. 4.3, first part), as a run step and a
/// report step. The run step estimates T_W_B on each paper_handeye dataset with the
/// calibration of the next one and compares the optical, the tracked and the true camera
/// poses; the report step sets the numbers beside the paper's real table.
#include <map>
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"
#include "experiments/handeye_experiment.h"

namespace camstick::experiments {

/// One paper_handeye dataset of E5: the chain's T_W_B against the truth, the mean
/// optical-vs-tracked camera pose error through each controller with its RMS and the
/// first-order RMS prediction of the noise model, and the optical and tracked camera
/// poses against the truth. Translation errors in mm, rotation errors in deg.
struct HandEyeE5Row {
  int id = 0;                     ///< dataset number, from 1
  int calibrated_on_dataset = 0;  ///< the dataset whose combined calibration is used
  long samples = 0;               ///< usable samples (images)
  std::map<std::string, long> rejected;  ///< images rejected, by reason
  double target_chain_mm = 0, target_chain_deg = 0;
  double optical_vs_camera1_mm = 0, optical_vs_camera1_deg = 0, optical_vs_camera2_mm = 0, optical_vs_camera2_deg = 0;
  double optical_vs_camera1_rms_mm = 0, optical_vs_camera2_rms_mm = 0;
  double predicted_optical_vs_camera1_rms_mm = 0, predicted_optical_vs_camera2_rms_mm = 0;
  double optical_vs_truth_mm = 0, optical_vs_truth_deg = 0;
  double camera1_vs_truth_mm = 0, camera1_vs_truth_deg = 0, camera2_vs_truth_mm = 0, camera2_vs_truth_deg = 0;
};

/// What E5 measured: the scenario's facts, the calibration procedure, the target-pose
/// noise per axis (mm, deg), the range of the target from the camera over all samples (m),
/// the controller-to-camera lever of the last calibration (m) and one row per dataset.
struct HandEyeE5Result {
  ScenarioFacts scenario;
  ProcedureFacts procedure;
  double vision_noise_mm = 0, vision_noise_deg = 0;
  double range_min_m = 0, range_max_m = 0, lever_m = 0;
  std::vector<HandEyeE5Row> datasets;
};

HandEyeE5Result run_handeye_e5(const ReproduceOptions& options);

/// E5's JSON and Markdown from `result` alone.
ExperimentResult report_handeye_e5(const HandEyeE5Result& result);

}  // namespace camstick::experiments
