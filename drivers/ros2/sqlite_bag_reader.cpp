#include "drivers/ros2/sqlite_bag_reader.h"

#include <algorithm>

#include "core/errors.h"

namespace camstick::ros2 {

SqliteBagReader::SqliteBagReader(const std::filesystem::path& path) : file_(path.string()) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(file_ + ": no such file");
  db_ = std::make_unique<SqliteDatabase>(path, SqliteDatabase::Mode::kReadOnly);
  for (const char* table : {"topics", "messages"}) {
    if (!db_->table_exists(table)) {
      throw InputError(file_ + ": no table '" + table + "' (expected a rosbag2 sqlite3 file)");
    }
  }
  const bool has_qos = db_->column_exists("topics", "offered_qos_profiles");
  const bool has_hash = db_->column_exists("topics", "type_description_hash");
  schema_version_ = has_qos ? 2 : 1;
  if (db_->table_exists("schema")) {
    SqliteStatement version = db_->prepare("SELECT schema_version FROM schema");
    if (version.step()) schema_version_ = static_cast<int>(version.integer(0));
  }
  std::map<std::string, std::string> definitions;
  if (db_->table_exists("message_definitions")) {
    SqliteStatement defs = db_->prepare("SELECT topic_type, encoded_message_definition FROM message_definitions");
    while (defs.step()) definitions[defs.text(0)] = defs.text(1);
  }
  const std::string columns = std::string("SELECT id, name, type, serialization_format") +
                              (has_qos ? ", offered_qos_profiles" : ", ''") +
                              (has_hash ? ", type_description_hash" : ", ''") + " FROM topics ORDER BY id";
  SqliteStatement topics = db_->prepare(columns.c_str());
  while (topics.step()) {
    TopicInfo t;
    t.name = topics.text(1);
    t.type_name = topics.text(2);
    t.serialization_format = topics.text(3);
    t.offered_qos_profiles = topics.text(4);
    t.type_description_hash = topics.text(5);
    if (t.serialization_format != "cdr") {
      throw InputError(file_ + ": topic '" + t.name + "' has serialization_format '" + t.serialization_format +
                       "' (expected cdr)");
    }
    if (auto d = definitions.find(t.type_name); d != definitions.end()) t.message_definition = d->second;
    topics_[topics.integer(0)] = std::move(t);
  }
  {
    SqliteStatement rows = db_->prepare("SELECT MAX(id) FROM messages");
    if (rows.step() && !rows.is_null(0)) max_row_ = rows.integer(0);
  }
  messages_ = std::make_unique<SqliteStatement>(
      db_->prepare("SELECT id, topic_id, timestamp, data FROM messages ORDER BY timestamp, id"));
}

const BagMessage* SqliteBagReader::next() {
  if (!messages_->step()) return nullptr;
  const std::int64_t row = messages_->integer(0);
  const std::int64_t topic_id = messages_->integer(1);
  const std::int64_t time = messages_->integer(2);
  where_ = file_ + ": messages row " + std::to_string(row);
  const auto topic = topics_.find(topic_id);
  if (topic == topics_.end()) {
    throw InputError(where_ + ": topic_id " + std::to_string(topic_id) + " is in no row of table topics");
  }
  if (time < 0) throw InputError(where_ + ": timestamp " + std::to_string(time) + " ns (expected >= 0)");
  where_ += " on '" + topic->second.name + "'";
  message_.topic = topic->second.name;
  message_.type_name = topic->second.type_name;
  message_.log_time_ns = time;
  message_.publish_time_ns = time;
  message_.cdr = messages_->blob(3);
  message_.where = where_;
  if (time < last_time_) ++report_.out_of_order;
  last_time_ = time;
  ++report_.messages;
  return &message_;
}

double SqliteBagReader::fraction_read() const {
  if (max_row_ <= 0) return 1.0;
  return std::min(1.0, static_cast<double>(report_.messages) / static_cast<double>(max_row_));
}

std::vector<TopicInfo> SqliteBagReader::topics() const {
  std::vector<TopicInfo> out;
  for (const auto& [id, t] : topics_) out.push_back(t);
  return out;
}

}  // namespace camstick::ros2
