// The dataset import and export against the MCAP project's and Foxglove's own libraries:
//  (a) a libsurvive_ros2-shaped recording written by @mcap/core with messages serialised by
//      @foxglove/rosmsg2-serialization imports to the tracker poses composed in
//      JavaScript (world -> libsurvive_world -> serial, quaternion products there) and to
//      the IMU samples it holds, each tracker's from the one shared IMU topic;
//  (b) camstick's export of a dataset is read by @mcap/core's readers with CRC validation
//      and decoded by rosmsg2-serialization from the schemas camstick embedded, to the
//      dataset's own stamps, poses, IMU samples, image bytes and dataset.yaml.
#include <gtest/gtest.h>

#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "drivers/ros1/carried_dataset.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/ros2/recording_export.h"
#include "drivers/ros2/recording_import.h"
#include "drivers/tf/tracker_presets.h"
#include "tests/drivers/ros2/dataset_fixture.h"
#include "tests/drivers/ros2/node_support.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_json;
using testing::run_node;

std::int64_t ns_of(const json& decimal) { return std::stoll(decimal.get<std::string>()); }
std::int64_t ns_of_time(const json& t) {
  return std::int64_t{t["sec"].get<std::int32_t>()} * 1'000'000'000 + t["nanosec"].get<std::int64_t>();
}

TEST(RecordingIndependentClients, ALibsurviveRos2RecordingOfTheMcapWriterImportsToTheComposedPoses) {
  CAMSTICK_REQUIRE_NODE();
  ::camstick::testing::TempDir dir;
  ASSERT_EQ(run_node("write_libsurvive.js", {dir.path().string()}, dir.path() / "node.log"), "");
  const json expected = read_json(dir.path() / "expected.json");
  const std::vector<std::string> serials = expected["trackers"];
  const drivers::TrackerNames names = drivers::resolve_tracker_preset("libsurvive_ros2", serials);
  RecordingImportOptions o;
  o.world_frame = names.world_frame;
  o.tracker_frames = names.tracker_frames;
  o.imus = std::vector<ImuSource>{{1, names.imu_topics[0], names.imu_frames[0]},
                                  {2, names.imu_topics[1], names.imu_frames[1]}};
  const RecordingImportSummary s = import_recording(dir.path() / "libsurvive.mcap", dir.path() / "ds", o);
  EXPECT_TRUE(s.refused.empty());
  EXPECT_EQ(s.other_messages.at("/libsurvive/joy [sensor_msgs/msg/Joy]"), 4);
  const Dataset d = io::load_dataset(dir.path() / "ds");
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(serials[k]);
    const Trajectory& c = k == 0 ? d.controller_1 : d.controller_2;
    const json& poses = expected["poses"][k];
    ASSERT_EQ(c.size(), poses.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      ASSERT_EQ(d.metadata.time_origin_ns + std::llround(c[i].t_s * 1e9), ns_of(poses[i]["stamp"])) << i;
      const Eigen::Vector3d t(poses[i]["t"][0], poses[i]["t"][1], poses[i]["t"][2]);
      const Eigen::Quaterniond q(poses[i]["q"][3], poses[i]["q"][0], poses[i]["q"][1], poses[i]["q"][2]);
      EXPECT_LT((c[i].pose.translation() - t).norm(), 1e-12) << i;
      EXPECT_LT((c[i].pose.linear() - q.normalized().toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-12) << i;
    }
    const std::vector<ImuSample>& imu = d.imu.at(k + 1);
    const json& samples = expected["imu"][k];
    ASSERT_EQ(imu.size(), samples.size());
    for (std::size_t i = 0; i < imu.size(); ++i) {
      ASSERT_EQ(d.metadata.time_origin_ns + std::llround(imu[i].t_s * 1e9), ns_of(samples[i]["stamp"])) << i;
      for (int a = 0; a < 3; ++a) {
        // tracking/imu_<d>.csv keeps 12 significant digits.
        const double gyro = samples[i]["gyro"][a], accel = samples[i]["accel"][a];
        EXPECT_NEAR(imu[i].gyro_rad_s[a], gyro, 1e-11 * std::max(1.0, std::abs(gyro))) << i;
        EXPECT_NEAR(imu[i].accel_m_s2[a], accel, 1e-11 * std::max(1.0, std::abs(accel))) << i;
      }
    }
  }
}

TEST(RecordingIndependentClients, CamsticksExportIsReadByTheMcapReadersToTheDatasetsValues) {
  CAMSTICK_REQUIRE_NODE();
  ::camstick::testing::TempDir dir;
  const fs::path dataset = testing::write_fixture_dataset(dir.path() / "ds");
  const Dataset d = io::load_dataset(dataset);
  export_mcap(d, read_fused_outputs(d), dir.path() / "ds.mcap");
  ASSERT_EQ(run_node("read_mcap.js", {(dir.path() / "ds.mcap").string(), (dir.path() / "read.json").string()},
                     dir.path() / "node.log"),
            "");
  const json read = read_json(dir.path() / "read.json");
  EXPECT_EQ(read["profile"], "ros2");
  const std::int64_t origin = d.metadata.time_origin_ns;
  std::array<std::size_t, 2> tf{};
  std::map<int, std::size_t> imu;
  std::size_t images = 0;
  bool carried = false;
  for (const json& m : read["messages"]) {
    const std::string topic = m["topic"];
    const json& v = m["value"];
    if (topic == "/camstick/dataset") {
      EXPECT_EQ(v["data"].get<std::string>(), drivers::format_carried_dataset(origin, d.metadata));
      EXPECT_EQ(ns_of(m["log_time"]), origin + std::llround(d.controller_1.front().t_s * 1e9));
      carried = true;
    }
    if (topic == "/tf" && v["transforms"][0]["child_frame_id"] != "camera") {
      const int k = v["transforms"][0]["child_frame_id"] == "controller_1" ? 0 : 1;
      const StampedPose& p = (k == 0 ? d.controller_1 : d.controller_2)[tf[k]++];
      const json& t = v["transforms"][0];
      EXPECT_EQ(t["header"]["frame_id"], "world");
      EXPECT_EQ(ns_of_time(t["header"]["stamp"]), origin + std::llround(p.t_s * 1e9));
      EXPECT_EQ(ns_of(m["log_time"]), ns_of_time(t["header"]["stamp"]));
      const json& tr = t["transform"]["translation"];
      EXPECT_LT((Eigen::Vector3d(tr["x"], tr["y"], tr["z"]) - p.pose.translation()).norm(), 1e-15);
      const json& q = t["transform"]["rotation"];
      const Eigen::Quaterniond rotation(q["w"].get<double>(), q["x"].get<double>(), q["y"].get<double>(),
                                        q["z"].get<double>());
      // The matrix went through a quaternion: a few ulp of rounding.
      EXPECT_LT((rotation.toRotationMatrix() - p.pose.linear()).cwiseAbs().maxCoeff(), 1e-14);
    }
    if (m["type"] == "sensor_msgs/msg/Imu") {
      const int device = topic == "/camera/imu" ? 0 : topic == "/controller_1/imu" ? 1 : 2;
      const ImuSample& s = d.imu.at(device)[imu[device]++];
      EXPECT_EQ(ns_of_time(v["header"]["stamp"]), origin + std::llround(s.t_s * 1e9));
      EXPECT_EQ(v["angular_velocity"]["z"].get<double>(), s.gyro_rad_s.z());
      EXPECT_EQ(v["linear_acceleration"]["y"].get<double>(), s.accel_m_s2.y());
      EXPECT_EQ(v["orientation_covariance"][0].get<double>(), -1.0);  // REP 145: no orientation
    }
    if (topic == "/camera/image_raw/compressed") {
      const ImageStamp& image = d.images[images++];
      EXPECT_EQ(v["format"], "png");
      const std::string png = io::read_file(dataset / "images" / image.file);
      EXPECT_EQ(v["data"].get<std::vector<std::uint8_t>>(), std::vector<std::uint8_t>(png.begin(), png.end()));
    }
    if (topic == "/camera/camera_info") {
      EXPECT_EQ(v["distortion_model"], "equidistant");
      EXPECT_EQ(v["k"][4].get<double>(), d.metadata.camera->fy_px);
    }
  }
  EXPECT_TRUE(carried);
  EXPECT_EQ(tf[0], d.controller_1.size());
  EXPECT_EQ(tf[1], d.controller_2.size());
  EXPECT_EQ(imu[0] + imu[1] + imu[2], d.imu.at(0).size() * 3);
  EXPECT_EQ(images, d.images.size());
}

}  // namespace
}  // namespace camstick::ros2
