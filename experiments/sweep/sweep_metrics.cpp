#include "experiments/sweep/sweep_metrics.h"

#include <cmath>
#include <numeric>

namespace camstick::experiments::sweep {
namespace {

constexpr double kMm = 1000.0;
constexpr double kDeg = 180.0 / M_PI;

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::vector<MetricInfo> build() {
  using R = const RunOutcome&;
  std::vector<MetricInfo> m;
  const auto add = [&](const char* name, const char* unit, const char* what, Stage stage, std::function<double(R)> f) {
    m.push_back({name, unit, what, stage, std::move(f)});
  };
  add("controller_distance_std_mm", "mm", "std of the distance between the two measured controllers (E1)",
      Stage::kVision, [](R r) {
        const double m = mean(r.controller_distance_m);
        double s = 0.0;
        for (double d : r.controller_distance_m) s += (d - m) * (d - m);
        return r.controller_distance_m.size() > 1 ? std::sqrt(s / (r.controller_distance_m.size() - 1)) * kMm
                                                  : std::nan("");
      });
  add("camera_agreement_mm", "mm", "mean distance between the camera positions through controller 1 and 2 (E3)",
      Stage::kVision, [](R r) { return mean(r.camera_agreement_m) * kMm; });
  add("target_pose_rate", "1", "fraction of images with a target pose (oracle: delivered, rendered: detected)",
      Stage::kVision, [](R r) { return r.images ? static_cast<double>(r.target_poses) / r.images : std::nan(""); });
  add("target_pose_mm", "mm", "mean translation error of T_C_B against the truth", Stage::kVision,
      [](R r) { return mean(r.target_error_m) * kMm; });
  add("target_pose_deg", "deg", "mean rotation error of T_C_B against the truth", Stage::kVision,
      [](R r) { return mean(r.target_error_rad) * kDeg; });
  add("corner_rms_px", "px", "mean RMS of the detected corners against the true corners' projection", Stage::kRendered,
      [](R r) { return mean(r.corner_rms_px); });
  add("handeye_samples", "1", "usable hand-eye samples", Stage::kCalibrate,
      [](R r) { return static_cast<double>(r.handeye->samples); });
  add("handeye_images", "1", "images the N x M sets use (after shortening to the usable samples)", Stage::kCalibrate,
      [](R r) { return static_cast<double>(r.handeye->sets) * r.handeye->set_size; });
  add("handeye_single_mm", "mm", "mean epsilon_TF of the single calibrations (translation)", Stage::kCalibrate,
      [](R r) { return r.handeye->handeye_single_m * kMm; });
  add("handeye_single_deg", "deg", "mean epsilon_TF of the single calibrations (rotation)", Stage::kCalibrate,
      [](R r) { return r.handeye->handeye_single_rad * kDeg; });
  add("handeye_combined_mm", "mm", "epsilon_TF of the N x M combination (translation)", Stage::kCalibrate,
      [](R r) { return r.handeye->handeye_combined_m * kMm; });
  add("handeye_combined_deg", "deg", "epsilon_TF of the N x M combination (rotation)", Stage::kCalibrate,
      [](R r) { return r.handeye->handeye_combined_rad * kDeg; });
  add("handeye_joint_mm", "mm", "epsilon_TF of the joint refinement (translation)", Stage::kCalibrate,
      [](R r) { return r.handeye->handeye_joint_m * kMm; });
  add("handeye_joint_deg", "deg", "epsilon_TF of the joint refinement (rotation)", Stage::kCalibrate,
      [](R r) { return r.handeye->handeye_joint_rad * kDeg; });
  add("camera1_combined_mm", "mm", "X_1 of the combination against the true X_1 (translation)", Stage::kCalibrate,
      [](R r) { return r.handeye->camera_combined_m[0] * kMm; });
  add("camera1_joint_mm", "mm", "X_1 of the joint refinement against the true X_1 (translation)", Stage::kCalibrate,
      [](R r) { return r.handeye->camera_joint_m[0] * kMm; });
  add("camera1_joint_deg", "deg", "X_1 of the joint refinement against the true X_1 (rotation)", Stage::kCalibrate,
      [](R r) { return r.handeye->camera_joint_rad[0] * kDeg; });
  add("target_joint_mm", "mm", "T_W_B of the joint refinement against the truth (translation)", Stage::kCalibrate,
      [](R r) { return r.handeye->target_joint_m * kMm; });
  add("joint_sigma1_mm", "mm", "predicted 1-sigma of the joint X_1 (translation RMS per axis)", Stage::kCalibrate,
      [](R r) { return r.handeye->joint_sigma_m[0] * kMm; });
  add("fusion_mm", "mm", "mean translation error of the fused T_W_C at the tracking stamps", Stage::kFuse,
      [](R r) { return r.fusion->translation_mean_m * kMm; });
  add("fusion_deg", "deg", "mean rotation error of the fused T_W_C at the tracking stamps", Stage::kFuse,
      [](R r) { return r.fusion->rotation_mean_rad * kDeg; });
  add("fusion_at_images_mm", "mm",
      "mean translation error of the fused T_W_C at the image stamps against the true exposures", Stage::kFuse,
      [](R r) { return r.fusion_at_images->translation_mean_m * kMm; });
  add("fusion_at_images_deg", "deg", "mean rotation error of the fused T_W_C at the image stamps", Stage::kFuse,
      [](R r) { return r.fusion_at_images->rotation_mean_rad * kDeg; });
  add("fusion_nees", "1", "mean pose NEES of the filter at the tracking stamps (6 when consistent)", Stage::kFuse,
      [](R r) { return mean(r.fusion->nees); });
  add("fusion_invalid_rate", "1", "fraction of tracking stamps whose estimate is flagged invalid", Stage::kFuse,
      [](R r) {
        const double n = static_cast<double>(r.fusion->t_s.size() + static_cast<size_t>(r.fusion->invalid));
        return n > 0 ? static_cast<double>(r.fusion->invalid) / n : std::nan("");
      });
  return m;
}

}  // namespace

const std::vector<MetricInfo>& metric_registry() {
  static const std::vector<MetricInfo> metrics = build();
  return metrics;
}

const MetricInfo* find_metric(const std::string& name) {
  for (const MetricInfo& m : metric_registry()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  for (const MetricInfo& m : metric_registry()) names.push_back(m.name);
  return names;
}

std::string missing_stage(const MetricInfo& metric, const Pipeline& p) {
  switch (metric.stage) {
    case Stage::kVision: return "";
    case Stage::kRendered: return p.vision == "rendered" ? "" : "pipeline.vision: rendered";
    case Stage::kCalibrate: return p.calibrate ? "" : "pipeline.calibrate: true";
    case Stage::kFuse: return p.fuse ? "" : "pipeline.fuse: true";
  }
  return "";
}

}  // namespace camstick::experiments::sweep
