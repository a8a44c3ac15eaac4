#pragma once
// rosbag2 sqlite3 files of the older schema versions, built with SQL as those rosbag2
// versions created them, for the reader's tests.
#include <sqlite3.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace camstick::ros2::testing {

inline void run_sql(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  sqlite3_open(db.string().c_str(), &handle);
  char* error = nullptr;
  const int rc = sqlite3_exec(handle, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error != nullptr ? error : "";
  sqlite3_free(error);
  sqlite3_close(handle);
  if (rc != SQLITE_OK) throw std::runtime_error("test SQL failed: " + message);
}

/// Inserts a message with a blob given as hex (X'..').
inline std::string insert_message(int id, int topic_id, long long timestamp, const std::string& hex) {
  return "INSERT INTO messages VALUES (" + std::to_string(id) + ", " + std::to_string(topic_id) + ", " +
         std::to_string(timestamp) + ", X'" + hex + "');";
}

}  // namespace camstick::ros2::testing
