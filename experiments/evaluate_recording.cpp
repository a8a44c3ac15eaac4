#include "experiments/evaluate_recording.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/geometry/pose_ops.h"
#include "core/stream/trajectory_lookup.h"
#include "experiments/chain_analysis.h"

namespace camstick::experiments {

void PoseErrorSeries::add(double t, double translation, double rotation) {
  t_s.push_back(t);
  translation_m.push_back(translation);
  rotation_rad.push_back(rotation);
}

void PoseErrorSeries::finish() {
  translation = compute_statistics(translation_m);
  rotation = compute_statistics(rotation_rad);
}

namespace {

/// Index of the image stamped t_s (to 1 us) in the increasing `images`, or -1.
long image_index(const std::vector<ImageStamp>& images, double t_s) {
  const auto it = std::lower_bound(images.begin(), images.end(), t_s - 1e-6,
                                   [](const ImageStamp& image, double t) { return image.t_s < t; });
  if (it == images.end() || std::abs(it->t_s - t_s) > 1e-6) return -1;
  return static_cast<long>(it - images.begin());
}

void add_error(PoseErrorSeries& series, double t_s, const Pose& reference, const Pose& estimate) {
  const PoseError e = pose_error(reference, estimate);
  series.add(t_s, e.translation_m, e.rotation_rad);
}

}  // namespace

RecordingEvaluation evaluate_recording(const Dataset& dataset, const std::optional<CalibrationFile>& calibration_file,
                                       const fusion::FusionOptions& fusion_options,
                                       const handeye::SampleOptions& sample_options, const EvaluateSettings& settings) {
  RecordingEvaluation r;
  r.dataset = dataset.directory.string();
  r.filter = settings.filter.empty() ? fusion::kBestFilter : settings.filter;
  if (dataset.controller_1.size() < 2 || dataset.controller_2.size() < 2) {
    throw InputError(dataset.directory.string() + ": evaluate needs both controllers' tracking (a controller has " +
                     std::to_string(std::min(dataset.controller_1.size(), dataset.controller_2.size())) +
                     " samples; expected at least 2)");
  }
  if (dataset.metadata.tracking_hz > 0.0) {
    r.tracking_hz = dataset.metadata.tracking_hz;
    r.tracking_rate_source = "dataset.yaml rates.tracking_hz";
  } else {
    // Imports state no rate: the stamps do. The median ignores gaps and dropped samples.
    std::vector<double> intervals;
    for (size_t i = 1; i < dataset.controller_1.size(); ++i) {
      intervals.push_back(dataset.controller_1[i].t_s - dataset.controller_1[i - 1].t_s);
    }
    const double median = compute_statistics(intervals).median;
    if (!(median > 0.0)) {
      throw InputError(dataset.directory.string() + ": controller 1's median stamp interval is 0 (expected "
                                                    "increasing stamps, or rates.tracking_hz in dataset.yaml)");
    }
    r.tracking_hz = 1.0 / median;
    r.tracking_rate_source = fmt::format("median interval of controller 1's {} stamps (dataset.yaml states no rate)",
                                         dataset.controller_1.size());
  }
  r.rigidity_max_gap_s = settings.rigidity_max_gap_s > 0.0 ? settings.rigidity_max_gap_s : 1.5 / r.tracking_hz;
  r.rigidity_gap_source = settings.rigidity_max_gap_s > 0.0 ? "given" : "1.5 tracking periods";
  r.rigidity_series = rigidity_series(dataset.controller_1, dataset.controller_2, r.rigidity_max_gap_s);
  r.rigidity = rigidity_statistics(r.rigidity_series);
  r.tracker_error = error_correlation(r.rigidity_series.t_s, r.rigidity_series.distance_m);
  r.has_calibration = calibration_file.has_value();
  if (!calibration_file) {
    const std::string reason = "needs a hand-eye calibration (--calib)";
    r.left_out = {{"Table 4 (camera agreement)", reason},
                  {"Table 5 (optical against tracked)", reason},
                  {"fused camera poses", reason}};
    if (dataset.truth && !dataset.truth->camera_at_images.empty()) r.left_out["errors against the truth"] = reason;
    return r;
  }
  const CalibrationFile& calibration = *calibration_file;
  r.agreement = handeye::camera_agreement(dataset.controller_1, dataset.controller_2, calibration.T_H1_C,
                                          calibration.T_H2_C, sample_options.max_tracking_gap_s);

  r.samples = handeye::build_samples(dataset, sample_options);
  // A truth/ without camera poses (an EuRoC body-frame ground truth) is no camera truth.
  r.has_truth = dataset.truth && !dataset.truth->camera_at_images.empty();
  std::optional<Pose> T_W_B = calibration.T_W_B;
  r.target_pose_source = "calibration file";
  if (!T_W_B && !r.samples.samples.empty()) {
    T_W_B = analyse_chain(r.samples.samples, calibration.T_H1_C, calibration.T_H2_C).T_W_B.T;
    r.target_pose_source = "chain";
  }
  r.has_target_pose = T_W_B.has_value();
  const fusion::DatasetFusion fused = fusion::fuse_dataset(dataset, calibration, fusion_options, r.filter, false);
  r.fusion_rejected = fused.counters.rejected_by_reason();
  const Pose X[2] = {calibration.T_H1_C, calibration.T_H2_C};
  for (const handeye::HandEyeSample& s : r.samples.samples) {
    const Pose T_W_C_tracked[2] = {s.T_W_H1 * X[0], s.T_W_H2 * X[1]};
    const long image = image_index(dataset.images, s.t_s);
    const fusion::CameraEstimate* estimate = image >= 0 ? &fused.at_images[static_cast<size_t>(image)] : nullptr;
    const bool fused_valid = estimate && estimate->valid;
    if (!fused_valid) ++r.fused_invalid_at_images;
    if (r.has_target_pose) {
      const Pose T_W_C_optical = *T_W_B * s.T_C_B.inverse();
      for (int k = 0; k < 2; ++k) add_error(r.optical_vs_camera[k], s.t_s, T_W_C_optical, T_W_C_tracked[k]);
      if (fused_valid) add_error(r.optical_vs_fused, s.t_s, T_W_C_optical, estimate->T_W_C);
    }
    if (r.has_truth) {
      const Lookup truth = pose_at(dataset.truth->camera_at_images, s.t_s, 1e-6);
      if (!truth.ok()) continue;
      for (int k = 0; k < 2; ++k) add_error(r.truth_vs_camera[k], s.t_s, truth.T, T_W_C_tracked[k]);
      if (fused_valid) add_error(r.truth_vs_fused, s.t_s, truth.T, estimate->T_W_C);
      if (r.has_target_pose) add_error(r.truth_vs_optical, s.t_s, truth.T, *T_W_B * s.T_C_B.inverse());
    }
  }
  if (r.has_truth) {
    for (const fusion::CameraEstimate& e : fused.at_tracking) {
      if (!e.valid) continue;
      const Lookup truth = pose_at(dataset.truth->camera, e.t_s, 1e-6);
      if (truth.ok()) add_error(r.truth_vs_fused_tracking, e.t_s, truth.T, e.T_W_C);
    }
  }
  for (PoseErrorSeries* series :
       {&r.truth_vs_fused_tracking, &r.optical_vs_camera[0], &r.optical_vs_camera[1], &r.optical_vs_fused,
        &r.truth_vs_camera[0], &r.truth_vs_camera[1], &r.truth_vs_fused, &r.truth_vs_optical}) {
    series->finish();
  }
  return r;
}

}  // namespace camstick::experiments
