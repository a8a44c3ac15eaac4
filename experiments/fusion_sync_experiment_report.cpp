// E6's report step: the error of the paper's image-stamp offset and the offset
// estimates, beside the paper's calculation, and why ours and the paper's differ.
#include <fmt/format.h>

#include <cmath>

#include "core/fusion/filter_registry.h"
#include "core/units.h"
#include "experiments/fusion_sync_experiment.h"
#include "experiments/paper_values.h"

namespace camstick::experiments {
namespace {

// The paper: 56.8 mm/s, 7.7 Hz, 10 % of a frame interval -> 0.74 mm; a remaining offset
// of a few ms -> at most 0.2 mm.
constexpr double kPaperSpeedMmS = paper::kMeanSpeedMmPerS, kPaperFrameHz = paper::kCameraRateHz,
                 kPaperFraction = paper::kSyncOffsetFraction, kPaperErrorMm = paper::kSyncErrorMm,
                 kPaperRemainingMm = paper::kResidualSyncErrorMm;

}  // namespace

ExperimentResult report_fusion_sync(const FusionSyncResult& r) {
  const ScenarioFacts& square = r.square;
  const double offset_s = r.offset_s, interval_s = r.frame_interval_s;
  const double ten_percent_estimate_s = r.correction_s;
  ExperimentResult result;
  result.scenarios = {square.file, r.handeye.file};

  nlohmann::json estimates = nlohmann::json::array();
  std::string estimate_rows;
  for (const OffsetEstimateRow& e : r.offset_estimation) {
    estimates.push_back({{"dataset", e.dataset},
                         {"injected_offset_ms", e.injected_offset_s * units::kMsPerS},
                         {"estimated_offset_ms", e.estimated_offset_s * units::kMsPerS},
                         {"error_ms", e.error_s * units::kMsPerS},
                         {"std_ms", e.std_s * units::kMsPerS},
                         {"predicted_std_ms", e.predicted_std_s * units::kMsPerS},
                         {"images", e.images},
                         {"residual_rms_deg", e.residual_rms_rad * units::kDegPerRad},
                         {"hand_eye_rotation_error_deg", e.hand_eye_rotation_error_deg}});
    estimate_rows +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", e.dataset,
                    fixed(e.injected_offset_s * units::kMsPerS, 2), fixed(e.estimated_offset_s * units::kMsPerS, 2),
                    fixed(e.error_s * units::kMsPerS, 2), fixed(e.std_s * units::kMsPerS, 2),
                    fixed(e.predicted_std_s * units::kMsPerS, 2), e.images, fixed(e.hand_eye_rotation_error_deg, 3));
  }
  const double z_rms = r.offset_estimation_z_rms;

  nlohmann::json datasets = nlohmann::json::array();
  std::string rows;
  double sum_error = 0.0, sum_speed = 0.0, sum_stick = 0.0;
  for (const SyncEffectRow& d : r.datasets) {
    sum_error += d.position_error_m;
    sum_speed += d.camera_speed_m_s;
    sum_stick += d.stick_speed_m_s;
    datasets.push_back({{"id", d.id},
                        {"frame_rate_hz", square.camera_hz},
                        {"offset_ms", offset_s * units::kMsPerS},
                        {"offset_fraction", kPaperFraction},
                        {"stick_speed_mm_s", d.stick_speed_m_s * units::kMmPerM},
                        {"camera_speed_mm_s", d.camera_speed_m_s * units::kMmPerM},
                        {"position_error_mm", d.position_error_m * units::kMmPerM},
                        {"speed_times_offset_mm", d.stick_speed_m_s * offset_s * units::kMmPerM},
                        {"position_error_1ms_mm", d.position_error_1ms_m * units::kMmPerM},
                        {"position_error_2ms_mm", d.position_error_2ms_m * units::kMmPerM},
                        {"position_error_3ms_mm", d.position_error_3ms_m * units::kMmPerM},
                        {"fused_no_offset_mm", d.fused_no_offset_m * units::kMmPerM},
                        {"fused_with_offset_mm", d.fused_with_offset_m * units::kMmPerM},
                        {"fused_corrected_mm", d.fused_corrected_m * units::kMmPerM},
                        {"correction_ms", ten_percent_estimate_s * units::kMsPerS}});
    rows += fmt::format(
        "| {} | {} | {} | {} | {} | {} / {} / {} | {} | {} | {} |\n", d.id,
        fixed(d.stick_speed_m_s * units::kMmPerM, 1), fixed(d.camera_speed_m_s * units::kMmPerM, 1),
        fixed(d.stick_speed_m_s * offset_s * units::kMmPerM, 3), fixed(d.position_error_m * units::kMmPerM, 3),
        fixed(d.position_error_1ms_m * units::kMmPerM, 3), fixed(d.position_error_2ms_m * units::kMmPerM, 3),
        fixed(d.position_error_3ms_m * units::kMmPerM, 3), fixed(d.fused_no_offset_m * units::kMmPerM, 3),
        fixed(d.fused_with_offset_m * units::kMmPerM, 3), fixed(d.fused_corrected_m * units::kMmPerM, 3));
  }
  const double count = square.dataset_count;
  result.json["datasets"] = datasets;
  result.json["offset_estimation"] = estimates;
  result.json["offset_estimation_z_rms"] = z_rms;
  result.json["mean"] = {{"position_error_mm", sum_error / count * units::kMmPerM},
                         {"camera_speed_mm_s", sum_speed / count * units::kMmPerM},
                         {"stick_speed_mm_s", sum_stick / count * units::kMmPerM}};
  result.json["paper"] = {{"position_error_mm", kPaperErrorMm},
                          {"stick_speed_mm_s", kPaperSpeedMmS},
                          {"frame_rate_hz", kPaperFrameHz},
                          {"offset_fraction", kPaperFraction},
                          {"offset_ms", kPaperFraction / kPaperFrameHz * units::kMsPerS},
                          {"remaining_position_error_max_mm", kPaperRemainingMm}};

  result.json["scenario"] = scenario_json(square);
  result.json["scenario_handeye"] = scenario_json(r.handeye);
  result.json["offset_ms"] = offset_s * units::kMsPerS;
  result.json["frame_interval_ms"] = interval_s * units::kMsPerS;
  Cited cite(result.json["cited"]);
  const double lever_m = r.lever_m;
  std::string md;
  md += fmt::format(
      "Part 1, scenario `{}`: an image stamp {} ms ({:g} % of the {:.1f} ms frame interval at {:g} Hz, the paper's "
      "example in {}) after the true exposure. `speed x offset` is the paper's calculation with the stick's mean "
      "speed; `displacement` is the "
      "camera's true mean displacement over the offset from our simulated motion (the camera, {} m from the "
      "controllers, also moves with the stick's rotations); `fused` is the mean error of {} at the image stamps "
      "against the true pose at the exposure, without the offset, with it, and with the stamps corrected by the "
      "offset estimated from a calibration recording (part 2, last row: {} ms).\n\n"
      "| dataset | stick speed (mm/s) | camera speed (mm/s) | speed x offset (mm) | displacement (mm) | "
      "displacement at 1 / 2 / 3 ms (mm) | fused, no offset (mm) | fused, offset (mm) | fused, corrected (mm) |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      square.name, fixed(offset_s * units::kMsPerS, 2), 100.0 * kPaperFraction, interval_s * units::kMsPerS,
      square.camera_hz, paper::ref(paper::Section::kFilterAnalysis), cite("lever_m", lever_m, 1), fusion::kBestFilter,
      fixed(ten_percent_estimate_s * units::kMsPerS, 2));
  md += rows;
  md += fmt::format(
      "| **mean** | {} | {} | paper: **{}** at {} mm/s | **{}** | paper: below {} for a few ms | | | |\n\n",
      fixed(sum_stick / count * units::kMmPerM, 1), fixed(sum_speed / count * units::kMmPerM, 1), fixed(kPaperErrorMm),
      fixed(kPaperSpeedMmS, 1), fixed(sum_error / count * units::kMmPerM, 3), fixed(kPaperRemainingMm, 1));
  md += fmt::format(
      "Part 2, scenario `{}`: the offset estimated from a calibration recording (the controller 1 stream and T_C_B "
      "of every image with the target in view), one injected offset per dataset. `std` is the estimator's own "
      "standard error (residual variance over the cost's curvature), `predicted` the a priori one "
      "(vision noise / sqrt(sum |omega_C - mean|^2) over the images); the hand-eye rotation is a by-product.\n\n"
      "| dataset | injected (ms) | estimated (ms) | error (ms) | std (ms) | predicted std (ms) | images | hand-eye "
      "rotation error (deg) |\n"
      "|---|---|---|---|---|---|---|---|\n",
      r.handeye.name);
  md += estimate_rows;
  const double paper_product_mm = kPaperSpeedMmS * kPaperFraction / kPaperFrameHz;  // mm/s x s
  const double stick_mm_s = sum_stick / count * units::kMmPerM;
  const SyncEffectRow& first = r.datasets.at(0);
  const double e1 = first.position_error_1ms_m * units::kMmPerM;
  const double e3 = first.position_error_3ms_m * units::kMmPerM;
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
      z_rms, fixed(kPaperErrorMm), fixed(kPaperSpeedMmS, 1),
      cite("paper_offset_ms", kPaperFraction / kPaperFrameHz * units::kMsPerS, 1),
      cite("paper_product_mm", paper_product_mm, 3), fixed(stick_mm_s, 1), compared(stick_mm_s, kPaperSpeedMmS, 1),
      cite("our_product_mm", stick_mm_s * offset_s, 3), fixed(sum_speed / count * units::kMmPerM, 1), fixed(lever_m, 1),
      fixed(sum_error / count * units::kMmPerM, 3), fixed(first.fused_with_offset_m * units::kMmPerM, 3),
      fixed(first.fused_no_offset_m * units::kMmPerM, 3), fixed(first.fused_corrected_m * units::kMmPerM, 3),
      fixed(kPaperRemainingMm, 1), fixed(e1, 3), fixed(e3, 3),
      cite("paper_bound_holds_up_to_ms", kPaperRemainingMm / e1, 0));
  result.markdown = md;
  return result;
}

}  // namespace camstick::experiments
