// camstick import SOURCE --out DATASET [--objects WM0,WM1] [--camera INTRINSICS]: a
// recording made elsewhere as a dataset directory (through core/io/dataset_io), so that
// detect, calibrate and fuse run on it unchanged. The source decides the reader:
//   *.rec, *.rec.gz   libsurvive recording (drivers/formats/libsurvive_recording.h)
//   DIR with mav0/    EuRoC layout written by `camstick export --euroc`
//   *.bag             rosbag: controllers from tf or pose topics, camera topic stamps and
//                     images (drivers/ros1/bag.h)
//   *.mcap, *.db3,    ROS 2 recording (MCAP, rosbag2 sqlite3, a rosbag2 directory):
//   rosbag2 DIR       controllers from tf or pose topics, IMUs, camera stamps, images and
//                     intrinsics (drivers/ros2/recording_import.h)
// --preset NAME --trackers SERIAL1,SERIAL2 names the topics and frames of a tracking
// driver (drivers/tf/tracker_presets.h), for ROS 1 and ROS 2 recordings alike.
#include <fmt/format.h>

#include <memory>

#include "cli/command.h"
#include "core/errors.h"
#include "core/io/counts_text.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "core/system/progress.h"
#include "core/version.h"
#include "drivers/formats/camera_intrinsics.h"
#include "drivers/formats/euroc.h"
#include "drivers/formats/libsurvive_recording.h"
#include "drivers/ros1/bag.h"
#include "drivers/ros2/recording_import.h"
#include "drivers/tf/tracker_presets.h"

namespace camstick::cli {
namespace {

struct ImportArgs {
  std::string source;
  std::string out;
  std::vector<std::string> objects = {"WM0", "WM1"};
  std::string camera;
  std::string camera_name = "cam0";
  double max_incidence_deg = 90.0;
  // rosbag topics
  std::string world_frame = "world", camera_topic;
  bool world_frame_given = false;
  std::vector<std::string> controller_frames, controller_topics;
  std::string preset;
  std::vector<std::string> trackers;
  // ROS 2
  std::vector<std::string> imu_topics;
  std::string camera_info_topic;
};

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

Dataset import_libsurvive(const ImportArgs& args) {
  if (args.objects.size() != 2) {
    throw InputError(fmt::format("--objects {}: {} names (expected two, e.g. WM0,WM1)", fmt::join(args.objects, ","),
                                 args.objects.size()));
  }
  if (args.objects[0] == args.objects[1]) {
    throw InputError(
        fmt::format("--objects {},{}: {} named twice (expected two different objects, one per "
                    "controller, e.g. WM0,WM1)",
                    args.objects[0], args.objects[1], args.objects[0]));
  }
  const drivers::LibsurviveImport recording =
      drivers::read_libsurvive_recording(args.source, {args.objects[0], args.objects[1]});
  Dataset d;
  d.metadata.source = "libsurvive";
  d.controller_1 = recording.controllers[0];
  d.controller_2 = recording.controllers[1];
  long skipped = 0;
  for (const auto& [kind, count] : recording.skipped) skipped += count;
  const std::string kinds = io::counts_text(recording.skipped);
  d.metadata.provenance = {
      {"recording", args.source},
      {"objects", fmt::format("controller_1={} ({} lines), controller_2={} ({} lines)", args.objects[0],
                              recording.line_kinds[0], args.objects[1], recording.line_kinds[1])},
      {"lines", std::to_string(recording.lines)},
      {"lines_skipped", kinds}};
  if (recording.hex_floats) d.metadata.provenance["number_format"] = "hex floats (libsurvive USE_HEX_FLOAT_PRINTF)";
  fmt::print("{}: {} lines; pose lines imported: {} ({} {}) + {} ({} {}); skipped {}: {}\n", args.source,
             recording.lines, d.controller_1.size(), args.objects[0], recording.line_kinds[0], d.controller_2.size(),
             args.objects[1], recording.line_kinds[1], skipped, kinds);
  if (recording.hex_floats) {
    fmt::print(
        "{}: numbers in hex-float form (libsurvive built with USE_HEX_FLOAT_PRINTF, \"%0.6a\": 24 significant "
        "bits)\n",
        args.source);
  }
  // A killed recorder: what it wrote is imported, and what it lost is said.
  if (recording.cut_line) {
    const std::string cut =
        fmt::format("line {} ({} bytes) has no line end: cut when the recorder stopped, not imported",
                    recording.cut_line->number, recording.cut_line->bytes);
    d.metadata.provenance["cut_line"] = cut;
    fmt::print(stderr, "camstick: warning: {}: {}\n", args.source, cut);
  }
  if (!recording.stream_cut.empty()) {
    const std::string cut = fmt::format(
        "the gzip stream ends early (zlib: {}): imported the {} complete lines before "
        "the cut; the rest of the recording is lost",
        recording.stream_cut, recording.lines);
    d.metadata.provenance["stream_cut"] = cut;
    fmt::print(stderr, "camstick: warning: {}: {}\n", args.source, cut);
  }
  return d;
}

std::array<std::string, 2> two(const std::vector<std::string>& names, const char* option) {
  if (names.size() != 2) {
    throw InputError(fmt::format("{} needs two names (controller 1, controller 2), got {}", option, names.size()));
  }
  return {names[0], names[1]};
}

std::optional<drivers::IntrinsicsRead> intrinsics_of(const ImportArgs& args) {
  if (args.camera.empty()) return std::nullopt;
  drivers::IntrinsicsRead intrinsics = drivers::read_intrinsics(args.camera, args.camera_name, args.max_incidence_deg);
  fmt::print("camera: {} ({}): {} x {} px, f {:.3f} / {:.3f} px\n", args.camera, intrinsics.format,
             intrinsics.camera.width_px, intrinsics.camera.height_px, intrinsics.camera.fx_px, intrinsics.camera.fy_px);
  return intrinsics;
}

/// The tracker frames and world frame a preset names, unless the options name them.
struct ResolvedNames {
  std::string world_frame;
  std::optional<std::array<std::string, 2>> tracker_frames;
  std::optional<drivers::TrackerNames> preset;
};

ResolvedNames resolve_names(const ImportArgs& args) {
  ResolvedNames out;
  out.world_frame = args.world_frame;
  if (args.preset.empty()) {
    if (!args.trackers.empty()) throw InputError("--trackers needs --preset (the driver whose frames they name)");
    if (!args.controller_frames.empty()) out.tracker_frames = two(args.controller_frames, "--controller-frames");
    return out;
  }
  if (!args.controller_frames.empty()) {
    throw InputError(
        fmt::format("--preset {} and --controller-frames: give one of them (the preset names the frames "
                    "from --trackers)",
                    args.preset));
  }
  out.preset = drivers::resolve_tracker_preset(args.preset, args.trackers);
  if (!args.world_frame_given) out.world_frame = out.preset->world_frame;
  out.tracker_frames = out.preset->tracker_frames;
  return out;
}

/// A rosbag is written by drivers/ros1 as one output set (images as PNG included).
void import_rosbag(const ImportArgs& args) {
  drivers::BagTopics topics;
  const ResolvedNames names = resolve_names(args);
  topics.world_frame = names.world_frame;
  if (names.tracker_frames) topics.controller_frames = *names.tracker_frames;
  if (!args.imu_topics.empty() || !args.camera_info_topic.empty()) {
    throw InputError(
        "--imu-topics and --camera-info-topic are read from ROS 2 recordings only (the ROS 1 import reads "
        "the controllers and the camera topic)");
  }
  if (!args.controller_topics.empty()) topics.controller_topics = two(args.controller_topics, "--controller-topics");
  topics.camera_topic = args.camera_topic;
  const auto intrinsics = intrinsics_of(args);
  system::Progress progress("import " + args.source);
  const drivers::BagImportSummary s = [&] {
    const system::ScopedProgress reporting(progress);
    return drivers::import_bag(
        args.source, args.out, topics, intrinsics ? std::optional<FisheyeCamera>(intrinsics->camera) : std::nullopt,
        intrinsics ? fmt::format("{} ({})", args.camera, intrinsics->format) : "", invoked_command_line());
  }();
  progress.finish();
  const std::string others = io::counts_text(s.other_messages);
  fmt::print("import: {} -> {} (time origin {} ns)\n", args.source, args.out, s.time_origin_ns);
  fmt::print("controllers: {} / {} samples; refused (stamp not after the previous): {} / {}\n", s.samples[0],
             s.samples[1], s.repeated_or_older[0], s.repeated_or_older[1]);
  fmt::print("images: {} from {} ({} PNG written, {} refused: stamp not after the previous)\n", s.images,
             s.camera_topic.empty() ? "no camera topic" : s.camera_topic, s.images_written, s.images_refused);
  fmt::print("other topics, not used: {}\n", others.empty() ? "none" : others);
  for (int k = 0; k < 2; ++k) {
    if (s.tf_paths[k].empty()) continue;
    fmt::print("tf: controller {}: {}; samples without a pose: {}\n", k + 1, s.tf_paths[k],
               io::counts_text(s.tf_rejected[k]));
  }
  for (const auto& [reason, n] : s.tf_ignored) fmt::print("tf: ignored {}: {}\n", reason, n);
  long refused = 0;
  for (const auto& [what, n] : s.rejected) refused += n;
  if (refused > 0) {
    fmt::print(stderr, "camstick: warning: {}: {} samples refused for their values: {}\n", args.source, refused,
               io::counts_text(s.rejected));
  }
}

/// "TOPIC" or "TOPIC@FRAME_ID" of --imu-topics as the IMU of controller `device`.
ros2::ImuSource imu_source(const std::string& text, int device) {
  const std::size_t at = text.find('@');
  ros2::ImuSource s;
  s.device = device;
  s.topic = text.substr(0, at);
  if (at != std::string::npos) s.frame_id = text.substr(at + 1);
  if (s.topic.empty() || (at != std::string::npos && s.frame_id.empty())) {
    throw InputError(fmt::format("--imu-topics {}: expected TOPIC or TOPIC@FRAME_ID", text));
  }
  return s;
}

void import_ros2(const ImportArgs& args) {
  ros2::RecordingImportOptions options;
  const ResolvedNames names = resolve_names(args);
  options.world_frame = names.world_frame;
  if (names.tracker_frames) options.tracker_frames = *names.tracker_frames;
  if (!args.controller_topics.empty()) options.controller_topics = two(args.controller_topics, "--controller-topics");
  if (!args.imu_topics.empty()) {
    const std::array<std::string, 2> topics = two(args.imu_topics, "--imu-topics");
    options.imus = std::vector<ros2::ImuSource>{imu_source(topics[0], 1), imu_source(topics[1], 2)};
  } else if (names.preset && !names.preset->imu_topics[0].empty()) {
    options.imus = std::vector<ros2::ImuSource>{};
    for (int k = 0; k < 2; ++k) {
      options.imus->push_back({k + 1, names.preset->imu_topics[k], names.preset->imu_frames[k], false});
    }
  }
  options.camera_topic = args.camera_topic;
  options.camera_info_topic = args.camera_info_topic;
  options.max_incidence_deg = args.max_incidence_deg;
  system::Progress progress("import " + args.source);
  options.progress = [&progress](double fraction) {
    if (fraction >= 0) progress.update(fraction);  // < 0: the size is not known
  };
  const auto intrinsics = intrinsics_of(args);
  std::vector<std::filesystem::path> inputs;
  if (!args.camera.empty()) inputs.push_back(args.camera);
  const ros2::RecordingImportSummary s = ros2::import_recording(
      args.source, args.out, options, intrinsics ? std::optional<FisheyeCamera>(intrinsics->camera) : std::nullopt,
      intrinsics ? fmt::format("{} ({})", args.camera, intrinsics->format) : "", invoked_command_line(), inputs);
  progress.finish();
  fmt::print("import: {} ({}, {} messages) -> {} (time origin {} ns{})\n", args.source, s.storage, s.messages, args.out,
             s.time_origin_ns, s.carried_dataset ? "; dataset.yaml carried by a camstick export" : "");
  fmt::print("controllers: {} / {} samples; refused (stamp not after the previous): {} / {}\n", s.samples[0],
             s.samples[1], s.out_of_order[0], s.out_of_order[1]);
  for (int k = 0; k < 2; ++k) {
    if (s.tf_paths[k].empty()) continue;
    fmt::print("tf: controller {}: {}; samples without a pose: {}\n", k + 1, s.tf_paths[k],
               io::counts_text(s.tf_rejected[k]));
  }
  for (const auto& [reason, n] : s.tf_ignored) fmt::print("tf: ignored {}: {}\n", reason, n);
  for (const auto& [device, n] : s.imu_samples) {
    fmt::print("imu {}: {} samples from {} (refused, stamp not after the previous: {})\n", device, n,
               s.imu_topics.count(device) ? s.imu_topics.at(device) : "?", s.imu_out_of_order.at(device));
  }
  for (const auto& [device, topic] : s.imus_without_samples) {
    fmt::print("imu {}: no samples on {} (not recorded?)\n", device, topic);
  }
  fmt::print("images: {} from {} ({} PNG written, {} refused: stamp not after the previous); intrinsics: {}\n",
             s.images, s.camera_topic.empty() ? "no camera topic" : s.camera_topic, s.images_written,
             s.images_out_of_order, s.intrinsics.empty() ? (s.carried_dataset ? "carried" : "none") : s.intrinsics);
  fmt::print("other topics, not used: {}\n", io::counts_text(s.other_messages));
  for (const std::string& w : s.warnings) fmt::print(stderr, "camstick: warning: {}\n", w);
  long refused = 0;
  for (const auto& [what, n] : s.refused) refused += n;
  if (refused > 0) {
    fmt::print(stderr, "camstick: warning: {}: {} samples refused for their values: {}\n", args.source, refused,
               io::counts_text(s.refused));
  }
}

void run_import(const ImportArgs& args) {
  if (ends_with(args.source, ".bag")) return import_rosbag(args);
  if (!std::filesystem::is_directory(std::filesystem::path(args.source) / "mav0") &&
      ros2::is_ros2_recording(args.source)) {
    return import_ros2(args);
  }
  if (!args.preset.empty() || !args.trackers.empty()) {
    throw InputError(
        fmt::format("{}: --preset and --trackers name ROS topics and frames (expected a rosbag, an "
                    "MCAP file, a .db3 or a rosbag2 directory)",
                    args.source));
  }
  // The dataset is one output set, refused before the recording is read when --out is, holds
  // or lies in the recording or the camera file, or holds files `import` did not write.
  io::OutputRules rules;
  rules.inputs = {args.source};
  if (!args.camera.empty()) rules.inputs.push_back(args.camera);
  io::OutputSet output(args.out, invoked_command_line(), rules);
  Dataset d;
  if (ends_with(args.source, ".rec") || ends_with(args.source, ".rec.gz")) {
    d = import_libsurvive(args);
  } else if (std::filesystem::is_directory(std::filesystem::path(args.source) / "mav0")) {
    d = drivers::import_euroc(args.source);
    fmt::print("{}: EuRoC, {} + {} controller poses, {} images, {} camera ground-truth poses\n", args.source,
               d.controller_1.size(), d.controller_2.size(), d.images.size(),
               d.truth ? d.truth->camera_at_images.size() : 0);
    if (d.metadata.provenance.count("ground_truth")) {
      fmt::print("ground truth: {}\n", d.metadata.provenance.at("ground_truth"));
    }
  } else {
    throw InputError(args.source +
                     ": unknown recording (expected a rosbag .bag, a ROS 2 .mcap, .db3 or rosbag2 "
                     "directory, a libsurvive .rec or .rec.gz, or an EuRoC directory with mav0/)");
  }
  if (const auto intrinsics = intrinsics_of(args)) {
    d.metadata.camera = intrinsics->camera;
    d.metadata.provenance["camera"] = fmt::format("{} ({})", args.camera, intrinsics->format);
  }
  d.metadata.camstick_version = version();
  d.metadata.commit = git_commit();
  io::write_dataset(d, output.staging(),
                    fmt::format("camstick {} ({}) import {}", version(), git_commit(), args.source));
  output.commit();
  fmt::print("dataset -> {}\n", args.out);
}

void setup_import(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* sub = app.add_subcommand("import",
                                     "Import a recording (rosbag, ROS 2 MCAP / rosbag2, libsurvive "
                                     ".rec/.rec.gz, EuRoC directory) as a dataset directory");
  sub->add_option("source", args->source,
                  "Recording: FILE.bag, FILE.mcap, FILE.db3, a rosbag2 directory, FILE.rec, FILE.rec.gz or an EuRoC "
                  "directory")
      ->required();
  sub->add_option("--out", args->out, "Dataset directory to write")->required();
  sub->add_option("--objects", args->objects, "libsurvive objects of controller 1 and 2 (default WM0,WM1)")
      ->delimiter(',');
  sub->add_option("--camera", args->camera,
                  "Camera intrinsics: camstick camera YAML, Kalibr camchain or OpenCV FileStorage fisheye YAML");
  sub->add_option("--camera-name", args->camera_name, "Camera of a Kalibr camchain (default cam0)");
  sub->add_option("--max-incidence-deg", args->max_incidence_deg,
                  "Largest incidence angle the lens sees (deg), which Kalibr, OpenCV and CameraInfo do not store "
                  "(default 90)")
      ->check(CLI::Range(1.0, 179.0));
  sub->add_option("--preset", args->preset,
                  "ROS: the tracking driver whose frames and topics to read (" + drivers::tracker_preset_names() +
                      "; docs/ros2_recordings.md)");
  sub->add_option("--trackers", args->trackers, "ROS, with --preset: the serials of controller 1 and 2")
      ->delimiter(',');
  sub->add_option_function<std::string>(
      "--world-frame",
      [args](const std::string& frame) {
        args->world_frame = frame;
        args->world_frame_given = true;
      },
      "ROS: tf frame the controllers' poses are composed in (default world, or the preset's)");
  sub->add_option("--controller-frames", args->controller_frames, "ROS: tf frames of controller 1 and 2")
      ->delimiter(',')
      ->expected(2);
  sub->add_option("--controller-topics", args->controller_topics,
                  "ROS: PoseStamped / PoseWithCovarianceStamped (ROS 2 also TransformStamped) topics of controller 1 "
                  "and 2 (instead of tf)")
      ->delimiter(',')
      ->expected(2);
  sub->add_option("--camera-topic", args->camera_topic,
                  "ROS: Image, CompressedImage (ROS 2) or CameraInfo topic (default /camera/image_raw/compressed, "
                  "/camera/image_raw or /camera/camera_info, the first present)");
  sub->add_option("--camera-info-topic", args->camera_info_topic,
                  "ROS 2: CameraInfo topic of the intrinsics (default /camera/camera_info when present)");
  sub->add_option("--imu-topics", args->imu_topics,
                  "ROS 2: sensor_msgs/Imu topics of controller 1 and 2, each TOPIC or TOPIC@FRAME_ID (default: the "
                  "preset's, else /controller_1/imu, /controller_2/imu and /camera/imu when present)")
      ->delimiter(',')
      ->expected(2);
  sub->callback([args] { run_import(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("import", setup_import);

}  // namespace camstick::cli
