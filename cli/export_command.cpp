// camstick export DATASET --euroc DIR | --tum FILE | --bag OUT.bag | --mcap OUT.mcap |
// --rosbag2 DIR: a dataset in the layouts SLAM benchmarks, ROS 1 and ROS 2 read (--mcap and
// --rosbag2: drivers/ros2/recording_export.h, what Foxglove and `ros2 bag play` open).
// --bag (drivers/ros1/bag.h) carries both controllers as tf and PoseStamped, the fused
// camera trajectory, the image stamps and PNG images: what `camstick import` reads back
// exactly. The ground truth exported is T_W_C at the image stamps: the valid rows of
// fused/groundtruth_per_image.csv (what `camstick fuse` computed) when present, else the
// simulated truth; the output says which.
#include <fmt/format.h>

#include <memory>

#include "cli/command.h"
#include "core/errors.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "core/io/tum.h"
#include "core/system/progress.h"
#include "drivers/formats/euroc.h"
#include "drivers/ros1/bag.h"
#include "drivers/ros2/recording_export.h"

namespace camstick::cli {
namespace {

struct ExportArgs {
  std::string dataset;
  std::string euroc;
  std::string tum;
  std::string bag;
  std::string mcap;
  std::string rosbag2;
  std::string fused;
};

/// Refuses, before any work, every output that may not be written: a --euroc directory
/// that is, holds or lies in the dataset or holds files `export` did not write; a --tum or
/// --bag path that is a directory, lies in the dataset, or is an existing file that
/// `export` did not write (a TUM file whose first line says so; a bag with /camstick/dataset).
void check_outputs(const ExportArgs& args, const std::string& kind, const io::OutputRules& euroc_rules) {
  if (!args.euroc.empty()) io::check_output_directory(args.euroc, kind, euroc_rules, "--euroc");
  if (!args.tum.empty()) {
    io::check_output_file(args.tum, "--tum", kind, {args.dataset},
                          [&](const std::filesystem::path& f) { return io::has_written_by_line(f, kind); });
  }
  if (!args.bag.empty()) io::check_output_file(args.bag, "--bag", kind, {args.dataset}, drivers::is_exported_bag);
  if (!args.mcap.empty()) io::check_output_file(args.mcap, "--mcap", kind, {args.dataset}, ros2::is_exported_mcap);
  if (!args.rosbag2.empty()) io::check_output_directory(args.rosbag2, kind, euroc_rules, "--rosbag2");
}

std::string topic_counts(const ros2::RecordingExportSummary& s) {
  std::string out;
  for (const auto& [topic, n] : s.messages) out += fmt::format("{}{} ({})", out.empty() ? "" : ", ", topic, n);
  return out;
}

/// --mcap and --rosbag2, each with its own progress (core/system/progress.h).
void export_ros2(const ExportArgs& args, const Dataset& dataset) {
  const ros2::FusedOutputs fused = ros2::read_fused_outputs(dataset, args.fused);
  const std::string fused_text =
      fmt::format("fused: {} camera poses, {} per-image rows", fused.camera.size(), fused.per_image.size());
  if (!args.mcap.empty()) {
    system::Progress meter("export " + args.mcap);
    const ros2::RecordingExportSummary s =
        ros2::export_mcap(dataset, fused, args.mcap, [&meter](double fraction) { meter.update(fraction); });
    meter.finish();
    fmt::print("mcap -> {}: {}; {}\n", args.mcap, topic_counts(s), fused_text);
  }
  if (!args.rosbag2.empty()) {
    system::Progress meter("export " + args.rosbag2);
    const ros2::RecordingExportSummary s = ros2::export_rosbag2(dataset, fused, args.rosbag2, invoked_command_line(),
                                                                [&meter](double fraction) { meter.update(fraction); });
    meter.finish();
    fmt::print("rosbag2 -> {} (sqlite3): {}; {}\n", args.rosbag2, topic_counts(s), fused_text);
  }
}

void run_export(const ExportArgs& args) {
  if (args.euroc.empty() && args.tum.empty() && args.bag.empty() && args.mcap.empty() && args.rosbag2.empty()) {
    throw InputError(
        "export: nothing to write (expected --euroc DIR, --tum FILE, --bag OUT.bag, --mcap OUT.mcap or --rosbag2 DIR)");
  }
  const std::string kind = io::output_set_kind(invoked_command_line());
  io::OutputRules euroc_rules;
  euroc_rules.inputs = {args.dataset};
  check_outputs(args, kind, euroc_rules);
  const Dataset dataset = io::load_dataset(args.dataset);
  if (!args.bag.empty()) {
    std::filesystem::path fused_path = args.fused;
    if (fused_path.empty() && std::filesystem::exists(dataset.directory / "fused/camera.tum")) {
      fused_path = dataset.directory / "fused/camera.tum";
    }
    const Trajectory fused = fused_path.empty() ? Trajectory{} : io::read_tum(fused_path);
    system::Progress meter("export " + args.bag);
    {
      const system::ScopedProgress reporting(meter);
      drivers::export_bag(dataset, fused, args.bag);
    }
    meter.finish();
    fmt::print(
        "bag -> {}: {} + {} controller samples, {} images, fused {}\n", args.bag, dataset.controller_1.size(),
        dataset.controller_2.size(), dataset.images.size(),
        fused_path.empty() ? std::string("none") : fmt::format("{} poses from {}", fused.size(), fused_path.string()));
  }
  if (!args.mcap.empty() || !args.rosbag2.empty()) export_ros2(args, dataset);
  if (args.euroc.empty() && args.tum.empty()) return;
  std::string source;
  const Trajectory ground_truth = drivers::ground_truth_at_images(dataset, source);
  fmt::print("ground truth T_W_C at {} image stamps from {}\n", ground_truth.size(), source);
  if (!args.euroc.empty()) {
    // The EuRoC directory is one output set (mav0/ whole, or the earlier one).
    io::OutputSet output(args.euroc, invoked_command_line(), euroc_rules);
    const drivers::EurocExport e = drivers::export_euroc(dataset, ground_truth, output.staging());
    output.commit();
    fmt::print("euroc -> {}: {} image stamps ({} PNGs copied), {} + {} controller poses, {} ground-truth poses\n",
               args.euroc, e.images, e.images_copied, dataset.controller_1.size(), dataset.controller_2.size(),
               e.ground_truth);
  }
  if (!args.tum.empty()) {
    io::write_tum(args.tum, ground_truth,
                  fmt::format("{}\nground truth T_W_C at the image stamps of {}, from {}", io::written_by_text(kind),
                              args.dataset, source));
    fmt::print("tum -> {}: {} poses\n", args.tum, ground_truth.size());
  }
}

void setup_export(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand(
      "export", "Export a dataset as EuRoC, as TUM ground truth at the image stamps, as a rosbag, MCAP or rosbag2");
  sub->add_option("dataset", args->dataset, "Dataset directory")->required();
  sub->add_option("--euroc", args->euroc, "EuRoC directory to write (mav0/...)");
  sub->add_option("--tum", args->tum, "TUM file of the ground truth T_W_C at the image stamps");
  sub->add_option("--bag", args->bag, "Rosbag to write (tf, pose topics, fused pose, camera stamps and images)");
  sub->add_option(
      "--mcap", args->mcap,
      "ROS 2 MCAP file to write (tf, pose topics, IMUs, CameraInfo, images, the fused pose with covariance)");
  sub->add_option("--rosbag2", args->rosbag2, "rosbag2 directory to write (sqlite3 storage, metadata.yaml), as --mcap");
  sub->add_option("--fused", args->fused,
                  "--bag, --mcap, --rosbag2: fused T_W_C trajectory (TUM; default DATASET/fused/camera.tum when "
                  "present)");
  sub->callback([args] { run_export(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("export", setup_export);

}  // namespace camstick::cli
