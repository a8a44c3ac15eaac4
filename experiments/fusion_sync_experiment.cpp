// E6: time synchronisation (the paper's Sec. 4.3): the position error an offset between
// the image stamps and the tracking causes at the paper's speed and frame rate, from our
// simulated motion and through the whole fusion; and the estimation of that offset from a
// calibration recording (core/sync), which recovers injected offsets of a few ms.
#include <fmt/format.h>

#include <cmath>

#include "core/units.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/geometry/so3.h"
#include "core/io/yaml_map.h"
#include "core/sync/time_offset.h"
#include "core/version.h"
#include "experiments/common.h"
#include "experiments/paper_values.h"
#include "experiments/fusion_evaluation.h"
#include "sim/motion.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

// The paper: 56.8 mm/s, 7.7 Hz, 10 % of a frame interval -> 0.74 mm; a remaining offset
// of a few ms -> at most 0.2 mm.
constexpr double kPaperSpeedMmS = paper::kMeanSpeedMmPerS, kPaperFrameHz = paper::kCameraRateHz,
                 kPaperFraction = paper::kSyncOffsetFraction, kPaperErrorMm = paper::kSyncErrorMm,
                 kPaperRemainingMm = paper::kResidualSyncErrorMm;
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

/// Mean translation error of the best causal filter at `query_times` against the truth
/// at the images' exposures.
double fused_error_m(const sim::SimulatedDataset& d, const fusion::FusionOptions& options,
                     const std::vector<double>& query_times) {
  const fusion::FusionRun run =
      fusion::fuse(d.measured.pose_stream(), query_times, d.T_H1_C, d.T_H2_C, options, fusion::kBestFilter);
  return evaluate_run(run, d.truth_camera_at_images).translation_mean_m;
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

ExperimentResult run_fusion_sync(const ReproduceOptions& options) {
  const sim::Scenario square = load_scenario_for(options, "paper_square.yaml");
  const sim::Scenario handeye = load_scenario_for(options, "paper_handeye.yaml");
  const fusion::FusionOptions square_fusion = fusion_options(square);
  ExperimentResult result;
  result.scenarios = {square.file, handeye.file};

  // Part 2 first: the offset estimates, one injected offset per calibration dataset.
  nlohmann::json estimates = nlohmann::json::array();
  std::string estimate_rows;
  double ten_percent_estimate_s = 0.0, sum_z2 = 0.0;
  const int n_injected = static_cast<int>(std::size(kInjected));
  for (int k = 0; k < n_injected; ++k) {
    const int index = k % handeye.dataset_count + 1;
    progress(options, "E6", fmt::format("offset estimation {}/{} (calibration dataset {})", k + 1, n_injected, index));
    sim::Scenario s = handeye;
    s.rates.camera_time_offset_s = kInjected[k];
    const sim::SimulatedDataset d = sim::simulate(s, index);
    sync::TimeOffsetOptions o;
    o.smoothing = fusion_options(s);
    const sync::TimeOffsetEstimate e = sync::estimate_time_offset(d.measured.controller_1, d.measured.target_in_camera, o);
    const auto motion = sim::make_motion(s, d.seed);
    io::YamlMap vision(s.vision.params, s.vision.file, s.vision.prefix);
    const double vision_sigma_rad = vision.number_or("rotation_sigma_deg", 0.1) / units::kDegPerRad;
    const double predicted = predicted_offset_std_s(*motion, s, d.measured.target_in_camera, kInjected[k], vision_sigma_rad);
    const double error = e.offset_s - kInjected[k];
    sum_z2 += (error / e.std_s) * (error / e.std_s);
    if (k == n_injected - 1) ten_percent_estimate_s = e.offset_s;
    const double hand_eye_error_deg = so3::angle(e.R_H_C.transpose() * d.T_H1_C.linear()) * units::kDegPerRad;
    estimates.push_back({{"dataset", index}, {"injected_offset_ms", kInjected[k] * units::kMsPerS},
                         {"estimated_offset_ms", e.offset_s * units::kMsPerS}, {"error_ms", error * units::kMsPerS}, {"std_ms", e.std_s * units::kMsPerS},
                         {"predicted_std_ms", predicted * units::kMsPerS}, {"images", e.images_used},
                         {"residual_rms_deg", e.residual_rms_rad * units::kDegPerRad}, {"hand_eye_rotation_error_deg", hand_eye_error_deg}});
    estimate_rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", index, fixed(kInjected[k] * units::kMsPerS, 2),
                                 fixed(e.offset_s * units::kMsPerS, 2), fixed(error * units::kMsPerS, 2), fixed(e.std_s * units::kMsPerS, 2),
                                 fixed(predicted * units::kMsPerS, 2), e.images_used, fixed(hand_eye_error_deg, 3));
  }
  const double z_rms = std::sqrt(sum_z2 / n_injected);

  // Part 1: the error an offset of 10 % of a frame interval causes on the square.
  nlohmann::json datasets = nlohmann::json::array();
  std::string rows;
  const double interval_s = 1.0 / square.rates.camera_hz;
  const double offset_s = kPaperFraction * interval_s;
  double sum_error = 0.0, sum_speed = 0.0, sum_stick = 0.0;
  for (int index = 1; index <= square.dataset_count; ++index) {
    progress(options, "E6", fmt::format("offset effect on the square, dataset {}/{}", index, square.dataset_count));
    const sim::SimulatedDataset d0 = sim::simulate(square, index);
    sim::Scenario shifted = square;
    shifted.rates.camera_time_offset_s = offset_s;
    const sim::SimulatedDataset d1 = sim::simulate(shifted, index);
    const auto motion = sim::make_motion(square, d0.seed);
    const double stick_speed = sim::mean_speed(*motion, d0.duration_s);
    const Displacement at10 = displacement(*motion, square, d0.truth_camera_at_images, 0.0, offset_s);
    std::vector<double> few_ms;
    for (double ms : {1.0, 2.0, 3.0}) few_ms.push_back(displacement(*motion, square, d0.truth_camera_at_images, 0.0, ms / units::kMsPerS).mean_error_m);
    std::vector<double> stamps0, stamps1, corrected;
    for (const ImageStamp& im : d0.measured.images) stamps0.push_back(im.t_s);
    for (const ImageStamp& im : d1.measured.images) {
      stamps1.push_back(im.t_s);
      corrected.push_back(im.t_s - ten_percent_estimate_s);
    }
    const double fused0 = fused_error_m(d0, square_fusion, stamps0);
    const double fused1 = fused_error_m(d1, square_fusion, stamps1);
    const double fused_corrected = fused_error_m(d1, square_fusion, corrected);
    sum_error += at10.mean_error_m;
    sum_speed += at10.camera_speed_m_s;
    sum_stick += stick_speed;
    datasets.push_back({{"id", index}, {"frame_rate_hz", square.rates.camera_hz}, {"offset_ms", offset_s * units::kMsPerS},
                        {"offset_fraction", kPaperFraction}, {"stick_speed_mm_s", stick_speed * units::kMmPerM},
                        {"camera_speed_mm_s", at10.camera_speed_m_s * units::kMmPerM}, {"position_error_mm", at10.mean_error_m * units::kMmPerM},
                        {"speed_times_offset_mm", stick_speed * offset_s * units::kMmPerM},
                        {"position_error_1ms_mm", few_ms[0] * units::kMmPerM}, {"position_error_2ms_mm", few_ms[1] * units::kMmPerM},
                        {"position_error_3ms_mm", few_ms[2] * units::kMmPerM}, {"fused_no_offset_mm", fused0 * units::kMmPerM},
                        {"fused_with_offset_mm", fused1 * units::kMmPerM}, {"fused_corrected_mm", fused_corrected * units::kMmPerM},
                        {"correction_ms", ten_percent_estimate_s * units::kMsPerS}});
    rows += fmt::format("| {} | {} | {} | {} | {} | {} / {} / {} | {} | {} | {} |\n", index, fixed(stick_speed * units::kMmPerM, 1),
                        fixed(at10.camera_speed_m_s * units::kMmPerM, 1), fixed(stick_speed * offset_s * units::kMmPerM, 3),
                        fixed(at10.mean_error_m * units::kMmPerM, 3), fixed(few_ms[0] * units::kMmPerM, 3), fixed(few_ms[1] * units::kMmPerM, 3),
                        fixed(few_ms[2] * units::kMmPerM, 3), fixed(fused0 * units::kMmPerM, 3), fixed(fused1 * units::kMmPerM, 3),
                        fixed(fused_corrected * units::kMmPerM, 3));
  }
  const double count = square.dataset_count;
  result.json["datasets"] = datasets;
  result.json["offset_estimation"] = estimates;
  result.json["offset_estimation_z_rms"] = z_rms;
  result.json["mean"] = {{"position_error_mm", sum_error / count * units::kMmPerM}, {"camera_speed_mm_s", sum_speed / count * units::kMmPerM},
                         {"stick_speed_mm_s", sum_stick / count * units::kMmPerM}};
  result.json["paper"] = {{"position_error_mm", kPaperErrorMm}, {"stick_speed_mm_s", kPaperSpeedMmS},
                          {"frame_rate_hz", kPaperFrameHz}, {"offset_fraction", kPaperFraction},
                          {"offset_ms", kPaperFraction / kPaperFrameHz * units::kMsPerS},
                          {"remaining_position_error_max_mm", kPaperRemainingMm}};

  result.json["scenario"] = scenario_json(square);
  result.json["scenario_handeye"] = scenario_json(handeye);
  result.json["offset_ms"] = offset_s * units::kMsPerS;
  result.json["frame_interval_ms"] = interval_s * units::kMsPerS;
  Cited cite(result.json["cited"]);
  const sim::SimulatedDataset geometry = sim::simulate(square, 1);
  const double lever_m = geometry.T_H1_C.translation().norm();
  std::string md;
  md += fmt::format(
      "Part 1, scenario `{}`: an image stamp {} ms ({:g} % of the {:.1f} ms frame interval at {:g} Hz, the paper's "
      "example in {}) after the true exposure. `speed x offset` is the paper's calculation with the stick's mean speed; `displacement` is the "
      "camera's true mean displacement over the offset from our simulated motion (the camera, {} m from the "
      "controllers, also moves with the stick's rotations); `fused` is the mean error of {} at the image stamps "
      "against the true pose at the exposure, without the offset, with it, and with the stamps corrected by the "
      "offset estimated from a calibration recording (part 2, last row: {} ms).\n\n"
      "| dataset | stick speed (mm/s) | camera speed (mm/s) | speed x offset (mm) | displacement (mm) | "
      "displacement at 1 / 2 / 3 ms (mm) | fused, no offset (mm) | fused, offset (mm) | fused, corrected (mm) |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      square.name, fixed(offset_s * units::kMsPerS, 2), 100.0 * kPaperFraction, interval_s * units::kMsPerS,
      square.rates.camera_hz, paper::ref(paper::Section::kFilterAnalysis), cite("lever_m", lever_m, 1), fusion::kBestFilter,
      fixed(ten_percent_estimate_s * units::kMsPerS, 2));
  md += rows;
  md += fmt::format("| **mean** | {} | {} | paper: **{}** at {} mm/s | **{}** | paper: below {} for a few ms | | | |\n\n",
                    fixed(sum_stick / count * units::kMmPerM, 1), fixed(sum_speed / count * units::kMmPerM, 1), fixed(kPaperErrorMm),
                    fixed(kPaperSpeedMmS, 1), fixed(sum_error / count * units::kMmPerM, 3), fixed(kPaperRemainingMm, 1));
  md += fmt::format(
      "Part 2, scenario `{}`: the offset estimated from a calibration recording (the controller 1 stream and T_C_B "
      "of every image with the target in view), one injected offset per dataset. `std` is the estimator's own "
      "standard error (residual variance over the cost's curvature), `predicted` the a priori one "
      "(vision noise / sqrt(sum |omega_C - mean|^2) over the images); the hand-eye rotation is a by-product.\n\n"
      "| dataset | injected (ms) | estimated (ms) | error (ms) | std (ms) | predicted std (ms) | images | hand-eye rotation error (deg) |\n"
      "|---|---|---|---|---|---|---|---|\n",
      handeye.name);
  md += estimate_rows;
  const double paper_product_mm = kPaperSpeedMmS * kPaperFraction / kPaperFrameHz;  // mm/s x s
  const double stick_mm_s = sum_stick / count * units::kMmPerM;
  const double e1 = datasets[0]["position_error_1ms_mm"].get<double>();
  const double e3 = datasets[0]["position_error_3ms_mm"].get<double>();
  md += fmt::format(
      "\nRMS of error / std over the rows: {:.2f} (1 for a calibrated standard error).\n\n"
      "**Why ours and the paper's differ.**\n\n"
      "- *The paper's {} mm* is its mean stick speed times the offset ({} mm/s x {} ms = {} mm). Our stick moves at "
      "{} mm/s on average ({} the paper's speed at one decimal), so the same product gives {} mm; the camera itself "
      "moves at {} mm/s on average (the stick's rotations swing the camera on its {} m lever), and its true "
      "displacement over the offset, {} mm, is what an offset costs. The error is systematic: it points along the "
      "motion, so it does not average out over a dataset.\n"
      "- *Through the fusion* the offset adds to the filter's own error: {} mm instead of {} mm at the images "
      "(dataset 1). Correcting the stamps by the estimated offset gives {} mm.\n"
      "- *The paper's 'a few ms, at most {} mm'*: at our camera speed 1 ms and 3 ms give {} and {} mm (dataset 1), so "
      "the paper's bound holds for up to about {} ms.\n"
      "- *Estimating the offset.* The paper checked synchronisation by looking at rotations and back-and-forth "
      "motions in front of the target. Aligning the camera's orientation from vision with the controller's from "
      "tracking, shifted in time, measures the offset directly: the rotation residual grows with the angular rate "
      "times the offset error, against the vision noise per image; the predicted column gives the standard error "
      "this implies for each recording. The tracking is smoothed first (RTS, zero phase, so no timing bias): with the "
      "raw samples, the controller noise interpolated at the shifted stamps changes with the shift, which makes the "
      "cost rough.\n",
      z_rms, fixed(kPaperErrorMm), fixed(kPaperSpeedMmS, 1), cite("paper_offset_ms", kPaperFraction / kPaperFrameHz * units::kMsPerS, 1),
      cite("paper_product_mm", paper_product_mm, 3), fixed(stick_mm_s, 1), compared(stick_mm_s, kPaperSpeedMmS, 1),
      cite("our_product_mm", stick_mm_s * offset_s, 3), fixed(sum_speed / count * units::kMmPerM, 1),
      fixed(lever_m, 1), fixed(sum_error / count * units::kMmPerM, 3),
      fixed(datasets[0]["fused_with_offset_mm"].get<double>(), 3), fixed(datasets[0]["fused_no_offset_mm"].get<double>(), 3),
      fixed(datasets[0]["fused_corrected_mm"].get<double>(), 3), fixed(kPaperRemainingMm, 1), fixed(e1, 3), fixed(e3, 3),
      cite("paper_bound_holds_up_to_ms", kPaperRemainingMm / e1, 0));
  result.markdown = md;
  return result;
}

}  // namespace

CAMSTICK_REGISTER_EXPERIMENT("E6", "Time synchronisation: the error of an image-stamp offset and its estimation",
                             run_fusion_sync);

}  // namespace camstick::experiments
