// E6's run step: the position error an offset between the image stamps and the tracking
// causes at the paper's frame rate, from our simulated motion and through the whole
// fusion; and the estimation of that offset from a calibration recording (core/sync),
// which recovers injected offsets of a few ms.
#include "experiments/fusion_sync_experiment.h"

#include <fmt/format.h>

#include <cmath>

#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/geometry/so3.h"
#include "core/io/yaml_map.h"
#include "core/sync/time_offset.h"
#include "core/units.h"
#include "experiments/fusion_evaluation.h"
#include "experiments/paper_values.h"
#include "experiments/parallel.h"
#include "sim/motion.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

// The paper's example: 10 % of a frame interval at 7.7 Hz.
constexpr double kPaperFrameHz = paper::kCameraRateHz, kPaperFraction = paper::kSyncOffsetFraction;
// Offsets injected into the calibration recordings (s): none, a few ms either way, and the
// paper's 10 % of a frame interval.
constexpr double kInjected[] = {0.0, 0.002, 0.004, -0.003, kPaperFraction / kPaperFrameHz};

struct Displacement {
  double camera_speed_m_s = 0.0;  ///< mean camera speed at the images (m/s)
  double mean_error_m = 0.0;      ///< mean |p_C(t + offset) - p_C(t)| over the images (m)
};

/// The position error an offset causes: the camera's true displacement over `offset_s`
/// from each image's exposure, from the simulated motion itself.
Displacement displacement(const sim::Motion& motion, const sim::Scenario& scenario, const Trajectory& images,
                          double exposure_shift_s, double offset_s) {
  Displacement out;
  for (const StampedPose& image : images) {
    const double t = image.t_s - exposure_shift_s;
    const Eigen::Vector3d p0 = (motion.T_W_S(t) * scenario.stick.T_S_C).translation();
    const Eigen::Vector3d p1 = (motion.T_W_S(t + offset_s) * scenario.stick.T_S_C).translation();
    out.mean_error_m += (p1 - p0).norm();
    out.camera_speed_m_s += sim::kinematics(motion, t, scenario.stick.T_S_C).v_W.norm();
  }
  if (!images.empty()) {
    out.mean_error_m /= images.size();
    out.camera_speed_m_s /= images.size();
  }
  return out;
}

/// Query times (s, one per image) and the truth they are scored against.
struct ImageQueries {
  std::vector<double> times_s;
  const Trajectory* truth;  ///< T_W_C at each image's exposure, index by index with times_s
};

/// Mean translation error of the best causal filter at each set of query times against
/// its truth, from one run over `d`'s samples.
std::vector<double> fused_error_m(const sim::SimulatedDataset& d, const fusion::FusionOptions& options,
                                  const std::vector<ImageQueries>& sets) {
  std::vector<std::vector<double>> query_time_sets;
  for (const ImageQueries& q : sets) query_time_sets.push_back(q.times_s);
  const MergedQueries queries = merge_queries(query_time_sets);
  const std::vector<fusion::FusionRun> runs = queries.split(
      fusion::fuse(d.measured.pose_stream(), queries.times_s, d.T_H1_C, d.T_H2_C, options, fusion::kBestFilter));
  std::vector<double> errors;
  for (size_t k = 0; k < runs.size(); ++k) errors.push_back(evaluate_run(runs[k], *sets[k].truth).translation_mean_m);
  return errors;
}

/// A priori standard error of the offset estimate: the rotation residual changes with the
/// offset at the camera's angular velocity, so var = sigma_vision^2 / sum |omega_i - mean|^2
/// (the mean is absorbed by the fitted hand-eye rotation); the smoothed controller's own
/// error is neglected beside the vision noise.
double predicted_offset_std_s(const sim::Motion& motion, const sim::Scenario& scenario, const Trajectory& images,
                              double exposure_shift_s, double vision_sigma_rad) {
  std::vector<Eigen::Vector3d> omega;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const StampedPose& image : images) {
    omega.push_back(sim::kinematics(motion, image.t_s - exposure_shift_s, scenario.stick.T_S_C).omega_F);
    mean += omega.back();
  }
  mean /= static_cast<double>(omega.size());
  double sum = 0.0;
  for (const Eigen::Vector3d& w : omega) sum += (w - mean).squaredNorm();
  return vision_sigma_rad / std::sqrt(sum);
}

}  // namespace

FusionSyncResult run_fusion_sync(const ReproduceOptions& options) {
  const sim::Scenario square = load_scenario_for(options, "paper_square.yaml");
  const sim::Scenario handeye = load_scenario_for(options, "paper_handeye.yaml");
  const fusion::FusionOptions square_fusion = square.fusion_options;
  FusionSyncResult result;
  result.square = scenario_facts(square);
  result.handeye = scenario_facts(handeye);

  // Part 2 first: the offset estimates, one injected offset per calibration dataset. The
  // cases run on the pool (ReproduceOptions::jobs), each with a scenario of its own (yaml-cpp
  // nodes are not safe to read from two threads) and filling its own slot.
  const size_t n_injected = std::size(kInjected);
  result.offset_estimation.resize(n_injected);
  std::vector<double> z2(n_injected);
  parallel_for(n_injected, options.jobs, [&](size_t k) {
    const int index = static_cast<int>(k) % handeye.dataset_count + 1;
    progress(options, "E6", fmt::format("offset estimation {}/{} (calibration dataset {})", k + 1, n_injected, index));
    sim::Scenario s = load_scenario_for(options, "paper_handeye.yaml");
    s.rates.camera_time_offset_s = kInjected[k];
    // The tracking does not depend on the offset (its random streams are its own): the run's
    // dataset (E2's) with the images drawn again for the offset, exactly as simulate() would.
    const std::shared_ptr<const sim::SimulatedDataset> tracking = default_dataset(options, "paper_handeye.yaml", index);
    const auto motion = sim::make_motion(s, tracking->seed);
    sim::SimulatedDataset images;
    sim::simulate_images(s, index, *motion, images);
    const Trajectory& observed = images.measured.target_in_camera;
    sync::TimeOffsetOptions o;
    o.smoothing = s.fusion_options;
    const sync::TimeOffsetEstimate e = sync::estimate_time_offset(tracking->measured.controller_1, observed, o);
    io::YamlMap vision(s.vision.params, s.vision.file, s.vision.prefix);
    const double vision_sigma_rad = vision.number_or("rotation_sigma_deg", 0.1) / units::kDegPerRad;
    const double predicted = predicted_offset_std_s(*motion, s, observed, kInjected[k], vision_sigma_rad);
    const double error = e.offset_s - kInjected[k];
    z2[k] = (error / e.std_s) * (error / e.std_s);
    const double hand_eye_error_deg = so3::angle(e.R_H_C.transpose() * tracking->T_H1_C.linear()) * units::kDegPerRad;
    result.offset_estimation[k] = {index,         kInjected[k],       e.offset_s,        error, e.std_s, predicted,
                                   e.images_used, e.residual_rms_rad, hand_eye_error_deg};
  });
  double sum_z2 = 0.0;
  for (const double z : z2) sum_z2 += z;
  result.offset_estimation_z_rms = std::sqrt(sum_z2 / static_cast<double>(n_injected));
  const double ten_percent_estimate_s = result.offset_estimation.back().estimated_offset_s;
  result.correction_s = ten_percent_estimate_s;

  // Part 1: the error an offset of 10 % of a frame interval causes on the square.
  const double interval_s = 1.0 / square.rates.camera_hz;
  const double offset_s = kPaperFraction * interval_s;
  result.frame_interval_s = interval_s;
  result.offset_s = offset_s;
  result.datasets.resize(static_cast<size_t>(square.dataset_count));
  parallel_for(result.datasets.size(), options.jobs, [&](size_t slot) {
    const int index = static_cast<int>(slot) + 1;
    progress(options, "E6", fmt::format("offset effect on the square, dataset {}/{}", index, square.dataset_count));
    const std::shared_ptr<const sim::SimulatedDataset> dataset0 = default_dataset(options, "paper_square.yaml", index);
    const sim::SimulatedDataset& d0 = *dataset0;
    if (index == 1) result.lever_m = d0.T_H1_C.translation().norm();
    // The same scenario with the image stamps shifted: the motion, the stick and the
    // tracking samples do not depend on the offset (their random streams are their own),
    // so only the images are drawn again, exactly as simulate() would.
    sim::Scenario shifted = load_scenario_for(options, "paper_square.yaml");
    shifted.rates.camera_time_offset_s = offset_s;
    const auto motion = sim::make_motion(shifted, d0.seed);
    sim::SimulatedDataset shifted_images;
    sim::simulate_images(shifted, index, *motion, shifted_images);
    const Trajectory& truth1 = shifted_images.truth_camera_at_images;
    const double stick_speed = sim::mean_speed(*motion, d0.duration_s);
    const Displacement at10 = displacement(*motion, shifted, d0.truth_camera_at_images, 0.0, offset_s);
    std::vector<double> few_ms;
    for (double ms : {1.0, 2.0, 3.0})
      few_ms.push_back(
          displacement(*motion, shifted, d0.truth_camera_at_images, 0.0, ms / units::kMsPerS).mean_error_m);
    std::vector<double> stamps0, stamps1, corrected;
    for (const ImageStamp& im : d0.measured.images) stamps0.push_back(im.t_s);
    for (const StampedPose& im : truth1) {
      stamps1.push_back(im.t_s);
      corrected.push_back(im.t_s - ten_percent_estimate_s);
    }
    SyncEffectRow& row = result.datasets[slot];
    row.id = index;
    row.stick_speed_m_s = stick_speed;
    row.camera_speed_m_s = at10.camera_speed_m_s;
    row.position_error_m = at10.mean_error_m;
    row.position_error_1ms_m = few_ms[0];
    row.position_error_2ms_m = few_ms[1];
    row.position_error_3ms_m = few_ms[2];
    // One run over the samples answers the dataset's stamps, the shifted ones and the
    // corrected ones.
    const std::vector<double> errors = fused_error_m(
        d0, square_fusion, {{stamps0, &d0.truth_camera_at_images}, {stamps1, &truth1}, {corrected, &truth1}});
    row.fused_no_offset_m = errors[0];
    row.fused_with_offset_m = errors[1];
    row.fused_corrected_m = errors[2];
  });
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT("E6", "Time synchronisation: the error of an image-stamp offset and its estimation",
                                 run_fusion_sync, report_fusion_sync);

}  // namespace camstick::experiments
