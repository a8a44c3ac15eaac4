// camstick evaluate DATASET [--calib handeye.yaml] [--out DIR] [--filter NAME] [--rigidity-gap S]
// [--no-figures]: the paper's real-data analysis on any recording (rigidity of the
// controllers; with a calibration also the camera agreement through both calibrations and
// tracked against optical camera pose; against the truth too when the dataset has one), as
// evaluation.md, evaluation.json and figures.
#include <fmt/format.h>

#include <optional>

#include "cli/command.h"
#include "core/config/options_resolver.h"
#include "core/fusion/filter_registry.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset_io.h"
#include "core/units.h"
#include "experiments/evaluate_recording.h"

namespace camstick::cli {
namespace {

struct EvaluateArgs {
  std::string dataset;
  std::string calibration;
  std::string out;
  std::string filter = fusion::kBestFilter;
  double rigidity_gap_s = 0.0;
  bool no_figures = false;
};

void run_evaluate(const EvaluateArgs& args) {
  const Dataset dataset = io::load_dataset(args.dataset);
  std::optional<CalibrationFile> calibration;
  if (!args.calibration.empty()) calibration = io::read_calibration(args.calibration);
  fusion::filter_descriptor(args.filter);  // an unknown name is bad input before any work
  const std::filesystem::path out =
      args.out.empty() ? dataset.directory / "evaluation" : std::filesystem::path(args.out);
  std::vector<std::filesystem::path> inputs = {args.dataset};
  if (!args.calibration.empty()) inputs.push_back(args.calibration);  // --calib is optional
  io::check_output_directory(out, io::output_set_kind(invoked_command_line()),
                             experiments::evaluation_output_rules(inputs));
  experiments::EvaluateSettings settings;
  settings.filter = args.filter;
  settings.rigidity_max_gap_s = args.rigidity_gap_s;
  // The options of the dataset's embedded scenario, else the defaults.
  const experiments::RecordingEvaluation r =
      experiments::evaluate_recording(dataset, calibration, config::resolve_fusion_options({}, dataset).options,
                                      config::resolve_calibration_options({}, dataset).options.samples, settings);
  experiments::write_evaluation(out, r, !args.no_figures, invoked_command_line(), inputs);
  constexpr double kMm = units::kMmPerM, kDeg = units::kDegPerRad;
  fmt::print("evaluate: dataset {}, calibration {}{}\n", args.dataset,
             args.calibration.empty() ? "none" : args.calibration, r.has_calibration ? ", fused with " + r.filter : "");
  fmt::print("tracking rate {:.3f} Hz ({}); rigidity gap {:.6f} s ({})\n", r.tracking_hz, r.tracking_rate_source,
             r.rigidity_max_gap_s, r.rigidity_gap_source);
  fmt::print("rigidity: distance {:.2f} mm (std {:.2f}), angle {:.2f} deg (std {:.3f}) over {} samples\n",
             r.rigidity.distance_m.mean * kMm, r.rigidity.distance_m.std * kMm, r.rigidity.angle_rad.mean * kDeg,
             r.rigidity.angle_rad.std * kDeg, r.rigidity.distance_m.count);
  for (const auto& [part, reason] : r.left_out) fmt::print("left out: {}: {}\n", part, reason);
  if (!r.has_calibration) {
    fmt::print("-> {}\n", out.string());
    return;
  }
  fmt::print("camera agreement: {:.2f} mm / {:.3f} deg mean over {} stamps\n", r.agreement.translation.mean * kMm,
             r.agreement.rotation.mean * kDeg, r.agreement.translation.count);
  if (r.has_target_pose) {
    fmt::print(
        "optical vs tracked over {} images (T_W_B from the {}): controller 1 {:.2f} mm, controller 2 {:.2f} mm, "
        "fused {:.2f} mm\n",
        r.samples.samples.size(), r.target_pose_source, r.optical_vs_camera[0].translation.mean * kMm,
        r.optical_vs_camera[1].translation.mean * kMm, r.optical_vs_fused.translation.mean * kMm);
  } else {
    fmt::print("optical vs tracked: skipped, no image with a target pose\n");
  }
  if (r.has_truth) {
    fmt::print("truth: fused {:.3f} mm / {:.4f} deg mean at the tracking stamps\n",
               r.truth_vs_fused_tracking.translation.mean * kMm, r.truth_vs_fused_tracking.rotation.mean * kDeg);
  }
  fmt::print("-> {}\n", out.string());
}

void setup_evaluate(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* sub = app.add_subcommand(
      "evaluate", "The paper's real-data analysis of a recording: rigidity, camera agreement, tracked vs optical pose");
  sub->add_option("dataset", args->dataset, "Dataset directory")->required();
  sub->add_option("--calib", args->calibration,
                  "Hand-eye calibration YAML (T_H1_C, T_H2_C, T_W_B for Table 5); without it only Table 2 (rigidity), "
                  "which needs none");
  sub->add_option("--rigidity-gap", args->rigidity_gap_s,
                  "Table 2: largest gap (s) between the controller-2 samples around a controller-1 stamp (default 1.5 "
                  "tracking periods; the rate from dataset.yaml, else from the median stamp interval)")
      ->check(CLI::Range(1e-9, 1e9));
  sub->add_option("--out", args->out, "Output directory (default DATASET/evaluation)");
  sub->add_option("--filter", args->filter,
                  fmt::format("Filter of the fused column: {} (default {})", fmt::join(fusion::filter_names(), ", "),
                              fusion::kBestFilter));
  sub->add_flag("--no-figures", args->no_figures, "Skip the PNG figures (no python3/matplotlib needed)");
  sub->callback([args] { run_evaluate(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("evaluate", setup_evaluate);

}  // namespace camstick::cli
