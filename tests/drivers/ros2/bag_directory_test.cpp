// rosbag2 directories written by camstick and read back; split bags; what a killed
// recorder leaves; what is refused.
#include "drivers/ros2/bag_directory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/ros2/message_codec.h"
#include "drivers/ros2/sqlite_bag_reader.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<std::pair<std::int64_t, double>> write_bag(const fs::path& dir, BagStorage storage, int first, int n) {
  BagDirectoryWriter w(dir, storage);
  w.add_topic({"/v", "geometry_msgs/msg/Vector3", {}});
  w.add_topic({"/tf_static", "tf2_msgs/msg/TFMessage", QosProfile::static_broadcaster()});
  std::vector<std::pair<std::int64_t, double>> written;
  for (int i = first; i < first + n; ++i) {
    w.write("/v", 1000 * i, encode_cdr(msg::Vector3{i * 0.5, 0, 0}));
    written.emplace_back(1000 * i, i * 0.5);
  }
  w.close();
  return written;
}

void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

std::vector<std::pair<std::int64_t, double>> read_all(MessageStream& s) {
  std::vector<std::pair<std::int64_t, double>> got;
  while (const BagMessage* m = s.next()) got.emplace_back(m->log_time_ns, std::get<msg::Vector3>(m->decode()).x);
  return got;
}

TEST(BagDirectory, Sqlite3AndMcapDirectoriesRoundTrip) {
  ::camstick::testing::TempDir tmp;
  for (BagStorage storage : {BagStorage::kSqlite3, BagStorage::kMcap}) {
    const fs::path dir = tmp.path() / (storage == BagStorage::kSqlite3 ? "sq" : "mc");
    const auto written = write_bag(dir, storage, 0, 50);
    const std::string file = storage == BagStorage::kSqlite3 ? "sq_0.db3" : "mc_0.mcap";
    EXPECT_TRUE(fs::exists(dir / file));
    BagDirectoryReader reader(dir);
    EXPECT_EQ(read_all(reader), written);
    EXPECT_TRUE(reader.report().warnings.empty());
    ASSERT_TRUE(reader.metadata());
    EXPECT_EQ(reader.metadata()->message_count, 50u);
    EXPECT_EQ(reader.metadata()->duration_ns, 49'000);
    EXPECT_EQ(reader.metadata()->topics[0].message_count, 50u);
    EXPECT_EQ(reader.metadata()->topics[1].message_count, 0u);
    EXPECT_EQ(reader.metadata()->files[0].path, file);
    const auto stream = open_recording(dir / file);
    EXPECT_EQ(read_all(*stream), written);
  }
}

TEST(BagDirectory, TheDb3HasHumblesSchemaAndItsOwnMetadata) {
  ::camstick::testing::TempDir tmp;
  write_bag(tmp.path() / "b", BagStorage::kSqlite3, 0, 3);
  SqliteBagReader reader(tmp.path() / "b" / "b_0.db3");
  EXPECT_EQ(reader.schema_version(), 3);
  const std::vector<TopicInfo> topics = reader.topics();
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(topics[1].offered_qos_profiles, offered_qos_profiles_text(QosProfile::static_broadcaster()));
}

TEST(BagDirectory, SplitBagsAreReadFileAfterFileAndADirectoryWithoutMetadataWithAWarning) {
  ::camstick::testing::TempDir tmp;
  const auto first = write_bag(tmp.path() / "a", BagStorage::kSqlite3, 0, 10);
  const auto second = write_bag(tmp.path() / "b", BagStorage::kSqlite3, 10, 10);
  const fs::path split = tmp.path() / "split";
  fs::create_directories(split);
  fs::copy_file(tmp.path() / "a" / "a_0.db3", split / "split_0.db3");
  fs::copy_file(tmp.path() / "b" / "b_0.db3", split / "split_1.db3");
  std::ifstream in(tmp.path() / "a" / "metadata.yaml");
  std::string yaml((std::istreambuf_iterator<char>(in)), {});
  replace_once(yaml, "relative_file_paths:\n    - a_0.db3",
               "relative_file_paths:\n    - split_0.db3\n    - split_1.db3");
  yaml.erase(yaml.find("  files:"));  // a version 4 file list: no per-file statistics
  replace_once(yaml, "version: 5", "version: 4");
  std::ofstream(split / "metadata.yaml") << yaml;
  auto all = first;
  all.insert(all.end(), second.begin(), second.end());
  BagDirectoryReader reader(split);
  EXPECT_EQ(read_all(reader), all);
  EXPECT_EQ(reader.files().size(), 2u);

  // A killed recorder: no metadata.yaml; files ordered by their number (2 < 10).
  const fs::path killed = tmp.path() / "killed";
  fs::create_directories(killed);
  fs::copy_file(tmp.path() / "a" / "a_0.db3", killed / "killed_2.db3");
  fs::copy_file(tmp.path() / "b" / "b_0.db3", killed / "killed_10.db3");
  BagDirectoryReader partial(killed);
  EXPECT_EQ(read_all(partial), all);
  ASSERT_EQ(partial.report().warnings.size(), 1u);
  EXPECT_THAT(partial.report().warnings[0], HasSubstr("no metadata.yaml"));
  EXPECT_THAT(partial.report().warnings[0], HasSubstr("killed_2.db3, killed_10.db3"));
}

TEST(BagDirectory, RefusesCompressionMissingFilesAndEmptyDirectories) {
  ::camstick::testing::TempDir tmp;
  write_bag(tmp.path() / "c", BagStorage::kSqlite3, 0, 1);
  const auto error = [](const fs::path& dir) {
    try {
      BagDirectoryReader r(dir);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  std::ifstream in(tmp.path() / "c" / "metadata.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(in)), {});
  std::string compressed = yaml;
  replace_once(compressed, "compression_format: \"\"", "compression_format: zstd");
  std::ofstream(tmp.path() / "c" / "metadata.yaml") << compressed;
  EXPECT_THAT(error(tmp.path() / "c"), HasSubstr("compression_format 'zstd'"));

  std::ofstream(tmp.path() / "c" / "metadata.yaml") << yaml;
  fs::remove(tmp.path() / "c" / "c_0.db3");
  EXPECT_THAT(error(tmp.path() / "c"), HasSubstr("lists 'c_0.db3', which is not in"));

  fs::create_directories(tmp.path() / "empty");
  EXPECT_THAT(error(tmp.path() / "empty"), HasSubstr("no metadata.yaml and no .db3 or .mcap file"));
  EXPECT_THROW(BagDirectoryWriter(tmp.path() / "c", BagStorage::kSqlite3), InputError);  // not empty
}

}  // namespace
}  // namespace camstick::ros2
