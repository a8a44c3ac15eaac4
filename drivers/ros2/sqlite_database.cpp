#include "drivers/ros2/sqlite_database.h"

#include <sqlite3.h>

#include "core/errors.h"

namespace camstick::ros2 {

SqliteDatabase::SqliteDatabase(const std::filesystem::path& path, Mode mode) : file_(path.string()), mode_(mode) {
  const int flags = mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(file_.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(file_ + ": cannot open as sqlite3 (" + message + ")");
  }
  // A damaged file must fail, never loop or run out of memory: sqlite checks its pages;
  // these bound what one query can take.
  sqlite3_limit(db_, SQLITE_LIMIT_LENGTH, 1 << 30);
}

SqliteDatabase::~SqliteDatabase() { sqlite3_close(db_); }

void SqliteDatabase::fail(const std::string& what) const {
  if (mode_ == Mode::kCreate) throw std::runtime_error(file_ + ": " + what + ": " + sqlite3_errmsg(db_));
  throw InputError(file_ + ": " + what + ": " + sqlite3_errmsg(db_) +
                   " (expected a rosbag2 sqlite3 file with tables topics and messages)");
}

void SqliteDatabase::execute(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : "unknown error";
    sqlite3_free(error);
    if (mode_ == Mode::kCreate)
      throw std::runtime_error(file_ + ": '" + std::string(sql).substr(0, 60) + "' failed: " + message);
    throw InputError(file_ + ": '" + std::string(sql).substr(0, 60) + "' failed: " + message);
  }
}

SqliteStatement SqliteDatabase::prepare(const char* sql) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &statement, nullptr) != SQLITE_OK) {
    fail(std::string("cannot prepare '") + std::string(sql).substr(0, 60) + "'");
  }
  return SqliteStatement(*this, statement);
}

bool SqliteDatabase::table_exists(const char* table) {
  SqliteStatement s = prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  s.bind(1, table);
  return s.step();
}

bool SqliteDatabase::column_exists(const char* table, const char* column) {
  SqliteStatement s = prepare("SELECT 1 FROM pragma_table_info(?) WHERE name = ?");
  s.bind(1, table);
  s.bind(2, column);
  return s.step();
}

std::int64_t SqliteDatabase::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }

SqliteStatement::SqliteStatement(SqliteDatabase& db, sqlite3_stmt* statement) : db_(&db), statement_(statement) {}
SqliteStatement::~SqliteStatement() { sqlite3_finalize(statement_); }
SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept : db_(other.db_), statement_(other.statement_) {
  other.statement_ = nullptr;
}

void SqliteStatement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(statement_, index, value) != SQLITE_OK) db_->fail("cannot bind a value");
}
void SqliteStatement::bind(int index, std::string_view text) {
  if (sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT) != SQLITE_OK) {
    db_->fail("cannot bind a text");
  }
}
void SqliteStatement::bind_blob(int index, std::span<const std::uint8_t> blob) {
  if (sqlite3_bind_blob64(statement_, index, blob.data(), blob.size(), SQLITE_STATIC) != SQLITE_OK) {
    db_->fail("cannot bind a blob");
  }
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_->fail("query failed");
}

void SqliteStatement::run() {
  if (step()) db_->fail("a statement without results returned a row");
  reset();
}

void SqliteStatement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

std::int64_t SqliteStatement::integer(int column) const { return sqlite3_column_int64(statement_, column); }

std::string SqliteStatement::text(int column) const {
  const unsigned char* t = sqlite3_column_text(statement_, column);
  return t == nullptr ? std::string()
                      : std::string(reinterpret_cast<const char*>(t),
                                    static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)));
}

std::span<const std::uint8_t> SqliteStatement::blob(int column) const {
  const void* b = sqlite3_column_blob(statement_, column);
  const int n = sqlite3_column_bytes(statement_, column);
  if (b == nullptr || n <= 0) return {};
  return {static_cast<const std::uint8_t*>(b), static_cast<std::size_t>(n)};
}

bool SqliteStatement::is_null(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

}  // namespace camstick::ros2
