#pragma once
/// The metrics a sweep can collect, by name: what each means, its unit, and the pipeline
/// stage that produces it. A sweep file naming any other metric is an InputError listing
/// these. Each run of a point fills a RunOutcome; a metric reads its value from it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/fusion_evaluation.h"
#include "experiments/handeye_experiment.h"
#include "experiments/sweep/sweep_definition.h"

namespace camstick::experiments::sweep {

/// What one run (a point and a seed) produced.
struct RunOutcome {
  long images = 0;            ///< images of the dataset
  long target_poses = 0;      ///< images with a T_C_B (oracle: delivered; rendered: detected)
  std::vector<double> target_error_m, target_error_rad;  ///< T_C_B against the truth, per pose
  std::vector<double> corner_rms_px;  ///< rendered only: detected corners against the truth
  /// At the stamps both controllers share: |t_W_H1 - t_W_H2| of the measured poses (m, E1)
  /// and the distance between the camera positions through each, T_W_Hi X_i (m, E3; X_i
  /// estimated when calibrating, else the truth).
  std::vector<double> controller_distance_m, camera_agreement_m;
  std::optional<HandEyeTable> handeye;  ///< calibrate
  std::optional<FusionErrors> fusion;            ///< fuse: at the tracking stamps
  std::optional<FusionErrors> fusion_at_images;  ///< fuse: at the image stamps vs the true exposures
};

enum class Stage { kVision, kRendered, kCalibrate, kFuse };

struct MetricInfo {
  std::string name;         ///< e.g. "handeye_joint_mm"
  std::string unit;         ///< "mm", "deg", "px", "1", "images"
  std::string description;  ///< one line for the summary
  Stage stage;
  std::function<double(const RunOutcome&)> value;
};

/// Every metric, in the order of the summary's list.
const std::vector<MetricInfo>& metric_registry();
/// The metric called `name`, or null.
const MetricInfo* find_metric(const std::string& name);
std::vector<std::string> metric_names();
/// What the pipeline lacks to produce the metric ("" when nothing).
std::string missing_stage(const MetricInfo& metric, const Pipeline& pipeline);

}  // namespace camstick::experiments::sweep
