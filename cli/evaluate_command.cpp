// camstick evaluate DATASET --calib handeye.yaml [--out DIR] [--filter NAME] [--no-figures]:
// the paper's real-data analysis on any recording (rigidity of the controllers, camera
// agreement through both calibrations, tracked against optical camera pose; against the
// truth too on a simulated dataset), as evaluation.md, evaluation.json and figures.
#include <fmt/format.h>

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
  bool no_figures = false;
};

void run_evaluate(const EvaluateArgs& args) {
  const Dataset dataset = io::load_dataset(args.dataset);
  const CalibrationFile calibration = io::read_calibration(args.calibration);
  fusion::filter_descriptor(args.filter);  // an unknown name is bad input before any work
  const std::filesystem::path out =
      args.out.empty() ? dataset.directory / "evaluation" : std::filesystem::path(args.out);
  const std::vector<std::filesystem::path> inputs = {args.dataset, args.calibration};
  io::check_output_directory(out, io::output_set_kind(invoked_command_line()),
                             experiments::evaluation_output_rules(inputs));
  experiments::EvaluateSettings settings;
  settings.filter = args.filter;
  // The options of the dataset's embedded scenario, else the defaults.
  const experiments::RecordingEvaluation r =
      experiments::evaluate_recording(dataset, calibration, config::resolve_fusion_options({}, dataset).options,
                                      config::resolve_calibration_options({}, dataset).options.samples, settings);
  experiments::write_evaluation(out, r, !args.no_figures, invoked_command_line(), inputs);
  constexpr double kMm = units::kMmPerM, kDeg = units::kDegPerRad;
  fmt::print("evaluate: dataset {}, calibration {}, fused with {}\n", args.dataset, args.calibration, r.filter);
  fmt::print("rigidity: distance {:.2f} mm (std {:.2f}), angle {:.2f} deg (std {:.3f}) over {} samples\n",
             r.rigidity.distance_m.mean * kMm, r.rigidity.distance_m.std * kMm, r.rigidity.angle_rad.mean * kDeg,
             r.rigidity.angle_rad.std * kDeg, r.rigidity.distance_m.count);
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
  sub->add_option("--calib", args->calibration, "Hand-eye calibration YAML (T_H1_C, T_H2_C, T_W_B for Table 5)")
      ->required();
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
