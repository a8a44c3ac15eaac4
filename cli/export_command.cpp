// camstick export DATASET --bag OUT.bag [--fused FILE]: a dataset as a rosbag
// (drivers/ros1/bag.h): both controllers as tf and PoseStamped, the fused camera
// trajectory, the image stamps (and PNG images) — what `camstick import` reads back
// exactly. The --euroc and --tum branches are the io developer's.
#include <fmt/format.h>

#include "cli/command.h"
#include "core/errors.h"
#include "core/io/tum.h"
#include "drivers/ros1/bag.h"

namespace camstick::cli {
namespace {

struct ExportArgs {
  std::string dataset, bag, fused;
};

void run_export(const ExportArgs& args) {
  if (args.bag.empty()) throw InputError("export: nothing to write (expected --bag OUT.bag)");
  const Dataset dataset = io::load_dataset(args.dataset);
  std::filesystem::path fused_path = args.fused;
  if (fused_path.empty() && std::filesystem::exists(dataset.directory / "fused/camera.tum")) {
    fused_path = dataset.directory / "fused/camera.tum";
  }
  const Trajectory fused = fused_path.empty() ? Trajectory{} : io::read_tum(fused_path);
  drivers::export_bag(dataset, fused, args.bag);
  fmt::print("export: {} -> {} ({} + {} controller samples, {} images, fused {})\n", args.dataset, args.bag,
             dataset.controller_1.size(), dataset.controller_2.size(), dataset.images.size(),
             fused_path.empty() ? std::string("none") : fmt::format("{} poses from {}", fused.size(), fused_path.string()));
}

void setup_export(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand("export", "A dataset directory as a rosbag");
  sub->add_option("dataset", args->dataset, "Dataset directory")->required();
  sub->add_option("--bag", args->bag, "Rosbag to write (tf, pose topics, fused pose, camera stamps and images)");
  sub->add_option("--fused", args->fused, "Fused T_W_C trajectory (TUM; default DATASET/fused/camera.tum when present)");
  sub->callback([args] { run_export(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("export", setup_export);

}  // namespace camstick::cli
