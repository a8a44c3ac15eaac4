#pragma once
/// Writes one rosbag2 sqlite3 file (.db3) in Humble's layout (schema version 3, which
/// Humble, Iron and Jazzy read): tables schema (version, ros_distro ""), metadata (the
/// bag's metadata as rosbag2 stores it there, written by close()), topics (id, name,
/// type, serialization_format "cdr", offered_qos_profiles), messages (id, topic_id,
/// timestamp ns, data) with the timestamp index. All in one transaction committed by
/// close(): a writer destroyed without close() leaves no messages behind.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "drivers/ros2/bag_metadata.h"
#include "drivers/ros2/message_stream.h"
#include "drivers/ros2/sqlite_database.h"

namespace camstick::ros2 {

class SqliteBagWriter final : public BagWriter {
 public:
  /// Creates `path`; std::runtime_error when it exists already or cannot be written.
  explicit SqliteBagWriter(const std::filesystem::path& path);
  ~SqliteBagWriter() override;

  void add_topic(const TopicSpec& topic) override;
  void write(std::string_view topic, std::int64_t log_time_ns, std::span<const std::uint8_t> cdr) override;
  /// Stores `metadata` in the metadata table before committing (the bag directory's
  /// writer passes what it writes to metadata.yaml).
  void set_metadata(const BagMetadata& metadata) { metadata_ = metadata; }
  void close() override;

 private:
  std::filesystem::path path_;
  std::unique_ptr<SqliteDatabase> db_;
  std::unique_ptr<SqliteStatement> insert_message_;
  std::map<std::string, std::int64_t, std::less<>> topic_ids_;
  std::optional<BagMetadata> metadata_;
  bool closed_ = false;
};

}  // namespace camstick::ros2
