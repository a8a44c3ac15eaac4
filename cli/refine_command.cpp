// camstick refine DATASET --calib handeye.yaml --out refined.yaml: the hand-eye calibration
// (X_1, X_2), the target T_W_B and the camera's time offset refined from the recording's own
// target views, with the calibration as the prior (core/handeye/refine_dataset.h).
#include <fmt/format.h>

#include <optional>

#include "cli/command.h"
#include "cli/validators.h"
#include "core/errors.h"
#include "core/config/options_resolver.h"
#include "core/geometry/pose_ops.h"
#include "core/handeye/refine_dataset.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset_io.h"
#include "core/io/output_ownership.h"
#include "core/units.h"

namespace camstick::cli {
namespace {

struct RefineArgs {
  std::string dataset;
  std::string calibration;
  std::string out;
  std::string fusion_file;
  double prior_sigma_mm = 0.0, prior_sigma_deg = 0.0;
  double time_offset_sigma_ms = 0.0;
  bool fix_time_offset = false;
  bool no_imu = false;
};

std::string truth_lines(const handeye::RecordingRefinement& r, const handeye::RefinementPrior& prior,
                        const DatasetTruth& truth) {
  const auto line = [](const char* what, const Pose& reference, const Pose& before, const Pose& after) {
    const PoseError b = pose_error(reference, before), a = pose_error(reference, after);
    return fmt::format("  {}: {:.3f} mm, {:.4f} deg (calibration given: {:.3f} mm, {:.4f} deg)\n", what,
                       a.translation_m * units::kMmPerM, a.rotation_rad * units::kDegPerRad,
                       b.translation_m * units::kMmPerM, b.rotation_rad * units::kDegPerRad);
  };
  std::string text = "against the dataset's truth:\n";
  if (truth.has_handeye) {
    text += line("X_1", truth.T_H1_C, prior.T_H1_C, r.T_H1_C);
    text += line("X_2", truth.T_H2_C, prior.T_H2_C, r.T_H2_C);
  }
  if (truth.has_target) {
    const PoseError e = pose_error(truth.T_W_B, r.T_W_B);
    text += fmt::format("  T_W_B: {:.3f} mm, {:.4f} deg\n", e.translation_m * units::kMmPerM,
                        e.rotation_rad * units::kDegPerRad);
  }
  return text;
}

void run_refine(const RefineArgs& args) {
  // Refused before any work: a directory, an unwritable place, an input, or a file that
  // an earlier `refine` did not write (its first line says so).
  const std::string kind = io::output_set_kind(invoked_command_line());
  std::vector<std::filesystem::path> inputs = {args.dataset, args.calibration};
  if (!args.fusion_file.empty()) inputs.push_back(args.fusion_file);
  io::check_output_file(args.out, "--out", kind, inputs,
                        [&](const std::filesystem::path& f) { return io::has_written_by_line(f, kind); });
  const Dataset dataset = io::load_dataset(args.dataset);
  const CalibrationFile calibration = io::read_calibration(args.calibration);
  // The tracker's error model: --fusion FILE, else the dataset's scenario, else the
  // defaults, as `fuse` takes them (core/config/options_resolver.h).
  const auto [fusion, fusion_source] = config::resolve_fusion_options({args.fusion_file, {}}, dataset);
  handeye::RecordingRefinementOptions options = handeye::dataset_refinement_options(dataset, fusion, fusion_source);
  if (args.fix_time_offset) options.estimate_time_offset = false;
  if (args.time_offset_sigma_ms > 0.0) options.time_offset_prior_sigma_s = args.time_offset_sigma_ms / units::kMsPerS;
  if (args.no_imu) options.use_imu = false;
  options.validate();
  const std::optional<double> sigma_m =
      args.prior_sigma_mm > 0.0 ? std::optional<double>(args.prior_sigma_mm / units::kMmPerM) : std::nullopt;
  const std::optional<double> sigma_deg =
      args.prior_sigma_deg > 0.0 ? std::optional<double>(args.prior_sigma_deg) : std::nullopt;
  const handeye::RefinementPrior prior = handeye::refinement_prior(calibration, args.calibration, sigma_m, sigma_deg);

  const handeye::DatasetRefinement result = handeye::refine_dataset(dataset, prior, options);
  const auto& tracker = options.tracker;
  const std::string method = fmt::format(
      "refine: batch least squares over {} exposures of {} (tracker error {:.3f} mm, {:.4f} deg per axis, "
      "{}; {}), prior {}",
      result.result.exposures, args.dataset, tracker.translation_sigma_m * units::kMmPerM,
      tracker.rotation_sigma_rad * units::kDegPerRad,
      tracker.correlation_time_s > 0.0 ? fmt::format("Gauss-Markov, {} s", tracker.correlation_time_s) : "white",
      result.result.gyro_intervals > 0 ? "gyroscopes" : "no IMU", args.calibration);
  io::write_file_atomically(args.out,
                            io::written_by_line(kind) + "\n" + handeye::format_refined_file(result, method));
  std::string text = fmt::format("dataset {}: {} target observations, {} + {} controller samples, {} images; "
                                 "calibration {}; tracker error model from {}\n",
                                 args.dataset, dataset.target_in_camera.size(), dataset.controller_1.size(),
                                 dataset.controller_2.size(), dataset.images.size(), args.calibration, fusion_source);
  text += handeye::refinement_summary_text(result);
  if (dataset.truth) text += truth_lines(result.result, prior, *dataset.truth);
  text += fmt::format("wrote {}\n", args.out);
  fmt::print("{}", text);
}

void setup_refine(CLI::App& app) {
  auto args = std::make_shared<RefineArgs>();
  CLI::App* sub = app.add_subcommand(
      "refine",
      "Refine X_1, X_2, T_W_B and the camera time offset from a recording's own target views, with the calibration "
      "as the prior; writes a calibration file with covariances");
  sub->add_option("dataset", args->dataset, "Dataset directory (tracking/, vision/target_in_camera.tum)")->required();
  sub->add_option("--calib", args->calibration,
                  "Calibration YAML to start from and take as the prior (its covariance_H1_C, covariance_H2_C)")
      ->required();
  sub->add_option("--out", args->out, "Refined calibration file to write (YAML)")->required();
  sub->add_option("--fusion", args->fusion_file,
                  "YAML file with a 'fusion:' section for the tracker's error model and the gyro noise; default: the "
                  "dataset's scenario, else built-in");
  sub->add_option("--prior-sigma-mm", args->prior_sigma_mm,
                  "Per-axis prior sigma of X_1, X_2's translation (mm), for a calibration without covariances")
      ->check(positive());
  sub->add_option("--prior-sigma-deg", args->prior_sigma_deg,
                  "Per-axis prior sigma of X_1, X_2's rotation (deg), with --prior-sigma-mm")
      ->check(positive());
  sub->add_option("--time-offset-sigma-ms", args->time_offset_sigma_ms,
                  "Prior sigma of the camera time offset around the calibration's (or 0) (ms)")
      ->check(positive());
  sub->add_flag("--fix-time-offset", args->fix_time_offset, "Keep the camera time offset at the calibration's (or 0)");
  sub->add_flag("--no-imu", args->no_imu, "Do not use the dataset's gyroscopes");
  sub->callback([args] { run_refine(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("refine", setup_refine);

}  // namespace camstick::cli
