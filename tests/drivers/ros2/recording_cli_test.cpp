// `camstick import` and `camstick export` on ROS 2 recordings as a user runs them: export
// then import gives the dataset back; `--preset libsurvive_ros2 --trackers A,B` is all a
// libsurvive_ros2 recording needs; bad input exits 2 with one line naming the file, the
// record or topic and what was expected, and leaves no dataset: a damaged chunk, a bad CRC,
// an unknown compression, an unknown schema, an unknown type on a used topic, a tf tree
// without a path to a tracker. A cut file (recorder killed) imports its complete messages
// with a warning stating the bytes lost. --mcap replaces only an MCAP camstick wrote.
#include <gtest/gtest.h>

#include <cstring>

#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "drivers/ros2/mcap_records.h"
#include "drivers/ros2/recording_export.h"
#include "tests/drivers/ros2/dataset_fixture.h"
#include "tests/drivers/ros2/mcap_test_support.h"
#include "tests/drivers/ros2/recording_fixture.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

namespace fs = std::filesystem;
using camstick::testing::CommandRun;
using camstick::testing::run_camstick;
using camstick::testing::TempDir;
using testing::Bytes;

/// The lines of `output` that start with `prefix`.
std::vector<std::string> lines_with(const std::string& output, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) out.push_back(line);
  }
  return out;
}

/// Exit 2, exactly one error line holding every one of `parts`, and no dataset written.
void expect_refused(const CommandRun& r, const fs::path& out, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::vector<std::string> errors = lines_with(r.output, "camstick: error: ");
  ASSERT_EQ(errors.size(), 1u) << r.output;
  for (const std::string& part : parts) EXPECT_NE(errors[0].find(part), std::string::npos) << errors[0];
  EXPECT_FALSE(fs::exists(out / "dataset.yaml"));
}

/// A camstick export of the fixture dataset (`compression` of its chunks).
fs::path exported(const TempDir& tmp, const std::string& name, McapCompression compression) {
  const fs::path dataset = testing::write_fixture_dataset(tmp.path() / ("dataset_" + name));
  const Dataset d = io::load_dataset(dataset);
  McapWriterOptions o;
  o.compression = compression;
  o.chunk_bytes = 16 * 1024;
  const fs::path file = tmp.path() / (name + ".mcap");
  McapWriter writer(file, o);
  export_recording(d, {}, writer);
  return file;
}

/// Offset of the first Chunk record (camstick's writer puts it right after the Header).
std::size_t first_chunk(const Bytes& b) {
  std::size_t at = 8;
  while (b[at] != static_cast<std::uint8_t>(mcap::Opcode::kChunk)) {
    std::uint64_t length;
    std::memcpy(&length, &b[at + 1], 8);
    at += 9 + length;
  }
  return at;
}

/// Offset of the first Chunk's records (after its times, size, CRC and compression).
std::size_t first_chunk_records(const Bytes& b) {
  const std::size_t chunk = first_chunk(b);
  std::uint32_t compression_length;
  std::memcpy(&compression_length, &b[chunk + 9 + 28], 4);
  return chunk + 9 + 28 + 4 + compression_length + 8;
}

TEST(Ros2Cli, ExportThenImportGivesTheDatasetBack) {
  TempDir tmp;
  const fs::path dataset = testing::write_fixture_dataset(tmp.path() / "ds");
  const CommandRun e = run_camstick({"export", dataset.string(), "--mcap", (tmp.path() / "ds.mcap").string(),
                                     "--rosbag2", (tmp.path() / "ds_bag").string()});
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_NE(e.output.find("mcap -> "), std::string::npos) << e.output;
  for (const std::string source : {"ds.mcap", "ds_bag"}) {
    const fs::path out = tmp.path() / ("back_" + source);
    const CommandRun i = run_camstick({"import", (tmp.path() / source).string(), "--out", out.string()});
    ASSERT_EQ(i.exit_code, 0) << i.output;
    EXPECT_NE(i.output.find("dataset.yaml carried by a camstick export"), std::string::npos) << i.output;
    EXPECT_EQ(io::read_file(dataset / "dataset.yaml"), io::read_file(out / "dataset.yaml"));
    EXPECT_EQ(io::load_dataset(out).controller_2.size(), io::load_dataset(dataset).controller_2.size());
  }
  // Both outputs are camstick's own now: the same export replaces them.
  EXPECT_EQ(run_camstick({"export", dataset.string(), "--mcap", (tmp.path() / "ds.mcap").string(), "--rosbag2",
                          (tmp.path() / "ds_bag").string()})
                .exit_code,
            0);
}

TEST(Ros2Cli, AnMcapCamstickDidNotWriteIsNeverReplaced) {
  TempDir tmp;
  const fs::path dataset = testing::write_fixture_dataset(tmp.path() / "ds");
  testing::write_mcap(tmp.path() / "robot.mcap", {{"/tf", 5, msg::TFMessage{}}});
  const std::string before = io::read_file(tmp.path() / "robot.mcap");
  const CommandRun r = run_camstick({"export", dataset.string(), "--mcap", (tmp.path() / "robot.mcap").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--mcap"), std::string::npos) << r.output;
  EXPECT_EQ(io::read_file(tmp.path() / "robot.mcap"), before);
  const CommandRun inside = run_camstick({"export", dataset.string(), "--rosbag2", (dataset / "bag").string()});
  EXPECT_EQ(inside.exit_code, 2) << inside.output;
  EXPECT_FALSE(fs::exists(dataset / "bag"));
}

TEST(Ros2Cli, APresetAndTwoSerialsImportALibsurviveRos2Recording) {
  TempDir tmp;
  std::vector<testing::Recorded> m;
  const Pose T_world_lsw = testing::pose_of({1, 2, 0.5}, Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2));
  m.push_back({"/tf_static", 1, msg::TFMessage{{testing::transform(0, "world", "libsurvive_world", T_world_lsw)}}});
  for (int i = 0; i < 500; ++i) {
    const std::int64_t t = 3'000'000'000 + std::int64_t{i} * 2'000'000;
    const std::string serial = i % 2 ? "LHR-B" : "LHR-A";
    const Pose T = testing::pose_of({0.001 * i, 0, 1}, Eigen::Quaterniond(1, 0, 0, 0.001 * i));
    m.push_back({"/tf", t + 5, msg::TFMessage{{testing::transform(t, "libsurvive_world", serial, T)}}});
  }
  testing::write_mcap(tmp.path() / "run.mcap", m);
  const fs::path out = tmp.path() / "ds";
  const CommandRun r = run_camstick({"import", (tmp.path() / "run.mcap").string(), "--out", out.string(), "--preset",
                                     "libsurvive_ros2", "--trackers", "LHR-A,LHR-B"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tf: controller 1: world -> libsurvive_world -> LHR-A"), std::string::npos) << r.output;
  EXPECT_EQ(io::load_dataset(out).controller_1.size(), 250u);
  // The launch file's `record` takes /tf and /tf_static only: the preset's IMU topic is optional, and said missing.
  EXPECT_NE(r.output.find("imu 1: no samples on /libsurvive/imu [frame LHR-A_imu]"), std::string::npos) << r.output;
  // No serials: the preset says what it needs.
  const CommandRun no_serials = run_camstick({"import", (tmp.path() / "run.mcap").string(), "--out",
                                              (tmp.path() / "ds2").string(), "--preset", "libsurvive_ros2"});
  expect_refused(no_serials, tmp.path() / "ds2", {"--preset libsurvive_ros2 needs --trackers SERIAL1,SERIAL2"});
}

TEST(Ros2Cli, ATfTreeWithoutAPathToATrackerNamesTheFramesSeen) {
  TempDir tmp;
  std::vector<testing::Recorded> m;
  for (int i = 0; i < 50; ++i) {
    const std::int64_t t = 3'000'000'000 + std::int64_t{i} * 4'000'000;
    m.push_back({"/tf", t,
                 msg::TFMessage{{testing::transform(t, "libsurvive_world", "LHR-A", Pose::Identity()),
                                 testing::transform(t, "odom", "LHR-B", Pose::Identity())}}});
  }
  testing::write_mcap(tmp.path() / "run.mcap", m);
  const fs::path out = tmp.path() / "ds";
  expect_refused(run_camstick({"import", (tmp.path() / "run.mcap").string(), "--out", out.string(), "--world-frame",
                               "libsurvive_world", "--controller-frames", "LHR-A,LHR-B"}),
                 out, {"run.mcap", "LHR-B", "odom", "libsurvive_world", "/tf [tf2_msgs/msg/TFMessage]"});
}

TEST(Ros2Cli, ADamagedChunkIsExitTwoNamingTheChunk) {
  TempDir tmp;
  const fs::path file = exported(tmp, "zstd", McapCompression::kZstd);
  Bytes b = testing::read_file(file);
  const std::size_t records = first_chunk_records(b);
  for (std::size_t i = records + 20; i < records + 60; ++i) b[i] ^= 0x5a;
  testing::write_file(file, b);
  expect_refused(run_camstick({"import", file.string(), "--out", (tmp.path() / "ds").string()}), tmp.path() / "ds",
                 {"zstd.mcap", fmt::format("Chunk at offset {}", first_chunk(b))});
}

TEST(Ros2Cli, ABadCrcIsExitTwoNamingTheChunk) {
  TempDir tmp;
  const fs::path file = exported(tmp, "plain", McapCompression::kNone);
  Bytes b = testing::read_file(file);
  b[first_chunk_records(b) + 5000] ^= 0x01;  // one bit of a message in the first chunk
  testing::write_file(file, b);
  expect_refused(run_camstick({"import", file.string(), "--out", (tmp.path() / "ds").string()}), tmp.path() / "ds",
                 {"plain.mcap", fmt::format("Chunk at offset {}", first_chunk(b)), "CRC"});
}

TEST(Ros2Cli, AnUnknownCompressionIsExitTwoNamingIt) {
  TempDir tmp;
  const fs::path file = exported(tmp, "zstd", McapCompression::kZstd);
  Bytes b = testing::read_file(file);
  const std::size_t chunk = first_chunk(b);
  ASSERT_EQ(std::string(b.begin() + chunk + 9 + 32, b.begin() + chunk + 9 + 36), "zstd");
  b[chunk + 9 + 35] = 'x';
  testing::write_file(file, b);
  expect_refused(run_camstick({"import", file.string(), "--out", (tmp.path() / "ds").string()}), tmp.path() / "ds",
                 {"zstd.mcap", "compression 'zstx'", "expected"});
}

TEST(Ros2Cli, AnUnknownSchemaIsExitTwoNamingTheTopic) {
  TempDir tmp;
  testing::RawMcap raw;
  raw.add(mcap::Schema{1, "camstick.Pose", "protobuf", "syntax = \"proto3\";"})
      .add(testing::cdr_channel(1, 1, "/robot/pose"))
      .close();
  const fs::path file = raw.write(tmp.path() / "proto.mcap");
  expect_refused(run_camstick({"import", file.string(), "--out", (tmp.path() / "ds").string()}), tmp.path() / "ds",
                 {"proto.mcap", "/robot/pose", "protobuf"});
  // A ros2msg schema of a type camstick does not know, on the topic that must carry tf.
  testing::RawMcap other;
  other.add(mcap::Schema{1, "my_msgs/msg/Transforms", "ros2msg", "float64 x\n"})
      .add(testing::cdr_channel(1, 1, "/tf"))
      .add(mcap::Message{1, 0, 7, 7, encode_cdr(msg::Vector3{})})
      .close();
  const fs::path file2 = other.write(tmp.path() / "other.mcap");
  expect_refused(run_camstick({"import", file2.string(), "--out", (tmp.path() / "ds").string()}), tmp.path() / "ds",
                 {"other.mcap", "topic /tf is my_msgs/msg/Transforms (expected tf2_msgs/msg/TFMessage)"});
}

TEST(Ros2Cli, ACutFileImportsItsCompleteMessagesWithAWarningOfTheBytesLost) {
  TempDir tmp;
  const fs::path file = exported(tmp, "cut", McapCompression::kNone);
  Bytes b = testing::read_file(file);
  const std::size_t kept = b.size() * 6 / 10;
  b.resize(kept);  // the recorder was killed mid-chunk
  testing::write_file(file, b);
  const fs::path out = tmp.path() / "ds";
  const CommandRun r = run_camstick({"import", file.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> warnings = lines_with(r.output, "camstick: warning: ");
  ASSERT_FALSE(warnings.empty()) << r.output;
  EXPECT_NE(warnings[0].find("cut.mcap"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("bytes lost"), std::string::npos) << warnings[0];
  const Dataset full = io::load_dataset(tmp.path() / "dataset_cut");
  const Dataset d = io::load_dataset(out);
  EXPECT_GT(d.controller_1.size(), 100u);
  EXPECT_LT(d.controller_1.size(), full.controller_1.size());
  // What it has is exactly what was recorded.
  for (std::size_t i = 0; i < d.controller_1.size(); ++i) {
    ASSERT_EQ(std::llround(d.controller_1[i].t_s * 1e9), std::llround(full.controller_1[i].t_s * 1e9));
  }
  EXPECT_NE(d.metadata.source, "");
}

}  // namespace
}  // namespace camstick::ros2
