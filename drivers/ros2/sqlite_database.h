#pragma once
/// A thin RAII layer over libsqlite3 for the rosbag2 storage: a connection and prepared
/// statements whose failures become InputError (reading: the file is not what it should
/// be) naming the file and sqlite's message. No SQL text is ever built from data: values
/// are bound to prepared statements.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace camstick::ros2 {

class SqliteStatement;

class SqliteDatabase {
 public:
  enum class Mode { kReadOnly, kCreate };
  SqliteDatabase(const std::filesystem::path& path, Mode mode);
  ~SqliteDatabase();
  SqliteDatabase(const SqliteDatabase&) = delete;
  SqliteDatabase& operator=(const SqliteDatabase&) = delete;

  /// Runs statements without results (CREATE, BEGIN, PRAGMA ...).
  void execute(const char* sql);
  SqliteStatement prepare(const char* sql);
  bool table_exists(const char* table);
  bool column_exists(const char* table, const char* column);
  /// The rowid of the last INSERT.
  std::int64_t last_insert_rowid() const;

  const std::string& file() const { return file_; }
  sqlite3* handle() const { return db_; }
  /// [[noreturn]] InputError "FILE: what: sqlite's message" when reading; when writing
  /// std::runtime_error (a failure to write is no fault of the input).
  [[noreturn]] void fail(const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string file_;
  Mode mode_;
};

class SqliteStatement {
 public:
  SqliteStatement(SqliteDatabase& db, sqlite3_stmt* statement);
  ~SqliteStatement();
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  SqliteStatement& operator=(SqliteStatement&&) = delete;

  /// 1-based parameters.
  void bind(int index, std::int64_t value);
  void bind(int index, std::string_view text);
  void bind_blob(int index, std::span<const std::uint8_t> blob);
  /// Steps once: true while a row is there.
  bool step();
  /// Runs a statement without rows and resets it for the next bindings.
  void run();
  void reset();

  /// 0-based columns of the current row.
  std::int64_t integer(int column) const;
  std::string text(int column) const;
  /// Valid until the next step().
  std::span<const std::uint8_t> blob(int column) const;
  bool is_null(int column) const;

 private:
  SqliteDatabase* db_;
  sqlite3_stmt* statement_;
};

}  // namespace camstick::ros2
