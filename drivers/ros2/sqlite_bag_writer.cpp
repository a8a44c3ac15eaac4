#include "drivers/ros2/sqlite_bag_writer.h"

#include "core/errors.h"
#include "drivers/ros2/message_definitions.h"

namespace camstick::ros2 {

SqliteBagWriter::SqliteBagWriter(const std::filesystem::path& path) : path_(path) {
  if (std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": exists already (not overwritten)");
  db_ = std::make_unique<SqliteDatabase>(path, SqliteDatabase::Mode::kCreate);
  db_->execute("PRAGMA journal_mode = MEMORY; PRAGMA synchronous = OFF;");
  db_->execute("BEGIN TRANSACTION;");
  db_->execute(
      "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
      "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL);"
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,"
      " serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL,"
      " data BLOB NOT NULL);"
      "CREATE INDEX timestamp_idx ON messages (timestamp ASC);"
      "INSERT INTO schema (schema_version, ros_distro) VALUES (3, '');");
  insert_message_ = std::make_unique<SqliteStatement>(
      db_->prepare("INSERT INTO messages (timestamp, topic_id, data) VALUES (?, ?, ?)"));
}

SqliteBagWriter::~SqliteBagWriter() = default;  // an open transaction is rolled back

void SqliteBagWriter::add_topic(const TopicSpec& topic) {
  if (topic_ids_.count(topic.name) != 0) throw InputError(path_.string() + ": topic '" + topic.name + "' added twice");
  full_message_definition(topic.type_name);  // refuses a type without a definition, as the MCAP writer does
  SqliteStatement insert = db_->prepare(
      "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles) VALUES (?, ?, 'cdr', ?)");
  insert.bind(1, topic.name);
  insert.bind(2, topic.type_name);
  insert.bind(3, offered_qos_profiles_text(topic.qos));
  insert.run();
  topic_ids_.emplace(topic.name, db_->last_insert_rowid());
}

void SqliteBagWriter::write(std::string_view topic, std::int64_t log_time_ns, std::span<const std::uint8_t> cdr) {
  const auto id = topic_ids_.find(topic);
  if (id == topic_ids_.end()) {
    throw InputError(path_.string() + ": message on topic '" + std::string(topic) + "', which was not added");
  }
  insert_message_->bind(1, log_time_ns);
  insert_message_->bind(2, id->second);
  insert_message_->bind_blob(3, cdr);
  insert_message_->run();
}

void SqliteBagWriter::close() {
  if (closed_) return;
  if (metadata_) {
    SqliteStatement insert = db_->prepare("INSERT INTO metadata (metadata_version, metadata) VALUES (5, ?)");
    insert.bind(1, bag_metadata_yaml(*metadata_, false));
    insert.run();
  }
  insert_message_.reset();
  db_->execute("COMMIT;");
  db_.reset();
  closed_ = true;
}

}  // namespace camstick::ros2
