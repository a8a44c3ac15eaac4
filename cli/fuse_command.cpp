// camstick fuse DATASET --calib handeye.yaml [--filter NAME] [--smooth] [--out DIR]
// [--fusion FILE]: the fused camera trajectory (TUM) and the ground truth per image
// (groundtruth_per_image.csv), with a summary of every rejected sample by reason.
#include <fmt/format.h>

#include "cli/command.h"
#include "cli/set_option.h"
#include "core/config/options_resolver.h"
#include "core/errors.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/rts_smoother.h"
#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "core/io/counts_text.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "core/io/tum.h"
#include "core/io/yaml_map.h"
#include "core/system/progress.h"
#include "core/version.h"

namespace camstick::cli {
namespace {

struct FuseArgs {
  std::string dataset;
  std::string calibration;
  std::string filter = fusion::kBestFilter;
  bool smooth = false;
  std::string out;
  std::string fusion_file;
  std::vector<std::string> overrides;
};

std::string counts(const fusion::FusionCounters& c) {
  return fmt::format("received {}, accepted {}, not used {}, rejected {} ({}), re-initialisations {}, divergences {}",
                     c.received, c.accepted, c.not_used, c.total_rejected(), io::counts_text(c.rejected_by_reason()),
                     c.reinitializations, c.divergences);
}

void run_fuse(const FuseArgs& args) {
  Dataset dataset = io::load_dataset(args.dataset);
  const CalibrationFile calibration = io::read_calibration(args.calibration);
  // A calibration with the camera's time offset d (camstick refine): an image stamped t was
  // exposed at t - d, where the fusion answers; the files keep the images' own stamps.
  const std::vector<ImageStamp> image_stamps = dataset.images;
  const double time_offset_s = calibration.camera_time_offset_s.value_or(0.0);
  for (ImageStamp& image : dataset.images) image.t_s -= time_offset_s;
  // --fusion FILE, else the dataset's embedded scenario, else the defaults; then --set.
  const auto [options, source] =
      config::resolve_fusion_options({args.fusion_file, config::parse_overrides(args.overrides)}, dataset);
  const std::filesystem::path out = args.out.empty() ? dataset.directory / "fused" : std::filesystem::path(args.out);
  // Refuses, before any work, an --out that is, holds or lies in an input (DATASET/fused
  // aside) or holds files `fuse` did not write.
  io::OutputRules rules;
  rules.dataset_subdirectory = "fused";
  rules.inputs = {args.dataset, args.calibration};
  if (!args.fusion_file.empty()) rules.inputs.push_back(args.fusion_file);
  io::OutputSet output(out, invoked_command_line(), rules);
  system::Progress progress(fmt::format("fuse{} {}", args.smooth ? " --smooth" : "", args.dataset));
  const fusion::DatasetFusion result = [&] {
    const system::ScopedProgress reporting(progress);
    return fusion::fuse_dataset(dataset, calibration, options, args.filter, args.smooth, args.calibration);
  }();
  progress.finish();
  const Trajectory trajectory = fusion::valid_trajectory(result.at_tracking);
  // Both files appear together or not at all (core/io/output_set.h), with a manifest that
  // names this command, the commit and the hashes of dataset, calibration and options.
  output.note("filter", result.filter);
  output.note("pose_stream", result.pose_source);
  output.note("options_from", source);
  // Every filter is gated, by itself or by the shared driver; a disabled gate is said.
  const std::string gating = options.eskf.gate_probability >= 1.0
                                 ? "none: UNGATED (eskf.gate_probability is 1)"
                                 : fmt::format("chi-square(6) at {} by {}", options.eskf.gate_probability,
                                               fusion::filter_descriptor(args.filter).gates_itself
                                                   ? "the filter"
                                                   : "the fusion driver (the filter has no gate of its own)");
  output.note("gating", gating);
  // The covariance is as honest as the filter's model of the tracker (docs/valid_pose.md).
  output.note("tracker_error_model", fusion::tracker_error_model(args.filter, options));
  io::write_tum(output.path("camera.tum"), trajectory,
                fmt::format("fused T_W_C ({}) by '{}' at commit {}, dataset {}, calibration {}", result.filter,
                            invoked_command_line(), git_commit(), args.dataset, args.calibration));
  if (calibration.camera_time_offset_s) output.note("camera_time_offset_s", fmt::format("{}", time_offset_s));
  output.write("groundtruth_per_image.csv", fusion::format_groundtruth_csv(image_stamps, result.at_images));
  output.commit();
  long valid_images = 0;
  for (const fusion::CameraEstimate& e : result.at_images) valid_images += e.valid ? 1 : 0;
  fmt::print("fuse: dataset {}, filter {}, calibration {}, options from {}\n", args.dataset, result.filter,
             args.calibration, source);
  fmt::print("samples ({}): {}\n", result.pose_source, counts(result.counters));
  if (result.imu_received > 0) {
    fmt::print("IMU samples: received {}, used {}, not used {}\n", result.imu_received,
               result.imu_received - result.imu_not_used, result.imu_not_used);
  }
  fmt::print("gating: {}\n", gating);
  if (calibration.camera_time_offset_s) {
    fmt::print("camera time offset: {:.3f} ms from {}: each image fused at its exposure, stamp - offset\n",
               time_offset_s * 1e3, args.calibration);
  }
  if (const std::string warning = fusion::correlated_error_warning(args.filter, options); !warning.empty()) {
    fmt::print(stderr, "camstick: warning: {}\n", warning);
  }
  fmt::print("trajectory: {} of {} tracking stamps valid -> {}\n", trajectory.size(), result.at_tracking.size(),
             (out / "camera.tum").string());
  fmt::print("images: {} of {} valid -> {}\n", valid_images, dataset.images.size(),
             (out / "groundtruth_per_image.csv").string());
  // A simulated dataset knows the truth at the exposures: say how good the result is.
  if (dataset.truth && dataset.truth->camera_at_images.size() == dataset.images.size() && valid_images > 0) {
    double sum_t = 0.0, sum_r = 0.0;
    for (size_t k = 0; k < dataset.images.size(); ++k) {
      if (!result.at_images[k].valid) continue;
      const PoseError e = pose_error(dataset.truth->camera_at_images[k].pose, result.at_images[k].T_W_C);
      sum_t += e.translation_m;
      sum_r += e.rotation_rad;
    }
    fmt::print("truth (simulated dataset): mean error at the images {:.3f} mm, {:.4f} deg\n",
               1e3 * sum_t / valid_images, 180.0 / M_PI * sum_r / valid_images);
  }
}

void setup_fuse(CLI::App& app) {
  auto args = std::make_shared<FuseArgs>();
  CLI::App* sub = app.add_subcommand(
      "fuse", "Fuse both controllers into the camera pose: fused trajectory (TUM) and ground truth per image (CSV)");
  sub->add_option("dataset", args->dataset, "Dataset directory")->required();
  sub->add_option(
         "--calib", args->calibration,
         "Hand-eye calibration YAML (T_H1_C, T_H2_C; a simulated dataset's truth/handeye.yaml is the perfect one)")
      ->required();
  sub->add_option("--filter", args->filter,
                  fmt::format("Filter: {} (default {})", fmt::join(fusion::filter_names(), ", "), fusion::kBestFilter));
  sub->add_flag("--smooth", args->smooth,
                fmt::format("Offline RTS smoother over the filter, {} (uses the future)",
                            fmt::join(fusion::smoothable_filters(), " or ")));
  sub->add_option("--out", args->out, "Output directory (default DATASET/fused)");
  sub->add_option(
      "--fusion", args->fusion_file,
      "YAML file with a 'fusion:' section (e.g. a scenario); default: the dataset's scenario, else built-in");
  add_set_option(sub, args->overrides);
  sub->callback([args] { run_fuse(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("fuse", setup_fuse);

}  // namespace camstick::cli
