// The report of `camstick evaluate`: JSON and Markdown summaries of a RecordingEvaluation
// and the deviation-over-time figures, written as one set.
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/counts_text.h"
#include "core/io/output_set.h"
#include "core/units.h"
#include "core/version.h"
#include "experiments/common.h"
#include "experiments/evaluate_recording.h"

namespace camstick::experiments {
namespace {

constexpr double kMm = units::kMmPerM;
constexpr double kDeg = units::kDegPerRad;

nlohmann::json statistics_json(const Statistics& s, double scale, const std::string& unit) {
  return {{"count", s.count},
          {"mean_" + unit, s.mean * scale},
          {"max_" + unit, s.max * scale},
          {"max_dev_" + unit, s.max_deviation * scale},
          {"std_" + unit, s.std * scale},
          {"rms_" + unit, s.rmse * scale}};
}

nlohmann::json pose_errors_json(const PoseErrorSeries& e) {
  return {{"translation", statistics_json(e.translation, kMm, "mm")},
          {"rotation", statistics_json(e.rotation, kDeg, "deg")}};
}

std::string error_row(const std::string& name, const PoseErrorSeries& e) {
  if (e.translation.count == 0) return fmt::format("| {} | 0 | - | - | - | - |\n", name);
  return fmt::format("| {} | {} | {} | {} | {} | {} |\n", name, e.translation.count, fixed(e.translation.mean * kMm),
                     fixed(e.translation.std * kMm), fixed(e.rotation.mean * kDeg, 3), fixed(e.rotation.std * kDeg, 3));
}

TimeSeries error_series(const std::string& label, const PoseErrorSeries& e, bool translation) {
  TimeSeries s{label, e.t_s, {}};
  for (double v : translation ? e.translation_m : e.rotation_rad) s.values.push_back(v * (translation ? kMm : kDeg));
  return s;
}

/// What the rigidity distance's autocorrelation says of the tracker's error, and the
/// fusion options that follow from it.
std::string tracker_error_paragraph(const ErrorCorrelation& c) {
  if (c.correlation_time_s == 0.0) {
    return fmt::format(
        "Tracker error in time: white (the distance deviation's lag-1 autocorrelation is {}, below {}): the "
        "white-noise filters' model fits, `eskf` is the filter to use.\n\n",
        fixed(c.lag1_autocorrelation, 3), fixed(kFitFloor, 1));
  }
  return fmt::format(
      "Tracker error in time: correlated, {} s correlation time with a white fraction of {} (a fit of the "
      "distance deviation's autocorrelation over {} lags; core/eval/error_correlation.h). The white-noise "
      "filters understate their covariance on such an error; fuse with `--filter eskf-gm` (or `--smooth --filter "
      "eskf-gm`; with the controllers' IMUs, `--filter imu-eskf-gm`) and, in the `fusion:` options, "
      "`controller_noise: {{correlation_time_s: {}, white_fraction: {}}}` (docs/tracker_models.md).\n\n",
      fixed(c.correlation_time_s, 3), fixed(c.white_fraction, 3), c.lags_fitted, fixed(c.correlation_time_s, 3),
      fixed(std::min(c.white_fraction, 0.999), 3));
}

}  // namespace

std::string evaluation_json(const RecordingEvaluation& r) {
  nlohmann::json j;
  j["dataset"] = r.dataset;
  j["commit"] = git_commit();
  j["filter"] = r.filter;
  j["tracking_rate"] = {{"hz", r.tracking_hz}, {"source", r.tracking_rate_source}};
  j["rigidity"] = {{"distance", statistics_json(r.rigidity.distance_m, kMm, "mm")},
                   {"angle", statistics_json(r.rigidity.angle_rad, kDeg, "deg")},
                   {"rejected", r.rigidity_series.rejected},
                   {"max_gap_s", r.rigidity_max_gap_s},
                   {"max_gap_source", r.rigidity_gap_source}};
  if (!r.left_out.empty()) j["left_out"] = r.left_out;
  const ErrorCorrelation& c = r.tracker_error;
  j["tracker_error_correlation"] = {{"correlation_time_s", c.correlation_time_s},
                                    {"white_fraction", c.white_fraction},
                                    {"lag1_autocorrelation", c.lag1_autocorrelation},
                                    {"lags_fitted", c.lags_fitted},
                                    {"sample_interval_s", c.sample_interval_s}};
  if (!r.has_calibration) return j.dump(2) + "\n";
  j["camera_agreement"] = {{"translation", statistics_json(r.agreement.translation, kMm, "mm")},
                           {"rotation", statistics_json(r.agreement.rotation, kDeg, "deg")},
                           {"unmatched", r.agreement.unmatched}};
  j["images"] = {{"compared", r.samples.samples.size()}, {"rejected", r.samples.rejected}};
  if (r.has_target_pose) {
    j["optical_vs_camera1"] = pose_errors_json(r.optical_vs_camera[0]);
    j["optical_vs_camera2"] = pose_errors_json(r.optical_vs_camera[1]);
    j["optical_vs_fused"] = pose_errors_json(r.optical_vs_fused);
    j["target_pose_source"] = r.target_pose_source;
  }
  j["fused_invalid_at_images"] = r.fused_invalid_at_images;
  j["fusion_rejected"] = r.fusion_rejected;
  if (r.has_truth) {
    j["truth"] = {{"camera1", pose_errors_json(r.truth_vs_camera[0])},
                  {"camera2", pose_errors_json(r.truth_vs_camera[1])},
                  {"fused", pose_errors_json(r.truth_vs_fused)},
                  {"fused_at_tracking", pose_errors_json(r.truth_vs_fused_tracking)}};
    if (r.has_target_pose) j["truth"]["optical"] = pose_errors_json(r.truth_vs_optical);
  }
  return j.dump(2) + "\n";
}

std::string evaluation_markdown(const RecordingEvaluation& r, const std::vector<std::string>& figures,
                                const std::string& command_line) {
  std::string md = fmt::format("# Evaluation of {}\n\nMade by `{}` at commit `{}`", r.dataset, command_line,
                               git_commit());
  md += r.has_calibration ? fmt::format("; fused column: filter `{}`.\n\n", r.filter) : ".\n\n";
  md += fmt::format("Tracking rate {} Hz ({}); rigidity pairs controller-2 neighbours at most {} s apart ({}).\n\n",
                    fixed(r.tracking_hz, 3), r.tracking_rate_source, fixed(r.rigidity_max_gap_s, 6),
                    r.rigidity_gap_source);
  const RigidityStatistics& g = r.rigidity;
  md += "## Rigidity of the two controllers (the paper's Table 2)\n\n";
  md +=
      "| samples | distance mean [mm] | max dev [mm] | std [mm] | angle mean [deg] | max dev [deg] | std [deg] |\n"
      "|---|---|---|---|---|---|---|\n";
  md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n\n", g.distance_m.count, fixed(g.distance_m.mean * kMm),
                    fixed(g.distance_m.max_deviation * kMm), fixed(g.distance_m.std * kMm),
                    fixed(g.angle_rad.mean * kDeg), fixed(g.angle_rad.max_deviation * kDeg, 3),
                    fixed(g.angle_rad.std * kDeg, 3));
  long rigidity_rejected = 0;
  for (const auto& [reason, n] : r.rigidity_series.rejected) rigidity_rejected += n;
  md += fmt::format("Controller-1 samples without a controller-2 partner: {}.\n\n", rigidity_rejected);
  md += tracker_error_paragraph(r.tracker_error);
  if (!r.has_calibration) {
    md += "## Left out\n\n";
    for (const auto& [part, reason] : r.left_out) md += fmt::format("- {}: {}.\n", part, reason);
    md += "\n";
    for (const std::string& f : figures) md += fmt::format("![{}]({})\n\n", f, f);
    return md;
  }
  const handeye::CameraAgreement& a = r.agreement;
  md += "## Camera-to-camera agreement through both calibrations (the paper's Table 4)\n\n";
  md +=
      "| stamps | mean [mm] | max [mm] | max dev [mm] | std [mm] | mean [deg] | max [deg] | max dev [deg] | std [deg] "
      "|\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n\n", a.translation.count,
                    fixed(a.translation.mean * kMm), fixed(a.translation.max * kMm),
                    fixed(a.translation.max_deviation * kMm), fixed(a.translation.std * kMm),
                    fixed(a.rotation.mean * kDeg, 3), fixed(a.rotation.max * kDeg, 3),
                    fixed(a.rotation.max_deviation * kDeg, 3), fixed(a.rotation.std * kDeg, 3));
  md += fmt::format("Controller-1 stamps without controller 2: {}.\n\n", a.unmatched);
  md += "## Tracked against optical camera pose (the paper's Table 5)\n\n";
  long images_rejected = 0;
  for (const auto& [reason, n] : r.samples.rejected) images_rejected += n;
  md += fmt::format(
      "Images compared: {}; images without a usable sample: {} ({}); images where the fused pose was not valid: "
      "{}.\n\n",
      r.samples.samples.size(), images_rejected, io::counts_text(r.samples.rejected), r.fused_invalid_at_images);
  if (r.has_target_pose) {
    md += fmt::format("T_W_B from the {}.\n\n", r.target_pose_source == "chain"
                                                    ? "chain of every compared image (the calibration file has none)"
                                                    : "calibration file");
    md +=
        "| against the optical pose | images | mean [mm] | std [mm] | mean [deg] | std [deg] "
        "|\n|---|---|---|---|---|---|\n";
    md += error_row("controller 1", r.optical_vs_camera[0]);
    md += error_row("controller 2", r.optical_vs_camera[1]);
    md += error_row("fused (" + r.filter + ")", r.optical_vs_fused);
    md += "\n";
  } else {
    md += "No image to compare: no optical camera pose.\n\n";
  }
  if (r.has_truth) {
    md += "## Against the truth (simulated dataset)\n\n";
    md +=
        "| against the true camera pose | poses | mean [mm] | std [mm] | mean [deg] | std [deg] "
        "|\n|---|---|---|---|---|---|\n";
    md += error_row("controller 1, at the images", r.truth_vs_camera[0]);
    md += error_row("controller 2, at the images", r.truth_vs_camera[1]);
    md += error_row("fused, at the images", r.truth_vs_fused);
    md += error_row("fused, at every tracking stamp", r.truth_vs_fused_tracking);
    if (r.has_target_pose) md += error_row("optical, at the images", r.truth_vs_optical);
    md += "\n";
  }
  for (const std::string& f : figures) md += fmt::format("![{}]({})\n\n", f, f);
  return md;
}

io::OutputRules evaluation_output_rules(const std::vector<std::filesystem::path>& inputs) {
  io::OutputRules rules;
  rules.inputs = inputs;
  rules.dataset_subdirectory = "evaluation";
  return rules;
}

void write_evaluation(const std::filesystem::path& out_dir, const RecordingEvaluation& r, bool figures,
                      const std::string& command_line, const std::vector<std::filesystem::path>& inputs) {
  io::OutputSet set(out_dir, command_line, evaluation_output_rules(inputs));
  set.note("filter", r.filter);
  std::vector<std::string> pngs;
  if (figures) {
    pngs.push_back(plot_deviation_over_time(
        set.staging(), "rigidity.png", "controller-to-controller transform (Table 2)",
        {deviation_series("distance deviation [mm]", r.rigidity_series.t_s, r.rigidity_series.distance_m, kMm),
         deviation_series("angle deviation [deg]", r.rigidity_series.t_s, r.rigidity_series.angle_rad, kDeg)}));
    if (r.has_calibration) pngs.push_back(plot_deviation_over_time(
        set.staging(), "camera_agreement.png", "camera through controller 1 vs controller 2 (Table 4)",
        {deviation_series("translation deviation [mm]", r.agreement.t_s, r.agreement.translation_m, kMm),
         deviation_series("rotation deviation [deg]", r.agreement.t_s, r.agreement.rotation_rad, kDeg)}));
    if (r.has_target_pose && r.optical_vs_camera[0].translation.count > 1) {
      pngs.push_back(plot_deviation_over_time(set.staging(), "optical_vs_tracked.png",
                                              "tracked against optical camera pose (Table 5)",
                                              {error_series("controller 1 [mm]", r.optical_vs_camera[0], true),
                                               error_series("controller 2 [mm]", r.optical_vs_camera[1], true),
                                               error_series("fused [mm]", r.optical_vs_fused, true)}));
    }
  }
  set.write("evaluation.json", evaluation_json(r));
  set.write("evaluation.md", evaluation_markdown(r, pngs, command_line));
  set.commit();
}

}  // namespace camstick::experiments
