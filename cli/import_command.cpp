// camstick import SOURCE --out DATASET [topic options]: a recording into a dataset
// directory, so that detect, calibrate and fuse run on it unchanged. This version knows
// rosbags (drivers/ros1/bag.h); the libsurvive .rec branch is the io developer's.
#include <fmt/format.h>

#include "cli/command.h"
#include "core/errors.h"
#include "drivers/ros1/bag.h"

namespace camstick::cli {
namespace {

struct ImportArgs {
  std::string source, out, world_frame = "world", camera_topic, camera_file;
  std::vector<std::string> controller_frames, controller_topics;
};

std::array<std::string, 2> two(const std::vector<std::string>& names, const char* option) {
  if (names.size() != 2) {
    throw InputError(fmt::format("{} needs two names (controller 1, controller 2), got {}", option, names.size()));
  }
  return {names[0], names[1]};
}

void run_import(const ImportArgs& args) {
  const std::filesystem::path source(args.source);
  if (source.extension() != ".bag") {
    throw InputError(fmt::format("{}: unknown recording (expected a rosbag, *.bag)", args.source));
  }
  drivers::BagTopics topics;
  topics.world_frame = args.world_frame;
  if (!args.controller_frames.empty()) topics.controller_frames = two(args.controller_frames, "--controller-frames");
  if (!args.controller_topics.empty()) topics.controller_topics = two(args.controller_topics, "--controller-topics");
  topics.camera_topic = args.camera_topic;
  const drivers::BagImportSummary s = drivers::import_bag(source, args.out, topics, args.camera_file,
                                                                  invoked_command_line());
  std::string others;
  for (const auto& [topic, n] : s.other_messages) others += fmt::format("{}{} ({})", others.empty() ? "" : ", ", topic, n);
  fmt::print("import: {} -> {} (time origin {} ns)\n", args.source, args.out, s.time_origin_ns);
  fmt::print("controllers: {} / {} samples; refused (stamp not after the previous): {} / {}\n", s.samples[0],
             s.samples[1], s.repeated_or_older[0], s.repeated_or_older[1]);
  fmt::print("images: {} from {} ({} PNG written, {} refused: stamp not after the previous)\n", s.images,
             s.camera_topic.empty() ? "no camera topic" : s.camera_topic, s.images_written, s.images_refused);
  fmt::print("other topics, not used: {}\n", others.empty() ? "none" : others);
}

void setup_import(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* sub = app.add_subcommand("import", "A recording (rosbag) into a dataset directory");
  sub->add_option("source", args->source, "Recording: a rosbag (*.bag)")->required();
  sub->add_option("--out", args->out, "Dataset directory to write")->required();
  sub->add_option("--world-frame", args->world_frame, "tf parent of the controllers (default world; vive_ros: world_vive)");
  sub->add_option("--controller-frames", args->controller_frames, "tf child frames of controller 1 and 2")
      ->delimiter(',')->expected(2);
  sub->add_option("--controller-topics", args->controller_topics,
                  "PoseStamped / PoseWithCovarianceStamped topics of controller 1 and 2 (instead of tf)")
      ->delimiter(',')->expected(2);
  sub->add_option("--camera-topic", args->camera_topic,
                  "Image or CameraInfo topic (default /camera/image_raw, else /camera/camera_info, when present)");
  sub->add_option("--camera", args->camera_file, "camstick camera YAML (intrinsics) to put into dataset.yaml");
  sub->callback([args] { run_import(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("import", setup_import);

}  // namespace camstick::cli
