// camstick export DATASET --euroc DIR | --tum FILE | --bag OUT.bag: a dataset in the
// layouts SLAM benchmarks and ROS read. --bag (drivers/ros1/bag.h) carries both controllers
// as tf and PoseStamped, the fused camera trajectory, the image stamps and PNG images: what
// `camstick import` reads back exactly. The ground truth exported is T_W_C at the image stamps: the valid rows
// of fused/groundtruth_per_image.csv (what `camstick fuse` computed) when present, else the
// simulated truth; the output says which.
#include <fmt/format.h>

#include "cli/command.h"
#include "core/errors.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "core/io/tum.h"
#include "drivers/formats/euroc.h"
#include "drivers/ros1/bag.h"

namespace camstick::cli {
namespace {

struct ExportArgs {
  std::string dataset;
  std::string euroc;
  std::string tum;
  std::string bag;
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
}

void run_export(const ExportArgs& args) {
  if (args.euroc.empty() && args.tum.empty() && args.bag.empty()) {
    throw InputError("export: nothing to write (expected --euroc DIR, --tum FILE or --bag OUT.bag)");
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
    drivers::export_bag(dataset, fused, args.bag);
    fmt::print("bag -> {}: {} + {} controller samples, {} images, fused {}\n", args.bag, dataset.controller_1.size(),
               dataset.controller_2.size(), dataset.images.size(),
               fused_path.empty() ? std::string("none") : fmt::format("{} poses from {}", fused.size(), fused_path.string()));
    if (args.euroc.empty() && args.tum.empty()) return;
  }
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
                  fmt::format("{}\nground truth T_W_C at the image stamps of {}, from {}",
                              io::written_by_text(kind), args.dataset, source));
    fmt::print("tum -> {}: {} poses\n", args.tum, ground_truth.size());
  }
}

void setup_export(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand("export", "Export a dataset as EuRoC, as TUM ground truth at the image stamps, or as a rosbag");
  sub->add_option("dataset", args->dataset, "Dataset directory")->required();
  sub->add_option("--euroc", args->euroc, "EuRoC directory to write (mav0/...)");
  sub->add_option("--tum", args->tum, "TUM file of the ground truth T_W_C at the image stamps");
  sub->add_option("--bag", args->bag, "Rosbag to write (tf, pose topics, fused pose, camera stamps and images)");
  sub->add_option("--fused", args->fused,
                  "--bag: fused T_W_C trajectory (TUM; default DATASET/fused/camera.tum when present)");
  sub->callback([args] { run_export(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("export", setup_export);

}  // namespace camstick::cli
