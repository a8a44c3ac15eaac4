// camstick detect DATASET: T_C_B from the dataset's images (ArUco target pipeline).
#include <fmt/format.h>

#include <algorithm>

#include "cli/command.h"
#include "cli/validators.h"
#include "core/errors.h"
#include "core/io/counts_text.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "core/io/vision_files.h"
#include "core/io/yaml_map.h"
#include "core/vision/dataset_detection.h"
#include "core/vision/target_yaml.h"
#include "render/render_options.h"

namespace camstick::cli {
namespace {

struct DetectArgs {
  std::string dataset;
  std::string target;
  std::string encoding;
  bool refine_target = false;
  int min_markers = 2;
};

void setup_detect(CLI::App& app) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* sub =
      app.add_subcommand("detect",
                         "Detect the three-marker target in a dataset's images and write vision/target_in_camera.tum, "
                         "its covariances and vision/detection.yaml");
  sub->add_option("dataset", args->dataset, "Dataset directory")->required();
  sub->add_option("--target", args->target,
                  "Target YAML (core/vision/target_yaml.h); default: the target: section of the dataset's scenario");
  sub->add_option("--encoding", args->encoding,
                  "Pixel encoding, linear or srgb; default: the scenario's render.sensor.encoding, else linear")
      ->check(CLI::IsMember({"linear", "srgb"}));
  sub->add_flag("--refine-target", args->refine_target,
                "Refine the markers' relative poses over the images first (writes vision/target_refined.yaml)");
  sub->add_option("--min-markers", args->min_markers, "Fewer markers in an image: no pose (counted)")
      ->check(positive());
  sub->callback([args] {
    const std::filesystem::path dir(args->dataset);
    const Dataset dataset = io::load_dataset(dir);
    if (!dataset.metadata.camera) {
      throw InputError((dir / "dataset.yaml").string() + ": no 'camera' key (expected the camera intrinsics)");
    }
    // A simulated dataset carries its target and sensor encoding in the embedded scenario.
    const auto& scenario = dataset.metadata.scenario;
    vision::TargetModel target;
    if (!args->target.empty()) {
      target = vision::read_target(io::YamlMap::load_file(args->target));
    } else if (scenario) {
      target = vision::read_target_section(scenario->section("target"), scenario->source);
    } else {
      throw InputError(dir.string() + ": a recorded dataset needs --target FILE (expected the target description)");
    }
    std::string encoding = args->encoding;
    if (encoding.empty()) {
      encoding = scenario ? render::read_render_options(scenario->section("render"), scenario->source).sensor.encoding
                          : "linear";
    }
    vision::DatasetDetectionOptions options;
    options.detection.edges.srgb_input = encoding == "srgb";
    options.detection.board.min_markers = args->min_markers;
    options.refine_target = args->refine_target;
    // vision/ is one output set: the poses, their covariances and the counts appear together.
    // It may hold a simulation's oracle poses (a plain directory): the update replaces
    // detect's own files, a refined target of an earlier run included, and keeps the rest.
    io::OutputRules rules;
    rules.existing = io::ExistingDirectory::update;
    rules.dataset_subdirectory = "vision";
    rules.inputs = {dir / "dataset.yaml", dir / "images" / "images.csv"};
    if (!args->target.empty()) rules.inputs.push_back(args->target);
    io::OutputSet output(dir / "vision", invoked_command_line(), rules);
    output.keep_existing([](const std::string& relative) {
      const std::vector<std::string>& written = io::vision_file_names();
      return std::find(written.begin(), written.end(), relative) == written.end();
    });
    const vision::DatasetDetectionReport report =
        vision::detect_dataset(dataset, target, *dataset.metadata.camera, options);
    io::write_vision_files(report.files, output.staging());
    output.commit();
    fmt::print("{}: target pose in {} of {} images (corner RMS median {:.3f} px); skipped: {}\n", args->dataset,
               report.detected, report.images, report.corner_rms_px.median, io::counts_text(report.skipped));
    if (report.refinement) {
      fmt::print("target refined over {} images: corner RMS {:.3f} px -> {:.3f} px (vision/target_refined.yaml)\n",
                 report.refinement->images_used, report.refinement->rms_px_before, report.refinement->rms_px_after);
    }
  });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("detect", setup_detect);

}  // namespace camstick::cli
