// camstick render DATASET: the images of a simulated dataset from its true camera poses.
#include <fmt/format.h>

#include <cstdio>

#include "cli/command.h"
#include "cli/validators.h"
#include "core/io/output_set.h"
#include "render/dataset_render.h"

namespace camstick::cli {
namespace {

struct RenderArgs {
  std::string dataset;
  long limit = 0;
  bool quiet = false;
};

void setup_render(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render a simulated dataset's images (images/*.png) from truth/camera_at_images.tum, as the "
                "target: and render: sections of its scenario describe the scene");
  sub->add_option("dataset", args->dataset, "Dataset directory (from camstick simulate)")->required();
  sub->add_option("--limit", args->limit, "Render only the first N images")->check(non_negative());
  sub->add_flag("--quiet", args->quiet, "No progress lines");
  sub->callback([args] {
    render::DatasetRenderOptions options;
    options.limit = args->limit;
    if (!args->quiet) {
      options.progress = [](long done, long count) {
        if (done % 100 == 0 || done == count) std::fprintf(stderr, "rendered %ld/%ld\n", done, count);
      };
    }
    // images/ is one output set: every rendered image appears at once, beside images.csv
    // and any image not rendered this time (--limit), which the update keeps.
    const std::filesystem::path dataset(args->dataset);
    io::OutputRules rules;
    rules.existing = io::ExistingDirectory::update;
    rules.dataset_subdirectory = "images";
    rules.inputs = {dataset / "dataset.yaml", dataset / "truth" / "camera_at_images.tum"};
    io::OutputSet output(dataset / "images", invoked_command_line(), rules);
    const render::DatasetRenderReport report = render::render_dataset(dataset, options, output.staging());
    output.commit();
    fmt::print("{}: {} images rendered, target in view in {}\n", args->dataset, report.images, report.target_in_view);
  });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("render", setup_render);

}  // namespace camstick::cli
