// camstick export DATASET --euroc DIR | --tum FILE: a dataset in the layouts SLAM
// benchmarks read. The ground truth exported is T_W_C at the image stamps: the valid rows
// of fused/groundtruth_per_image.csv (what `camstick fuse` computed) when present, else the
// simulated truth; the output says which.
#include <fmt/format.h>

#include "cli/command.h"
#include "core/errors.h"
#include "core/io/dataset_io.h"
#include "core/io/tum.h"
#include "drivers/formats/euroc.h"

namespace camstick::cli {
namespace {

struct ExportArgs {
  std::string dataset;
  std::string euroc;
  std::string tum;
};

void run_export(const ExportArgs& args) {
  if (args.euroc.empty() && args.tum.empty()) {
    throw InputError("export: nothing to write (expected --euroc DIR or --tum FILE)");
  }
  const Dataset dataset = io::load_dataset(args.dataset);
  std::string source;
  const Trajectory ground_truth = drivers::ground_truth_at_images(dataset, source);
  fmt::print("ground truth T_W_C at {} image stamps from {}\n", ground_truth.size(), source);
  if (!args.euroc.empty()) {
    const drivers::EurocExport e = drivers::export_euroc(dataset, ground_truth, args.euroc);
    fmt::print("euroc -> {}: {} image stamps ({} PNGs copied), {} + {} controller poses, {} ground-truth poses\n",
               args.euroc, e.images, e.images_copied, dataset.controller_1.size(), dataset.controller_2.size(),
               e.ground_truth);
  }
  if (!args.tum.empty()) {
    io::write_tum(args.tum, ground_truth,
                  fmt::format("ground truth T_W_C at the image stamps of {}, from {}", args.dataset, source));
    fmt::print("tum -> {}: {} poses\n", args.tum, ground_truth.size());
  }
}

void setup_export(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand("export", "Export a dataset as EuRoC or as TUM ground truth at the image stamps");
  sub->add_option("dataset", args->dataset, "Dataset directory")->required();
  sub->add_option("--euroc", args->euroc, "EuRoC directory to write (mav0/...)");
  sub->add_option("--tum", args->tum, "TUM file of the ground truth T_W_C at the image stamps");
  sub->callback([args] { run_export(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("export", setup_export);

}  // namespace camstick::cli
