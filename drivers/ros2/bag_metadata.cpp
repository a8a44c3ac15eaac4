#include "drivers/ros2/bag_metadata.h"

#include <yaml-cpp/yaml.h>

#include "core/errors.h"
#include "core/io/yaml_map.h"

namespace camstick::ros2 {

namespace {

constexpr int kNewestKnownVersion = 9;

std::int64_t nanoseconds(io::YamlMap& parent, const char* key, const char* inner) {
  io::YamlMap m = parent.map(key);
  const long v = m.integer(inner);
  m.finish();
  return v;
}

std::vector<std::string> strings(io::YamlMap& m, const char* key) {
  const YAML::Node node = m.raw(key);
  if (!node.IsSequence()) m.fail(key, "not a list", "a list of file names");
  std::vector<std::string> out;
  for (const YAML::Node& item : node) {
    if (!item.IsScalar()) m.fail(key, "a non-text entry", "file names");
    out.push_back(item.Scalar());
  }
  return out;
}

TopicInfo topic_metadata(io::YamlMap m, int version) {
  TopicInfo t;
  t.name = m.string("name");
  t.type_name = m.string("type");
  t.serialization_format = m.string("serialization_format");
  if (m.has("offered_qos_profiles")) {
    const YAML::Node qos = m.raw("offered_qos_profiles");
    // A string up to version 8, a list of profiles from version 9 on.
    t.offered_qos_profiles = qos.IsScalar() ? qos.Scalar() : YAML::Dump(qos);
  } else if (version >= 4) {
    m.string("offered_qos_profiles");  // reports it missing
  }
  t.type_description_hash = m.string_or("type_description_hash", "");
  if (version <= kNewestKnownVersion) m.finish();
  return t;
}

}  // namespace

BagMetadata parse_bag_metadata(const std::string& text, const std::string& source) {
  io::YamlMap top = io::YamlMap::parse(text, source);
  io::YamlMap info = top.map("rosbag2_bagfile_information");
  top.finish();
  BagMetadata md;
  md.version = static_cast<int>(info.integer("version", 1, 1000));
  md.storage_identifier = info.string("storage_identifier");
  md.relative_file_paths = strings(info, "relative_file_paths");
  md.duration_ns = nanoseconds(info, "duration", "nanoseconds");
  md.starting_time_ns = nanoseconds(info, "starting_time", "nanoseconds_since_epoch");
  md.message_count = static_cast<std::uint64_t>(info.integer("message_count", 0));
  for (io::YamlMap& t : info.maps("topics_with_message_count")) {
    BagTopicInformation bt;
    bt.topic = topic_metadata(t.map("topic_metadata"), md.version);
    bt.message_count = static_cast<std::uint64_t>(t.integer("message_count", 0));
    if (md.version <= kNewestKnownVersion) t.finish();
    md.topics.push_back(std::move(bt));
  }
  md.compression_format = info.string_or("compression_format", "");
  md.compression_mode = info.string_or("compression_mode", "");
  if (info.has("files")) {
    for (io::YamlMap& f : info.maps("files")) {
      BagFileInformation fi;
      fi.path = f.string("path");
      fi.starting_time_ns = nanoseconds(f, "starting_time", "nanoseconds_since_epoch");
      fi.duration_ns = nanoseconds(f, "duration", "nanoseconds");
      fi.message_count = static_cast<std::uint64_t>(f.integer("message_count", 0));
      if (md.version <= kNewestKnownVersion) f.finish();
      md.files.push_back(std::move(fi));
    }
  }
  if (info.has("custom_data")) info.raw("custom_data");
  md.ros_distro = info.string_or("ros_distro", "");
  if (md.version <= kNewestKnownVersion) {
    info.finish();
  } else {
    md.warnings.push_back(source + ": metadata version " + std::to_string(md.version) +
                          " is newer than camstick knows (" + std::to_string(kNewestKnownVersion) +
                          "): its unknown keys are not read");
  }
  return md;
}

std::string bag_metadata_yaml(const BagMetadata& md, bool top_key) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  if (top_key) out << YAML::Key << "rosbag2_bagfile_information" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value << 5;
  out << YAML::Key << "storage_identifier" << YAML::Value << md.storage_identifier;
  out << YAML::Key << "duration" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds" << YAML::Value
      << md.duration_ns << YAML::EndMap;
  out << YAML::Key << "starting_time" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds_since_epoch"
      << YAML::Value << md.starting_time_ns << YAML::EndMap;
  out << YAML::Key << "message_count" << YAML::Value << md.message_count;
  out << YAML::Key << "topics_with_message_count" << YAML::Value << YAML::BeginSeq;
  for (const BagTopicInformation& t : md.topics) {
    out << YAML::BeginMap << YAML::Key << "topic_metadata" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << t.topic.name;
    out << YAML::Key << "type" << YAML::Value << t.topic.type_name;
    out << YAML::Key << "serialization_format" << YAML::Value << t.topic.serialization_format;
    out << YAML::Key << "offered_qos_profiles" << YAML::Value << YAML::DoubleQuoted << t.topic.offered_qos_profiles;
    out << YAML::EndMap;
    out << YAML::Key << "message_count" << YAML::Value << t.message_count << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "compression_format" << YAML::Value << YAML::DoubleQuoted << md.compression_format;
  out << YAML::Key << "compression_mode" << YAML::Value << YAML::DoubleQuoted << md.compression_mode;
  out << YAML::Key << "relative_file_paths" << YAML::Value << YAML::BeginSeq;
  for (const std::string& p : md.relative_file_paths) out << p;
  out << YAML::EndSeq;
  out << YAML::Key << "files" << YAML::Value << YAML::BeginSeq;
  for (const BagFileInformation& f : md.files) {
    out << YAML::BeginMap << YAML::Key << "path" << YAML::Value << f.path;
    out << YAML::Key << "starting_time" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds_since_epoch"
        << YAML::Value << f.starting_time_ns << YAML::EndMap;
    out << YAML::Key << "duration" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds" << YAML::Value
        << f.duration_ns << YAML::EndMap;
    out << YAML::Key << "message_count" << YAML::Value << f.message_count << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (top_key) out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace camstick::ros2
