#pragma once
/// Streams the messages of one rosbag2 sqlite3 file (.db3) of any schema version rosbag2
/// has written: 1 and 2 (Foxy/Galactic; version 2 added topics.offered_qos_profiles),
/// 3 (Humble: tables schema and metadata), 4 (Iron and later: topics.type_description_hash,
/// table message_definitions). Optional columns are read when present. Messages come in
/// timestamp order (ties by row id, as rosbag2 plays them) through one prepared statement
/// stepped row by row: memory is one row, whatever the file's size.
/// Checked: the tables topics and messages exist; every topic's serialization_format is
/// "cdr"; every message's topic_id names a topic; timestamps are >= 0. sqlite's own errors
/// (a damaged page, not a database) are InputErrors naming the file.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "drivers/ros2/message_stream.h"
#include "drivers/ros2/sqlite_database.h"

namespace camstick::ros2 {

class SqliteBagReader final : public MessageStream {
 public:
  explicit SqliteBagReader(const std::filesystem::path& path);

  const BagMessage* next() override;
  std::vector<TopicInfo> topics() const override;
  const StreamReport& report() const override { return report_; }
  /// Rows delivered over the largest row id (rosbag2 numbers its rows from 1).
  double fraction_read() const override;
  /// The schema version: from the schema table (3+), else 2 or 1 by the columns.
  int schema_version() const { return schema_version_; }

 private:
  std::string file_;
  std::unique_ptr<SqliteDatabase> db_;
  int schema_version_ = 0;
  std::map<std::int64_t, TopicInfo> topics_;  ///< by topics.id
  std::unique_ptr<SqliteStatement> messages_;
  BagMessage message_;
  std::string where_;
  std::int64_t last_time_ = INT64_MIN;
  std::int64_t max_row_ = 0;
  StreamReport report_;
};

}  // namespace camstick::ros2
