// The rosbag2 sqlite3 reader on the layouts of every schema version.
#include "drivers/ros2/sqlite_bag_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "drivers/ros2/message_codec.h"
#include "tests/drivers/ros2/sqlite_bag_test_support.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

using ::testing::HasSubstr;

std::string hex(const std::vector<std::uint8_t>& b) {
  static const char* digits = "0123456789ABCDEF";
  std::string s;
  for (std::uint8_t v : b) {
    s += digits[v >> 4];
    s += digits[v & 15];
  }
  return s;
}

std::string vector3_hex(double x) { return hex(encode_cdr(msg::Vector3{x, 0, 0})); }

TEST(SqliteBagReader, FoxyLayoutWithoutQosInTimestampOrder) {
  ::camstick::testing::TempDir dir;
  const auto db = dir.path() / "v1.db3";
  testing::run_sql(
      db,
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
      "serialization_format TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT "
      "NULL, data BLOB NOT NULL);"
      "INSERT INTO topics VALUES (1, '/v', 'geometry_msgs/msg/Vector3', 'cdr');" +
          testing::insert_message(1, 1, 300, vector3_hex(3)) + testing::insert_message(2, 1, 100, vector3_hex(1)) +
          testing::insert_message(3, 1, 200, vector3_hex(2)) + testing::insert_message(4, 1, 200, vector3_hex(2.5)));
  SqliteBagReader reader(db);
  EXPECT_EQ(reader.schema_version(), 1);
  std::vector<std::pair<std::int64_t, double>> got;
  while (const BagMessage* m = reader.next()) {
    EXPECT_EQ(m->topic, "/v");
    got.emplace_back(m->log_time_ns, std::get<msg::Vector3>(m->decode()).x);
  }
  EXPECT_EQ(got, (std::vector<std::pair<std::int64_t, double>>{{100, 1}, {200, 2}, {200, 2.5}, {300, 3}}));
  EXPECT_EQ(reader.report().messages, 4u);
}

TEST(SqliteBagReader, JazzyLayoutWithHashesAndDefinitions) {
  ::camstick::testing::TempDir dir;
  const auto db = dir.path() / "v4.db3";
  testing::run_sql(
      db,
      "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
      "INSERT INTO schema VALUES (4, 'jazzy');"
      "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL);"
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, serialization_format "
      "TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL, type_description_hash TEXT NOT NULL);"
      "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY, topic_type TEXT NOT NULL, encoding TEXT NOT NULL, "
      "encoded_message_definition TEXT NOT NULL, type_description_hash TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, data "
      "BLOB NOT NULL);"
      "INSERT INTO topics VALUES (3, '/v', 'geometry_msgs/msg/Vector3', 'cdr', '- history: 1', 'RIHS01_abc');"
      "INSERT INTO message_definitions VALUES (1, 'geometry_msgs/msg/Vector3', 'ros2msg', 'float64 x', "
      "'RIHS01_abc');" +
          testing::insert_message(1, 3, 5, vector3_hex(7)));
  SqliteBagReader reader(db);
  EXPECT_EQ(reader.schema_version(), 4);
  ASSERT_EQ(reader.topics().size(), 1u);
  EXPECT_EQ(reader.topics()[0].offered_qos_profiles, "- history: 1");
  EXPECT_EQ(reader.topics()[0].type_description_hash, "RIHS01_abc");
  EXPECT_EQ(reader.topics()[0].message_definition, "float64 x");
  const BagMessage* m = reader.next();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(std::get<msg::Vector3>(m->decode()).x, 7.0);
  EXPECT_EQ(reader.next(), nullptr);
}

TEST(SqliteBagReader, RefusesWhatIsNotARosbag2File) {
  ::camstick::testing::TempDir dir;
  const auto db = dir.path() / "bad.db3";
  testing::run_sql(db,
                   "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT, serialization_format TEXT);"
                   "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER, data BLOB);"
                   "INSERT INTO topics VALUES (1, '/v', 'geometry_msgs/msg/Vector3', 'cdr');" +
                       testing::insert_message(1, 9, 5, vector3_hex(7)));
  SqliteBagReader reader(db);
  try {
    reader.next();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.db3: messages row 1: topic_id 9 is in no row of table topics"));
  }

  const auto no_messages = dir.path() / "none.db3";
  testing::run_sql(no_messages, "CREATE TABLE topics(id INTEGER);");
  EXPECT_THAT(
      [&] {
        try {
          SqliteBagReader r(no_messages);
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("no table 'messages'"));

  const auto yaml = dir.path() / "text.db3";
  std::ofstream(yaml) << "this is not a database, it is long enough to have a header of sorts............\n";
  EXPECT_THROW(SqliteBagReader{yaml}, InputError);

  const auto json = dir.path() / "json.db3";
  testing::run_sql(json,
                   "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT, serialization_format TEXT);"
                   "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER, data BLOB);"
                   "INSERT INTO topics VALUES (1, '/v', 'x', 'json');");
  EXPECT_THROW(SqliteBagReader{json}, InputError);
}

}  // namespace
}  // namespace camstick::ros2
