// camstick calibrate DATASET --out handeye.yaml: the hand-eye calibration of a dataset
// directory (simulated or recorded) with the paper's procedure and the joint refinement.
#include <fmt/format.h>

#include <cmath>

#include "cli/command.h"
#include "cli/set_option.h"
#include "cli/validators.h"
#include "core/config/options_resolver.h"
#include "core/errors.h"
#include "core/geometry/pose_ops.h"
#include "core/handeye/calibrate_dataset.h"
#include "core/handeye/calibration_output.h"
#include "core/handeye/options.h"
#include "core/handeye/solver.h"
#include "core/io/dataset_io.h"
#include "core/io/output_ownership.h"
#include "core/io/yaml_map.h"
#include "core/units.h"

namespace camstick::cli {
namespace {

struct CalibrateArgs {
  std::string dataset;
  std::string out;
  std::string scenario;
  std::string solver;
  int sets = 0;
  int set_size = 0;
  std::string selection;
  long long selection_seed = -1;
  double max_gap_s = 0.0;
  double min_pair_rotation_deg = -1.0;
  bool no_joint = false;
  std::string robust_loss;
  std::vector<std::string> overrides;
};

/// --scenario FILE, else the dataset's embedded scenario, else the defaults; then --set;
/// then the options of the command line. `source` says where the first ones came from.
handeye::CalibrationOptions options_from(const CalibrateArgs& args, const Dataset& dataset, std::string& source) {
  config::ResolvedOptions<handeye::CalibrationOptions> resolved =
      config::resolve_calibration_options({args.scenario, config::parse_overrides(args.overrides)}, dataset);
  source = resolved.source;
  handeye::CalibrationOptions& o = resolved.options;
  if (!args.solver.empty()) o.solver = args.solver;
  if (args.sets > 0) o.set_count = args.sets;
  if (args.set_size > 0) o.set_size = args.set_size;
  if (!args.selection.empty()) {
    o.set_selection = args.selection == "random"       ? handeye::SetSelection::kRandom
                      : args.selection == "contiguous" ? handeye::SetSelection::kContiguous
                                                       : handeye::SetSelection::kInterleaved;
  }
  if (args.selection_seed >= 0) o.selection_seed = static_cast<std::uint64_t>(args.selection_seed);
  if (args.max_gap_s > 0.0) o.samples.max_tracking_gap_s = args.max_gap_s;
  if (args.min_pair_rotation_deg >= 0.0) o.motion.min_pair_rotation_deg = args.min_pair_rotation_deg;
  if (args.no_joint) o.joint_refinement = false;
  if (!args.robust_loss.empty()) o.joint.robust_loss = args.robust_loss;
  o.validate();
  return o;
}

std::string truth_lines(const handeye::HandEyeCalibration& c, const DatasetTruth& truth) {
  constexpr double kDeg = units::kDegPerRad;
  const auto line = [&](const char* what, const Pose& reference, const Pose& estimate) {
    const PoseError e = pose_error(reference, estimate);
    return fmt::format("  {}: {:.3f} mm, {:.4f} deg\n", what, e.translation_m * 1e3, e.rotation_rad * kDeg);
  };
  std::string text = "against the dataset's truth:\n";
  text += line("combined X_1", truth.T_H1_C, c.controllers[0].combined.T);
  text += line("combined X_2", truth.T_H2_C, c.controllers[1].combined.T);
  if (c.joint) {
    text += line("joint X_1", truth.T_H1_C, c.joint->T_H1_C);
    text += line("joint X_2", truth.T_H2_C, c.joint->T_H2_C);
    text += line("joint T_W_B", truth.T_W_B, c.joint->T_W_B);
  }
  return text;
}

void setup_calibrate(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* sub = app.add_subcommand(
      "calibrate", "Hand-eye calibration of a dataset: X_1 = T_H1_C, X_2 = T_H2_C and T_W_B, with covariances");
  sub->add_option("dataset", args->dataset, "Dataset directory (tracking/, vision/target_in_camera.tum)")->required();
  sub->add_option("--out", args->out, "Calibration file to write (YAML)")->required();
  sub->add_option("--scenario", args->scenario,
                  "Take the options from this scenario's calibration: section (default: the dataset's own)");
  const auto& names = handeye::solver_names();
  sub->add_option("--solver", args->solver, "Solver per set")->check(CLI::IsMember(names));
  sub->add_option("--sets", args->sets, "Number of sets N")->check(positive());
  sub->add_option("--set-size", args->set_size, "Samples per set M")->check(positive());
  sub->add_option("--selection", args->selection, "How sets are drawn")
      ->check(CLI::IsMember({"interleaved", "contiguous", "random"}));
  sub->add_option("--selection-seed", args->selection_seed, "Seed of random sets")->check(non_negative());
  sub->add_option("--max-gap", args->max_gap_s, "Largest gap between tracking samples around an image (s)")
      ->check(positive());
  sub->add_option("--min-pair-rotation", args->min_pair_rotation_deg, "Drop motion pairs rotating less than this (deg)")
      ->check(non_negative());
  sub->add_flag("--no-joint", args->no_joint, "Skip the joint refinement (write the combination)");
  sub->add_option("--robust-loss", args->robust_loss, "Loss of the joint refinement")
      ->check(CLI::IsMember({"huber", "cauchy", "none"}));
  add_set_option(sub, args->overrides);
  sub->callback([args] {
    // Refused before any work: a directory, an unwritable place, an input, or a file that
    // an earlier `calibrate` did not write (its first line says so).
    const std::string kind = io::output_set_kind(invoked_command_line());
    std::vector<std::filesystem::path> inputs = {args->dataset};
    if (!args->scenario.empty()) inputs.push_back(args->scenario);
    io::check_output_file(args->out, "--out", kind, inputs,
                          [&](const std::filesystem::path& f) { return io::has_written_by_line(f, kind); });
    const Dataset dataset = io::load_dataset(args->dataset);
    std::string source;
    const handeye::CalibrationOptions options = options_from(*args, dataset, source);
    const handeye::DatasetCalibration result = handeye::calibrate_dataset(dataset, options);
    handeye::write_handeye_file(args->out, io::written_by_line(kind), result.calibration, result.samples,
                                result.agreement);
    std::string text = fmt::format(
        "dataset {}: {} target observations, {} + {} controller samples; calibration options from {}\n", args->dataset,
        dataset.target_in_camera.size(), dataset.controller_1.size(), dataset.controller_2.size(), source);
    text += handeye::summary_text(result.calibration, result.samples, result.agreement);
    if (dataset.truth) text += truth_lines(result.calibration, *dataset.truth);
    text += fmt::format("wrote {}\n", args->out);
    fmt::print("{}", text);
  });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("calibrate", setup_calibrate);

}  // namespace camstick::cli
