#pragma once
/// The dataset a camstick export carries inside a recording, so that importing the export
/// gives the dataset back exactly: one text message on /camstick/dataset (ROS 1
/// std_msgs/String, ROS 2 std_msgs/msg/String), a YAML mapping
///   time_origin_ns: N       the ns stamp that is the dataset's t_s = 0 in the recording
///   dataset_yaml: |         dataset.yaml, byte for byte
/// Plain C++ shared by the ROS 1 and ROS 2 exports and imports. Its presence is also how
/// an export recognises a file it may replace (docs/output_sets.md, rule 5).
#include <cstdint>
#include <string>

#include "core/io/dataset.h"

namespace camstick::drivers {

inline constexpr const char* kCarriedDatasetTopic = "/camstick/dataset";

struct CarriedDataset {
  std::int64_t time_origin_ns = 0;  ///< ns
  std::string dataset_yaml;
};

/// The message text for `metadata` with stamps relative to `time_origin_ns`.
std::string format_carried_dataset(std::int64_t time_origin_ns, const DatasetMetadata& metadata);
/// The text back; InputError naming `source` for an unknown or missing key.
CarriedDataset parse_carried_dataset(const std::string& text, const std::string& source);

}  // namespace camstick::drivers
