#include "drivers/ros1/node_config.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/fusion_yaml.h"
#include "core/io/yaml_map.h"

namespace camstick::drivers {
namespace {

std::array<std::string, 2> two_strings(io::YamlMap& map, const std::string& key, std::array<std::string, 2> fallback) {
  if (!map.has(key)) return fallback;
  const YAML::Node node = map.raw(key);
  if (!node.IsSequence() || node.size() != 2) map.fail(key, YAML::Dump(node), "a list of two names [controller 1, controller 2]");
  std::array<std::string, 2> out;
  for (int k = 0; k < 2; ++k) {
    if (!node[k].IsScalar() || node[k].Scalar().empty()) map.fail(key, YAML::Dump(node), "two non-empty names");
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
  c.imu_topics = two_strings(map, "imu_topics", c.imu_topics);
  c.camera_topic = map.string_or("camera_topic", c.camera_topic);
  if (map.has("camera_type")) {
    c.camera_kind = map.choice("camera_type", {"image", "camera_info"}) == "image" ? CameraKind::kImage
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
  if (!history_given) {
    // Late images are answered from past states: keep about 2 s of them unless told
    // otherwise. A state is kept per pose stamp (250 Hz; both controllers' samples of a
    // stamp share one) and per IMU sample (up to 1000 Hz per topic, the consumer parts
    // camstick simulates).
    c.fusion.history_size = 2 * (250 + 1000 * c.imu_topic_count());
  }
  fusion::make_filter(c.filter, c.fusion);  // InputError naming the known filters
  return c;
}

int NodeConfig::imu_topic_count() const {
  return static_cast<int>(std::count_if(imu_topics.begin(), imu_topics.end(), [](const std::string& t) { return !t.empty(); }));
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
