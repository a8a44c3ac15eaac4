#pragma once
/// rosbag2's metadata.yaml (`rosbag2_bagfile_information`), read in every version rosbag2
/// has written (1..9; newer versions are read for the keys known here, with a warning) and
/// written in version 5, the one Humble writes and every later rosbag2 still reads
/// (`offered_qos_profiles` as a string, `files` with per-file statistics). Times are ns
/// (durations {nanoseconds: N}, starting times {nanoseconds_since_epoch: N}).
/// Reading is strict for versions <= 9: a key that version does not define, a duplicate
/// key or a missing one is an InputError naming file, line and key.
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/ros2/message_stream.h"

namespace camstick::ros2 {

struct BagFileInformation {
  std::string path;  ///< relative to the bag directory
  std::int64_t starting_time_ns = 0;
  std::int64_t duration_ns = 0;
  std::uint64_t message_count = 0;
};

struct BagTopicInformation {
  TopicInfo topic;  ///< name, type, serialization_format, offered_qos_profiles, hash
  std::uint64_t message_count = 0;
};

struct BagMetadata {
  int version = 5;
  std::string storage_identifier;  ///< "sqlite3" or "mcap"
  std::vector<std::string> relative_file_paths;
  std::int64_t duration_ns = 0;
  std::int64_t starting_time_ns = 0;
  std::uint64_t message_count = 0;
  std::vector<BagTopicInformation> topics;
  std::string compression_format;         ///< "" or e.g. "zstd"
  std::string compression_mode;           ///< "", "FILE" or "MESSAGE"
  std::vector<BagFileInformation> files;  ///< version >= 5
  std::string ros_distro;                 ///< version >= 8, read only
  std::vector<std::string> warnings;      ///< what reading tolerated (a newer version)
};

/// The metadata in `text`; `source` names it in errors.
BagMetadata parse_bag_metadata(const std::string& text, const std::string& source);
/// The metadata.yaml text (version 5) of `metadata`: its top key
/// rosbag2_bagfile_information; without it when `top_key` is false (the form rosbag2
/// stores in the sqlite3 metadata table).
std::string bag_metadata_yaml(const BagMetadata& metadata, bool top_key = true);

}  // namespace camstick::ros2
