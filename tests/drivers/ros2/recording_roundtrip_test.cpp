// A dataset exported as a ROS 2 recording (MCAP, rosbag2 sqlite3) and imported again comes
// back exactly: every stamp to the ns, every pose to 1e-9, the IMU files, the image stamps,
// names and PNG bytes, and dataset.yaml byte for byte. The fused outputs travel as tf and
// PoseWithCovarianceStamped; the pose topics carry the same samples as tf.
#include <gtest/gtest.h>

#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/io/output_set.h"
#include "drivers/ros2/bag_directory.h"
#include "drivers/ros2/mcap_reader.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/ros2/recording_export.h"
#include "drivers/ros2/recording_import.h"
#include "tests/drivers/ros2/dataset_fixture.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

namespace fs = std::filesystem;
using camstick::testing::TempDir;

std::int64_t ns(double t_s) { return std::llround(t_s * 1e9); }

void expect_same_trajectory(const Trajectory& a, const Trajectory& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_FALSE(a.empty()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(ns(a[k].t_s), ns(b[k].t_s)) << what << " " << k;
    ASSERT_LT((a[k].pose.matrix() - b[k].pose.matrix()).cwiseAbs().maxCoeff(), 1e-9) << what << " " << k;
  }
}

/// The two datasets hold the same files (vision/, truth/ and fused/ aside, which the
/// export does not carry back).
void expect_same_dataset(const fs::path& original_dir, const fs::path& imported_dir) {
  const Dataset a = io::load_dataset(original_dir);
  const Dataset b = io::load_dataset(imported_dir);
  EXPECT_EQ(io::read_file(original_dir / "dataset.yaml"), io::read_file(imported_dir / "dataset.yaml"));
  expect_same_trajectory(a.controller_1, b.controller_1, "controller 1");
  expect_same_trajectory(a.controller_2, b.controller_2, "controller 2");
  ASSERT_EQ(a.imu.size(), b.imu.size());
  for (const auto& [device, samples] : a.imu) {
    SCOPED_TRACE("imu " + std::to_string(device));
    // The CSV's 12 significant digits come back as the same text.
    const std::string file = fmt::format("tracking/imu_{}.csv", device);
    const std::string text_a = io::read_file(original_dir / file), text_b = io::read_file(imported_dir / file);
    EXPECT_EQ(text_a.substr(text_a.find('\n')), text_b.substr(text_b.find('\n')));
    ASSERT_EQ(samples.size(), b.imu.at(device).size());
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (std::size_t k = 0; k < a.images.size(); ++k) {
    EXPECT_EQ(ns(a.images[k].t_s), ns(b.images[k].t_s)) << k;
    EXPECT_EQ(a.images[k].file, b.images[k].file) << k;
    const fs::path png_a = original_dir / "images" / a.images[k].file,
                   png_b = imported_dir / "images" / b.images[k].file;
    ASSERT_EQ(fs::exists(png_a), fs::exists(png_b)) << k;
    if (fs::exists(png_a)) {
      EXPECT_EQ(io::read_file(png_a), io::read_file(png_b)) << k;
    }
  }
}

TEST(Ros2RoundTrip, DatasetToMcapToDatasetIsExact) {
  TempDir tmp;
  const fs::path original = testing::write_fixture_dataset(tmp.path() / "original");
  const Dataset d = io::load_dataset(original);
  const RecordingExportSummary e = export_mcap(d, read_fused_outputs(d), tmp.path() / "run.mcap");
  EXPECT_EQ(e.messages.at("/tf"), static_cast<long>(d.controller_1.size() + d.controller_2.size() + 100));
  EXPECT_EQ(e.images_with_pixels, 12);
  EXPECT_TRUE(is_exported_mcap(tmp.path() / "run.mcap"));
  const RecordingImportSummary s = import_recording(tmp.path() / "run.mcap", tmp.path() / "imported", {});
  EXPECT_TRUE(s.carried_dataset);
  EXPECT_EQ(s.storage, "MCAP");
  EXPECT_EQ(s.time_origin_ns, d.metadata.time_origin_ns);
  EXPECT_EQ(s.camera_topic, "/camera/image_raw/compressed");
  EXPECT_TRUE(s.refused.empty());
  EXPECT_EQ(s.out_of_order[0] + s.out_of_order[1] + s.images_out_of_order, 0);
  expect_same_dataset(original, tmp.path() / "imported");
  EXPECT_TRUE(io::is_output_set(tmp.path() / "imported"));
}

TEST(Ros2RoundTrip, DatasetToRosbag2ToDatasetIsExact) {
  TempDir tmp;
  const fs::path original = testing::write_fixture_dataset(tmp.path() / "original");
  const Dataset d = io::load_dataset(original);
  export_rosbag2(d, read_fused_outputs(d), tmp.path() / "run_bag", "camstick export");
  // What `ros2 bag record -o run_bag` leaves: run_bag/metadata.yaml and run_bag/run_bag_0.db3.
  EXPECT_TRUE(fs::is_regular_file(tmp.path() / "run_bag/run_bag_0.db3"));
  const BagDirectoryReader reader(tmp.path() / "run_bag");
  ASSERT_TRUE(reader.metadata());
  EXPECT_EQ(reader.metadata()->storage_identifier, "sqlite3");
  EXPECT_EQ(reader.metadata()->relative_file_paths, std::vector<std::string>{"run_bag_0.db3"});
  const RecordingImportSummary s = import_recording(tmp.path() / "run_bag", tmp.path() / "imported", {});
  EXPECT_TRUE(s.carried_dataset);
  EXPECT_EQ(s.storage, "rosbag2 directory of 1 sqlite3 file");
  expect_same_dataset(original, tmp.path() / "imported");
  // The .db3 alone reads the same.
  import_recording(tmp.path() / "run_bag/run_bag_0.db3", tmp.path() / "from_db3", {});
  expect_same_dataset(original, tmp.path() / "from_db3");
}

TEST(Ros2RoundTrip, WithoutPngsTheImageStampsTravelAsCameraInfo) {
  TempDir tmp;
  testing::FixtureOptions o;
  o.pngs = false;
  o.camera = false;
  o.time_origin_ns = 0;  // a simulated dataset: t_s from 0, exported from ROS time 1 s
  const fs::path original = testing::write_fixture_dataset(tmp.path() / "original", o);
  const Dataset d = io::load_dataset(original);
  export_mcap(d, {}, tmp.path() / "run.mcap");
  const RecordingImportSummary s = import_recording(tmp.path() / "run.mcap", tmp.path() / "imported", {});
  EXPECT_EQ(s.camera_topic, "/camera/camera_info");
  EXPECT_EQ(s.time_origin_ns, 1'000'000'000);
  EXPECT_EQ(s.images_written, 0);
  expect_same_dataset(original, tmp.path() / "imported");
}

TEST(Ros2RoundTrip, ImagesWithoutAPngKeepTheirStampsAndNames) {
  TempDir tmp;
  testing::FixtureOptions o;
  o.png_missing_every = 3;
  const fs::path original = testing::write_fixture_dataset(tmp.path() / "original", o);
  const Dataset d = io::load_dataset(original);
  const RecordingExportSummary e = export_mcap(d, {}, tmp.path() / "run.mcap");
  EXPECT_EQ(e.images_with_pixels, 8);
  const RecordingImportSummary s = import_recording(tmp.path() / "run.mcap", tmp.path() / "imported", {});
  EXPECT_EQ(s.images, 12);
  EXPECT_EQ(s.images_written, 8);
  expect_same_dataset(original, tmp.path() / "imported");
}

TEST(Ros2RoundTrip, ThePoseTopicsCarryTheSamplesOfTf) {
  TempDir tmp;
  const fs::path original = testing::write_fixture_dataset(tmp.path() / "original");
  const Dataset d = io::load_dataset(original);
  export_mcap(d, {}, tmp.path() / "run.mcap");
  RecordingImportOptions o;
  o.controller_topics = std::array<std::string, 2>{"/camstick/controller_1/pose", "/camstick/controller_2/pose"};
  import_recording(tmp.path() / "run.mcap", tmp.path() / "imported", o);
  const Dataset b = io::load_dataset(tmp.path() / "imported");
  expect_same_trajectory(d.controller_1, b.controller_1, "controller 1");
  expect_same_trajectory(d.controller_2, b.controller_2, "controller 2");
}

TEST(Ros2RoundTrip, TheFusedPoseTravelsWithItsCovarianceAndAsTf) {
  TempDir tmp;
  const fs::path original = testing::write_fixture_dataset(tmp.path() / "original");
  const Dataset d = io::load_dataset(original);
  const FusedOutputs fused = read_fused_outputs(d);
  ASSERT_EQ(fused.per_image.size(), 12u);
  export_mcap(d, fused, tmp.path() / "run.mcap");
  McapReader reader(tmp.path() / "run.mcap");
  std::size_t row = 0, camera = 0;
  while (const BagMessage* m = reader.next()) {
    if (m->topic == "/camstick/camera_pose") {
      while (!fused.per_image[row].valid) ++row;
      const fusion::GroundTruthRow& r = fused.per_image[row++];
      const auto pose = std::get<msg::PoseWithCovarianceStamped>(m->decode());
      EXPECT_EQ(*stamp_ns(pose.header.stamp).value, d.metadata.time_origin_ns + ns(r.t_s));
      const Checked<PoseSample> s = sample_from_msg(pose, 0, d.metadata.time_origin_ns);
      ASSERT_TRUE(s);
      EXPECT_LT((s.value->T_W_H.matrix() - r.T_W_C.matrix()).cwiseAbs().maxCoeff(), 1e-12);
      ASSERT_TRUE(s.value->covariance);
      EXPECT_LT((*s.value->covariance - r.covariance).cwiseAbs().maxCoeff(), 1e-18);
    }
    if (m->topic == "/tf") {
      const auto tf = std::get<msg::TFMessage>(m->decode());
      if (tf.transforms[0].child_frame_id != "camera") continue;
      const StampedPose& p = fused.camera[camera++];
      EXPECT_EQ(*stamp_ns(tf.transforms[0].header.stamp).value, d.metadata.time_origin_ns + ns(p.t_s));
      EXPECT_LT((pose_from_msg(tf.transforms[0].transform).value->matrix() - p.pose.matrix()).cwiseAbs().maxCoeff(),
                1e-12);
    }
  }
  EXPECT_EQ(row, 12u);
  EXPECT_EQ(camera, fused.camera.size());
}

TEST(Ros2RoundTrip, OnlyCamsticksOwnMcapIsRecognisedAsAnExport) {
  TempDir tmp;
  McapWriter foreign(tmp.path() / "foreign.mcap");
  foreign.add_topic({"/tf", "tf2_msgs/msg/TFMessage", QosProfile::publisher_default()});
  foreign.close();
  EXPECT_FALSE(is_exported_mcap(tmp.path() / "foreign.mcap"));
  io::write_file_atomically(tmp.path() / "notes.mcap", "my notes");
  EXPECT_FALSE(is_exported_mcap(tmp.path() / "notes.mcap"));
  EXPECT_FALSE(is_exported_mcap(tmp.path() / "missing.mcap"));
}

}  // namespace
}  // namespace camstick::ros2
