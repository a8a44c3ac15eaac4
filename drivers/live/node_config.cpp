#include "drivers/live/node_config.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/fusion_yaml.h"
#include "core/io/yaml_map.h"

namespace camstick::drivers {
namespace {

/// Two names (controller 1, controller 2); `may_be_empty`: an empty one says "none".
std::array<std::string, 2> two_strings(io::YamlMap& map, const std::string& key, std::array<std::string, 2> fallback,
                                       bool may_be_empty = false) {
  if (!map.has(key)) return fallback;
  const YAML::Node node = map.raw(key);
  if (!node.IsSequence() || node.size() != 2)
    map.fail(key, YAML::Dump(node), "a list of two names [controller 1, controller 2]");
  std::array<std::string, 2> out;
  for (int k = 0; k < 2; ++k) {
    if (!node[k].IsScalar() || (node[k].Scalar().empty() && !may_be_empty)) {
      map.fail(key, YAML::Dump(node), "two non-empty names");
    }
    out[k] = node[k].Scalar();
  }
  return out;
}

}  // namespace

NodeConfig NodeConfig::from_yaml(const YAML::Node& node, const std::string& source) {
  NodeConfig c;
  if (!node || node.IsNull()) return c;
  if (!node.IsMap()) throw InputError(source + ": the node configuration must be a mapping of keys");
  io::YamlMap map(node, source);
  const std::string input = map.has("input") ? map.choice("input", {"tf", "pose", "pose_with_covariance"}) : "tf";
  c.input = input == "tf" ? Input::kTf : input == "pose" ? Input::kPoseStamped : Input::kPoseWithCovariance;
  c.world_frame = map.string_or("world_frame", c.world_frame);
  c.controller_frames = two_strings(map, "controller_frames", c.controller_frames);
  c.controller_topics = two_strings(map, "controller_topics", c.controller_topics);
  c.imu_topics = two_strings(map, "imu_topics", c.imu_topics, true);
  c.camera_topic = map.string_or("camera_topic", c.camera_topic);
  if (map.has("camera_type")) {
    const std::string kind = map.choice("camera_type", {"image", "compressed_image", "camera_info"});
    c.camera_kind = kind == "image"              ? CameraKind::kImage
                    : kind == "compressed_image" ? CameraKind::kCompressedImage
                                                 : CameraKind::kCameraInfo;
  }
  c.calibration = map.string_or("calibration", c.calibration);
  c.filter = map.string_or("filter", c.filter);
  bool history_given = false;
  if (map.has("fusion")) {
    const YAML::Node fusion_node = map.raw("fusion");
    c.fusion = fusion::read_fusion_options(fusion_node, source);
    history_given = static_cast<bool>(fusion_node["history_size"]);
  }
  c.time_offset_s = map.number_or("time_offset_s", c.time_offset_s, -1.0, 1.0);
  if (map.has("time_origin_s")) {
    const YAML::Node origin = map.raw("time_origin_s");
    if (origin.IsScalar() && origin.Scalar() == "first") {
      c.time_origin_s.reset();
    } else {
      c.time_origin_s = map.integer("time_origin_s", 0, 4294967295L);
    }
  }
  c.camera_frame = map.string_or("camera_frame", c.camera_frame);
  c.output_topic = map.string_or("output_topic", c.output_topic);
  c.publish_tf = map.boolean_or("publish_tf", c.publish_tf);
  c.diagnostics_topic = map.string_or("diagnostics_topic", c.diagnostics_topic);
  c.diagnostics_period_s = map.number_or("diagnostics_period_s", c.diagnostics_period_s, 0.01, 3600.0);
  c.out_dir = map.string_or("out_dir", c.out_dir);
  c.write_period_s = map.number_or("write_period_s", c.write_period_s, 0.1, 86400.0);
  c.input_wait_s = map.number_or("input_wait_s", c.input_wait_s, 0.01, 3600.0);
  c.merge_max_wait_s = map.number_or("merge_max_wait_s", c.merge_max_wait_s, 1e-4, 10.0);
  c.queue_size = static_cast<int>(map.integer_or("queue_size", c.queue_size, 1, 1000000));
  map.finish();
  if (!history_given) c.fusion.history_size = c.default_history_size();
  fusion::make_filter(c.filter, c.fusion);  // InputError naming the known filters, or options it cannot run with
  return c;
}

long NodeConfig::default_history_size() const {
  // Late images are answered from past states: about 2 s of them. A state is kept per pose
  // stamp (250 Hz; both controllers' samples of a stamp share one) and per IMU sample (up to
  // 1000 Hz per topic, the consumer parts camstick simulates).
  return 2 * (250 + 1000 * imu_topic_count());
}

std::string NodeConfig::to_yaml() const {
  YAML::Emitter out;
  const auto pair = [&](const char* key, const std::array<std::string, 2>& v) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << YAML::EndSeq;
  };
  out << YAML::BeginMap;
  out << YAML::Key << "input" << YAML::Value
      << (input == Input::kTf            ? "tf"
          : input == Input::kPoseStamped ? "pose"
                                         : "pose_with_covariance");
  out << YAML::Key << "world_frame" << YAML::Value << world_frame;
  pair("controller_frames", controller_frames);
  pair("controller_topics", controller_topics);
  pair("imu_topics", imu_topics);
  out << YAML::Key << "camera_topic" << YAML::Value << camera_topic;
  out << YAML::Key << "camera_type" << YAML::Value
      << (camera_kind == CameraKind::kImage             ? "image"
          : camera_kind == CameraKind::kCompressedImage ? "compressed_image"
                                                        : "camera_info");
  out << YAML::Key << "calibration" << YAML::Value << calibration;
  out << YAML::Key << "filter" << YAML::Value << filter;
  out << YAML::Key << "fusion" << YAML::Value << fusion::fusion_options_yaml(fusion);
  out << YAML::Key << "time_offset_s" << YAML::Value << time_offset_s;
  out << YAML::Key << "time_origin_s" << YAML::Value;
  if (time_origin_s) out << *time_origin_s;
  else out << "first";
  out << YAML::Key << "camera_frame" << YAML::Value << camera_frame;
  out << YAML::Key << "output_topic" << YAML::Value << output_topic;
  out << YAML::Key << "publish_tf" << YAML::Value << publish_tf;
  out << YAML::Key << "diagnostics_topic" << YAML::Value << diagnostics_topic;
  out << YAML::Key << "diagnostics_period_s" << YAML::Value << diagnostics_period_s;
  out << YAML::Key << "out_dir" << YAML::Value << out_dir;
  out << YAML::Key << "write_period_s" << YAML::Value << write_period_s;
  out << YAML::Key << "input_wait_s" << YAML::Value << input_wait_s;
  out << YAML::Key << "merge_max_wait_s" << YAML::Value << merge_max_wait_s;
  out << YAML::Key << "queue_size" << YAML::Value << queue_size;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

int NodeConfig::imu_topic_count() const {
  return static_cast<int>(
      std::count_if(imu_topics.begin(), imu_topics.end(), [](const std::string& t) { return !t.empty(); }));
}

NodeConfig NodeConfig::load(const std::string& file, const YAML::Node& overrides, const std::string& overrides_source) {
  YAML::Node merged(YAML::NodeType::Map);
  std::string source = file.empty() ? overrides_source : file;
  if (!file.empty()) {
    const YAML::Node from_file = io::YamlMap::load_file(file).node();
    if (!from_file.IsMap()) throw InputError(file + ": the node configuration must be a mapping of keys");
    merged = YAML::Clone(from_file);
  }
  if (overrides && overrides.IsMap()) {
    for (const auto& kv : overrides) merged[kv.first.Scalar()] = kv.second;
    if (overrides.size() > 0 && !file.empty()) source = file + " with " + overrides_source;
  }
  return from_yaml(merged, source);
}

}  // namespace camstick::drivers
