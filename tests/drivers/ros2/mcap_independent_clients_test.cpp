// camstick's MCAP and CDR against the MCAP project's and Foxglove's own libraries (npm,
// pinned in js/package-lock.json, installed into the build tree by `npm ci`):
//  (a) files written by @mcap/core's writer (chunked zstd, chunked lz4, unchunked,
//      without summary) holding messages serialised by @foxglove/rosmsg2-serialization
//      (one big-endian, by @foxglove/cdr) decode in camstick to exactly the values written;
//  (b) camstick's MCAP files are read by @mcap/core's readers with CRC validation and
//      decoded by rosmsg2-serialization from the schema text camstick embedded, to
//      exactly the values camstick wrote.
#include <gtest/gtest.h>

#include <fstream>

#include "drivers/ros2/mcap_reader.h"
#include "drivers/ros2/mcap_writer.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/ros2/message_codec.h"
#include "tests/drivers/ros2/node_support.h"
#include "tests/drivers/ros2/ros2_json_support.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

namespace fs = std::filesystem;
using testing::json;
using testing::to_json;

using testing::read_json;
using testing::run_node;

TEST(McapIndependentClients, FilesOfTheMcapWriterAndFoxglovesSerializerDecodeExactly) {
  CAMSTICK_REQUIRE_NODE();
  ::camstick::testing::TempDir dir;
  ASSERT_EQ(run_node("write_fixtures.js", {dir.path().string()}, dir.path() / "node.log"), "");
  const json expected = read_json(dir.path() / "expected.json")["messages"];
  ASSERT_GT(expected.size(), 250u);
  for (const char* name : {"chunked_zstd.mcap", "chunked_lz4.mcap", "unchunked.mcap", "no_summary.mcap"}) {
    SCOPED_TRACE(name);
    McapReader reader(dir.path() / name);
    std::size_t i = 0;
    while (const BagMessage* m = reader.next()) {
      ASSERT_LT(i, expected.size());
      const json& e = expected[i];
      EXPECT_EQ(m->topic, e["topic"].get<std::string>());
      EXPECT_EQ(m->type_name, e["type"].get<std::string>());
      EXPECT_EQ(std::to_string(m->log_time_ns), e["log_time"].get<std::string>());
      EXPECT_EQ(to_json(m->decode()), e["value"]) << "message " << i << " on " << m->topic;
      ++i;
    }
    EXPECT_EQ(i, expected.size());
    EXPECT_TRUE(reader.complete());
    EXPECT_TRUE(reader.report().warnings.empty());
  }
}

std::vector<std::pair<std::string, DecodedMessage>> export_messages() {
  const std::int64_t origin = 1'703'549'740'000'000'000;
  msg::CameraInfo info;
  info.header = {time_from_ns(origin), "camera"};
  info.width = 1600;
  info.height = 1200;
  info.distortion_model = "equidistant";
  info.d = {0.01, -0.002, 0.0003, -0.00004};
  info.k = {800.5, 0, 799.25, 0, 801.125, 600.5, 0, 0, 1};
  info.roi.do_rectify = true;
  std::vector<std::pair<std::string, DecodedMessage>> out;
  out.emplace_back("/camera_info", info);
  out.emplace_back("/image", msg::Image{{time_from_ns(origin), "camera"}, 1, 4, "mono8", 0, 4, {0, 64, 128, 255}});
  out.emplace_back("/image/compressed", msg::CompressedImage{{time_from_ns(origin), "camera"}, "png", {137, 80, 78}});
  Matrix6d cov = Matrix6d::Identity() * 2.5e-7;
  cov(0, 4) = cov(4, 0) = 1e-8;
  for (int i = 0; i < 300; ++i) {
    const double t = i / 250.0;
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(std::sin(t), std::cos(t) * 0.3, 1.1 + 0.01 * i);
    T.linear() = Eigen::AngleAxisd(t, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    out.emplace_back("/tf", msg::TFMessage{{transform_stamped_msg(T, t, origin, "world", "controller_1"),
                                            transform_stamped_msg(T.inverse(), t, origin, "world", "controller_2")}});
    out.emplace_back("/camstick/camera_pose", pose_with_covariance_msg(T, cov, t, origin, "world"));
    out.emplace_back("/controller_1/pose", pose_stamped_msg(T, t, origin, "world"));
    ImuSample imu{t, 1, {0.1 * i, -0.2, 0.3}, {0.0, 0.01 * i, 9.81}};
    out.emplace_back("/controller_1/imu", imu_msg(imu, origin, "controller_1"));
  }
  out.emplace_back("/tf_static",
                   msg::TFMessage{{transform_stamped_msg(Pose::Identity(), 0, origin, "world", "libsurvive_world")}});
  out.emplace_back("/transform", transform_stamped_msg(Pose::Identity(), 0, origin, "world", "camera"));
  msg::DiagnosticArray diag;
  diag.header = {time_from_ns(origin), ""};
  diag.status = {{msg::DiagnosticStatus::kError, "camstick", "no target", "", {{"images", "0"}, {"é", "ü"}}}};
  out.emplace_back("/diagnostics", diag);
  return out;
}

TEST(McapIndependentClients, CamsticksMcapIsReadByTheMcapReadersAndFoxglovesDeserializer) {
  CAMSTICK_REQUIRE_NODE();
  ::camstick::testing::TempDir dir;
  const auto messages = export_messages();
  for (McapCompression compression : {McapCompression::kZstd, McapCompression::kNone}) {
    SCOPED_TRACE(compression == McapCompression::kZstd ? "zstd" : "uncompressed");
    const fs::path file = dir.path() / (compression == McapCompression::kZstd ? "zstd.mcap" : "none.mcap");
    McapWriterOptions options;
    options.compression = compression;
    options.chunk_bytes = 32 * 1024;
    McapWriter writer(file, options);
    std::vector<std::string> topics;
    for (const auto& [topic, m] : messages) {
      if (std::find(topics.begin(), topics.end(), topic) != topics.end()) continue;
      topics.push_back(topic);
      writer.add_topic({topic, std::string(type_name_of(m)),
                        topic == "/tf_static" ? QosProfile::static_broadcaster() : QosProfile::publisher_default()});
    }
    std::int64_t t = 1'703'549'740'000'000'000;
    std::vector<json> written;
    for (const auto& [topic, m] : messages) {
      writer.write(topic, ++t, encode_message(m));
      written.push_back({{"topic", topic},
                         {"type", std::string(type_name_of(m))},
                         {"log_time", std::to_string(t)},
                         {"value", to_json(m)}});
    }
    writer.close();
    ASSERT_EQ(run_node("read_mcap.js", {file.string(), (dir.path() / "read.json").string()}, dir.path() / "node.log"),
              "");
    const json read = read_json(dir.path() / "read.json");
    EXPECT_EQ(read["profile"], "ros2");
    EXPECT_EQ(read["qos"]["/tf_static"], offered_qos_profiles_text(QosProfile::static_broadcaster()));
    ASSERT_EQ(read["messages"].size(), written.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
      EXPECT_EQ(read["messages"][i], written[i]) << "message " << i;
    }
  }
}

}  // namespace
}  // namespace camstick::ros2
