#include "drivers/ros1/carried_dataset.h"

#include <yaml-cpp/yaml.h>

#include "core/io/dataset_io.h"
#include "core/io/yaml_map.h"

namespace camstick::drivers {

std::string format_carried_dataset(std::int64_t time_origin_ns, const DatasetMetadata& metadata) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "time_origin_ns" << YAML::Value << time_origin_ns << YAML::Key << "dataset_yaml"
    << YAML::Value << YAML::Literal << io::format_metadata(metadata) << YAML::EndMap;
  return e.c_str();
}

CarriedDataset parse_carried_dataset(const std::string& text, const std::string& source) {
  io::YamlMap carried = io::YamlMap::parse(text, source);
  CarriedDataset out;
  out.time_origin_ns = carried.integer("time_origin_ns", 0);
  out.dataset_yaml = carried.string("dataset_yaml");
  carried.finish();
  return out;
}

}  // namespace camstick::drivers
