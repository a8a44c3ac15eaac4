// camstick's import of ROS 2 recordings on recordings shaped as the drivers write them:
// libsurvive_ros2's tf (trackers on /tf under libsurvive_world, base stations on /tf_static,
// the user's static world -> libsurvive_world) composed exactly as an independent Eigen
// composition gives, its one IMU topic split by frame_id; refused values counted by reason
// and never written; stamps put back in order within the window; CameraInfo intrinsics,
// Image and CompressedImage as PNGs; named topics that are missing or of another type, and a
// tracker without a tf path, refused listing what the recording has; a recorder's directory
// without metadata.yaml; output sets checked before anything is read.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "drivers/ros2/recording_import.h"
#include "drivers/tf/tracker_presets.h"
#include "tests/drivers/ros2/recording_fixture.h"
#include "tests/support/temp_dir.h"

namespace camstick::ros2 {
namespace {

namespace fs = std::filesystem;
using camstick::testing::TempDir;
using testing::pose_of;
using testing::Recorded;
using testing::transform;

constexpr std::int64_t kWall = 1'718'000'000'000'000'000;  // receive times (the recorder's clock)
constexpr std::int64_t kDevice = 12'345'678'901;           // libsurvive's stamps: device time, 12.3 s

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Pose tracker_pose(int k, std::int64_t t_ns) {
  const double t = 1e-9 * static_cast<double>(t_ns - kDevice);
  return pose_of(Eigen::Vector3d(std::sin(t) + k, 0.2 * std::cos(3 * t), 1.0 + 0.1 * t),
                 Eigen::Quaterniond(Eigen::AngleAxisd(t * (k + 1), Eigen::Vector3d(k, 1, 2).normalized())));
}

/// 1 s of libsurvive_ros2: /tf at 250 Hz per tracker, /tf_static, /libsurvive/imu at 1 kHz
/// per device (three devices, two of them the trackers), /libsurvive/cfg.
struct LibsurviveRecording {
  Pose T_world_lsw =
      pose_of({0.5, -1.0, 2.0}, Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0, 0.6, 0.8))));
  std::vector<Recorded> messages;
  std::array<std::vector<std::pair<std::int64_t, Pose>>, 2> expected;  ///< T_world_tracker by stamp
  std::array<std::vector<std::pair<std::int64_t, msg::Imu>>, 2> imu;

  explicit LibsurviveRecording(bool with_world = true) {
    const std::array<std::string, 2> serial = {"LHR-0DFD3E1E", "LHR-8B1A2C3D"};
    messages.push_back(
        {"/tf_static", kWall,
         msg::TFMessage{{transform(kDevice, "libsurvive_world", "LHB-1", pose_of({2, 0, 2}, {1, 0, 0, 0})),
                         transform(kDevice, "libsurvive_world", "LHB-2", pose_of({-2, 0, 2}, {0, 0, 0, 1}))}}});
    if (with_world) {
      messages.push_back(
          {"/tf_static", kWall + 5,
           msg::TFMessage{{transform(1'718'000'000'000'000'000, "world", "libsurvive_world", T_world_lsw)}}});
    }
    messages.push_back({"/libsurvive/cfg", kWall + 7, msg::KeyValue{"LHR-0DFD3E1E", "{\"v\":\"0\"}"}});
    for (int i = 0; i < 1000; ++i) {
      const std::int64_t t = kDevice + std::int64_t{i} * 1'000'000;
      for (int d = 0; d < 3; ++d) {
        msg::Imu m;
        m.header = {time_from_ns(t + d * 100'000), d < 2 ? serial[d] + "_imu" : "LHR-FFFFFFFF_imu"};
        m.angular_velocity = {0.001 * i, -0.5 * d, std::sin(i * 0.01)};
        m.linear_acceleration = {0.1, 0.2 * d, 9.80665 + 1e-3 * i};
        messages.push_back({"/libsurvive/imu", kWall + t - kDevice + 300'000, m});
        if (d < 2) imu[d].push_back({t + d * 100'000, m});
      }
      for (int k = 0; k < 2; ++k) {
        if (i % 4 != 2 * k) continue;
        const std::int64_t stamp = t + 17;
        messages.push_back({"/tf", kWall + t - kDevice + 500'000,
                            msg::TFMessage{{transform(stamp, "libsurvive_world", serial[k], tracker_pose(k, stamp))}}});
        expected[k].push_back({stamp, T_world_lsw * tracker_pose(k, stamp)});
      }
    }
  }
};

RecordingImportOptions libsurvive_options() {
  const drivers::TrackerNames names =
      drivers::resolve_tracker_preset("libsurvive_ros2", {"LHR-0DFD3E1E", "LHR-8B1A2C3D"});
  RecordingImportOptions o;
  o.world_frame = names.world_frame;
  o.tracker_frames = names.tracker_frames;
  o.imus = std::vector<ImuSource>{{1, names.imu_topics[0], names.imu_frames[0]},
                                  {2, names.imu_topics[1], names.imu_frames[1]}};
  return o;
}

TEST(Ros2Import, ALibsurviveRos2RecordingGivesTheComposedPosesAndEachTrackersImu) {
  TempDir tmp;
  const LibsurviveRecording r;
  testing::write_mcap(tmp.path() / "run.mcap", r.messages);
  const RecordingImportSummary s = import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", libsurvive_options());
  const Dataset d = io::load_dataset(tmp.path() / "ds");
  // The origin is the whole second at or before the first stamp: 12 s of device time.
  EXPECT_EQ(s.time_origin_ns, 12'000'000'000);
  EXPECT_EQ(d.metadata.time_origin_ns, 12'000'000'000);
  EXPECT_EQ(d.metadata.source, "rosbag2");
  for (int k = 0; k < 2; ++k) {
    const Trajectory& c = k == 0 ? d.controller_1 : d.controller_2;
    ASSERT_EQ(c.size(), r.expected[k].size()) << k;
    for (std::size_t i = 0; i < c.size(); ++i) {
      ASSERT_EQ(std::llround(c[i].t_s * 1e9) + s.time_origin_ns, r.expected[k][i].first) << k << " " << i;
      ASSERT_LT((c[i].pose.matrix() - r.expected[k][i].second.matrix()).cwiseAbs().maxCoeff(), 1e-12) << k << " " << i;
    }
    const std::vector<ImuSample>& imu = d.imu.at(k + 1);
    ASSERT_EQ(imu.size(), r.imu[k].size());
    for (std::size_t i = 0; i < imu.size(); ++i) {
      const msg::Imu& m = r.imu[k][i].second;
      ASSERT_EQ(std::llround(imu[i].t_s * 1e9) + s.time_origin_ns, r.imu[k][i].first);
      EXPECT_NEAR(imu[i].gyro_rad_s.z(), m.angular_velocity.z, 1e-11);
      EXPECT_NEAR(imu[i].accel_m_s2.z(), m.linear_acceleration.z, 1e-11);
    }
  }
  EXPECT_EQ(d.imu.count(0), 0u);
  EXPECT_EQ(s.other_messages.at("/libsurvive/imu [frame_id LHR-FFFFFFFF_imu, no tracker's IMU]"), 1000);
  EXPECT_EQ(s.other_messages.at("/libsurvive/cfg [diagnostic_msgs/msg/KeyValue]"), 1);
  EXPECT_EQ(s.tf_paths[0], "world -> libsurvive_world -> LHR-0DFD3E1E");
  EXPECT_TRUE(s.refused.empty());
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(d.metadata.provenance.at("imu_1"),
            "/libsurvive/imu [frame LHR-0DFD3E1E_imu] (in the frame it is published in)");
}

TEST(Ros2Import, StreamsOfTwoClocksAreWarnedOf) {
  // libsurvive_ros2's device time (12.3 s) beside a camera stamped with the ROS clock (1.7e9 s).
  TempDir tmp;
  LibsurviveRecording r;
  for (int i = 0; i < 5; ++i) {
    msg::CameraInfo info;
    info.header = {time_from_ns(kWall + std::int64_t{i} * 100'000'000), "camera"};
    r.messages.push_back({"/camera/camera_info", kWall + std::int64_t{i} * 100'000'000 + 1, info});
  }
  testing::write_mcap(tmp.path() / "run.mcap", r.messages);
  const RecordingImportSummary s = import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", libsurvive_options());
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("IMU 1 starts at 12345678901 ns and the camera at 1718000000000000000 ns"),
            std::string::npos)
      << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("different clocks"), std::string::npos) << s.warnings[0];
  EXPECT_EQ(io::load_dataset(tmp.path() / "ds").metadata.provenance.count("clocks"), 1u);
  EXPECT_EQ(s.images, 5);
}

TEST(Ros2Import, WithoutTheWorldTransformTheErrorNamesTheFramesAndTopicsSeen) {
  TempDir tmp;
  const LibsurviveRecording r(false);
  testing::write_mcap(tmp.path() / "run.mcap", r.messages);
  const std::string e =
      error_of([&] { import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", libsurvive_options()); });
  EXPECT_NE(e.find("run.mcap"), std::string::npos) << e;
  EXPECT_NE(e.find("LHR-0DFD3E1E"), std::string::npos) << e;
  EXPECT_NE(e.find("libsurvive_world (root)"), std::string::npos) << e;
  EXPECT_NE(e.find("/libsurvive/imu [sensor_msgs/msg/Imu]"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(tmp.path() / "ds"));
  // With the driver's own world frame it imports.
  RecordingImportOptions o = libsurvive_options();
  o.world_frame = "libsurvive_world";
  EXPECT_EQ(import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", o).samples[0], 250);
}

TEST(Ros2Import, RefusedValuesAreCountedByReasonAndNeverWritten) {
  TempDir tmp;
  std::vector<Recorded> m;
  const Pose T = pose_of({1, 2, 3}, {1, 0, 0, 0});
  for (int i = 0; i < 40; ++i) {
    const std::int64_t t = kWall + std::int64_t{i} * 4'000'000;
    msg::TFMessage tf{{transform(t, "world", "controller_1", T), transform(t, "world", "controller_2", T)}};
    if (i == 3) tf.transforms[0].transform.translation.x = std::nan("");
    if (i == 4) tf.transforms[1].transform.rotation = {0, 0, 0, 1.1};
    if (i == 5) tf.transforms[0].header.stamp = {0, 0};
    if (i == 6) tf.transforms[1].header.stamp.nanosec = 1'000'000'005;
    m.push_back({"/tf", t, tf});
    msg::Imu imu;
    imu.header = {time_from_ns(t), "controller_1"};
    imu.linear_acceleration.z = i == 7 ? INFINITY : 9.81;
    m.push_back({"/controller_1/imu", t, imu});
  }
  testing::write_mcap(tmp.path() / "run.mcap", m);
  const RecordingImportSummary s = import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", {});
  EXPECT_EQ(s.refused.at("/tf [world -> controller_1]: non_finite_position"), 1);
  EXPECT_EQ(s.refused.at("/tf [world -> controller_2]: non_unit_quaternion"), 1);
  EXPECT_EQ(s.refused.at("/tf [world -> controller_1]: zero_stamp"), 1);
  EXPECT_EQ(s.refused.at("/tf [world -> controller_2]: nanosec_out_of_range"), 1);
  EXPECT_EQ(s.refused.at("/controller_1/imu [controller_1]: non_finite_imu"), 1);
  EXPECT_EQ(s.refused.size(), 5u);
  const Dataset d = io::load_dataset(tmp.path() / "ds");
  EXPECT_EQ(d.controller_1.size(), 38u);
  EXPECT_EQ(d.controller_2.size(), 38u);
  EXPECT_EQ(d.imu.at(1).size(), 39u);
  EXPECT_NE(d.metadata.provenance.at("refused").find("non_finite_imu 1"), std::string::npos);
}

TEST(Ros2Import, StampsOutOfOrderWithinTheWindowArePutBackAndOlderOnesRefused) {
  TempDir tmp;
  std::vector<Recorded> m;
  const Pose T = pose_of({0, 0, 1}, {1, 0, 0, 0});
  std::vector<std::int64_t> stamps;
  for (int i = 0; i < 300; ++i) stamps.push_back(kWall + std::int64_t{i} * 10'000'000);
  std::swap(stamps[10], stamps[11]);    // neighbours swapped: put back
  std::swap(stamps[20], stamps[60]);    // 0.4 s late: within a 1 s window, put back
  stamps.push_back(kWall + 5'000'000);  // 3 s after its time: refused
  stamps.push_back(stamps[30]);         // a repeat: refused
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    m.push_back(
        {"/pose1", kWall + std::int64_t(i), msg::PoseStamped{{time_from_ns(stamps[i]), "world"}, pose_to_msg(T)}});
    m.push_back(
        {"/pose2", kWall + std::int64_t(i), msg::PoseStamped{{time_from_ns(stamps[i] + 1), "world"}, pose_to_msg(T)}});
  }
  testing::write_mcap(tmp.path() / "run.mcap", m);
  RecordingImportOptions o;
  o.controller_topics = std::array<std::string, 2>{"/pose1", "/pose2"};
  o.window_ns = 1'000'000'000;
  const RecordingImportSummary s = import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", o);
  EXPECT_EQ(s.samples[0], 300);
  EXPECT_EQ(s.out_of_order[0], 2);
  const Dataset d = io::load_dataset(tmp.path() / "ds");
  for (std::size_t i = 0; i < d.controller_1.size(); ++i) {
    EXPECT_EQ(std::llround(d.controller_1[i].t_s * 1e9) + s.time_origin_ns, kWall + std::int64_t(i) * 10'000'000);
  }
}

TEST(Ros2Import, CameraInfoGivesTheIntrinsicsAndImagesBecomeThePixelsThatWentIn) {
  TempDir tmp;
  std::vector<Recorded> m;
  const Pose T = pose_of({0, 0, 1}, {1, 0, 0, 0});
  FisheyeCamera camera;
  camera.width_px = 4;
  camera.height_px = 3;
  camera.fx_px = 3.5;
  camera.fy_px = 3.25;
  camera.cx_px = 1.5;
  camera.cy_px = 1.25;
  camera.distortion = {0.01, 0.002, -0.0003, 0.00004};
  for (int i = 0; i < 30; ++i) {
    const std::int64_t t = kWall + std::int64_t{i} * 4'000'000;
    m.push_back({"/tf", t,
                 msg::TFMessage{{transform(t, "world", "controller_1", T), transform(t, "world", "controller_2", T)}}});
    if (i % 10 != 5) continue;
    msg::Image image{{time_from_ns(t), "camera"}, 3, 4, "rgb8", 0, 12, {}};
    for (int b = 0; b < 36; ++b) image.data.push_back(static_cast<std::uint8_t>(b * 7 + i));
    m.push_back({"/camera/image_raw", t, image});
    m.push_back({"/camera/camera_info", t, camera_info_msg(camera, 0, t, "camera")});
    msg::CameraInfo plumb = camera_info_msg(camera, 0, t, "camera");
    plumb.distortion_model = "plumb_bob";
    m.push_back({"/other/camera_info", t, plumb});
  }
  testing::write_mcap(tmp.path() / "run.mcap", m);
  const RecordingImportSummary s = import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", {});
  EXPECT_EQ(s.camera_topic, "/camera/image_raw");
  EXPECT_EQ(s.camera_info_topic, "/camera/camera_info");
  EXPECT_EQ(s.images_written, 3);
  const Dataset d = io::load_dataset(tmp.path() / "ds");
  ASSERT_TRUE(d.metadata.camera);
  EXPECT_EQ(d.metadata.camera->fy_px, 3.25);
  EXPECT_EQ(d.metadata.camera->distortion, camera.distortion);
  ASSERT_EQ(d.images.size(), 3u);
  const cv::Mat png = cv::imread((tmp.path() / "ds/images" / d.images[1].file).string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.type(), CV_8UC3);
  for (int b = 0; b < 36; ++b) {
    // rgb8 in, PNG's BGR order out.
    const int pixel = b / 3, channel = b % 3;
    EXPECT_EQ(png.at<cv::Vec3b>(pixel / 4, pixel % 4)[2 - channel], static_cast<std::uint8_t>(b * 7 + 15));
  }
  EXPECT_EQ(s.other_messages.at("/other/camera_info [sensor_msgs/msg/CameraInfo]"), 3);

  // The intrinsics of another model are refused, counted, and the dataset has none.
  RecordingImportOptions o;
  o.camera_info_topic = "/other/camera_info";
  const RecordingImportSummary s2 = import_recording(tmp.path() / "run.mcap", tmp.path() / "ds2", o);
  EXPECT_EQ(s2.refused.at("/other/camera_info: unsupported_distortion_model"), 3);
  EXPECT_FALSE(io::load_dataset(tmp.path() / "ds2").metadata.camera);
}

TEST(Ros2Import, CompressedImagesArePngsAsRecordedOrDecodedJpegs) {
  TempDir tmp;
  cv::Mat image(6, 8, CV_8UC3);
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 8; ++c) image.at<cv::Vec3b>(r, c) = cv::Vec3b(r * 40, c * 30, 200);
  }
  std::vector<std::uint8_t> png, jpeg;
  cv::imencode(".png", image, png);
  cv::imencode(".jpg", image, jpeg);
  const Pose T = pose_of({0, 0, 1}, {1, 0, 0, 0});
  for (const std::string format : {"png", "bgr8; jpeg compressed bgr8"}) {
    SCOPED_TRACE(format);
    std::vector<Recorded> m;
    for (int i = 0; i < 10; ++i) {
      const std::int64_t t = kWall + std::int64_t{i} * 4'000'000;
      m.push_back(
          {"/tf", t,
           msg::TFMessage{{transform(t, "world", "controller_1", T), transform(t, "world", "controller_2", T)}}});
      if (i == 4) {
        m.push_back({"/camera/image_raw/compressed", t,
                     msg::CompressedImage{{time_from_ns(t), "camera"}, format, format == "png" ? png : jpeg}});
      }
    }
    const fs::path dir = tmp.path() / (format == "png" ? "png" : "jpeg");
    testing::write_mcap(dir.string() + ".mcap", m);
    import_recording(dir.string() + ".mcap", dir, {});
    const fs::path written = dir / "images/000000.png";
    if (format == "png") {
      EXPECT_EQ(io::read_file(written), std::string(png.begin(), png.end()));
    } else {
      const cv::Mat expected = cv::imdecode(jpeg, cv::IMREAD_UNCHANGED);
      const cv::Mat got = cv::imread(written.string(), cv::IMREAD_UNCHANGED);
      ASSERT_EQ(got.size(), expected.size());
      EXPECT_EQ(cv::norm(got, expected, cv::NORM_INF), 0.0);
    }
  }
}

TEST(Ros2Import, NamedTopicsMissingOrOfAnotherTypeAreRefusedListingTheRecordingsTopics) {
  TempDir tmp;
  const LibsurviveRecording r;
  testing::write_mcap(tmp.path() / "run.mcap", r.messages);
  RecordingImportOptions o;
  o.controller_topics = std::array<std::string, 2>{"/vive/pose1", "/vive/pose2"};
  std::string e = error_of([&] { import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", o); });
  EXPECT_NE(e.find("run.mcap: no topic /vive/pose1 (the recording has: /libsurvive/cfg [diagnostic_msgs/msg/KeyValue], "
                   "/libsurvive/imu [sensor_msgs/msg/Imu], /tf [tf2_msgs/msg/TFMessage], /tf_static "
                   "[tf2_msgs/msg/TFMessage])"),
            std::string::npos)
      << e;
  o.controller_topics = std::array<std::string, 2>{"/libsurvive/imu", "/tf"};
  e = error_of([&] { import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", o); });
  EXPECT_NE(e.find("topic /libsurvive/imu is sensor_msgs/msg/Imu (expected geometry_msgs/msg/PoseStamped or "
                   "geometry_msgs/msg/PoseWithCovarianceStamped or geometry_msgs/msg/TransformStamped)"),
            std::string::npos)
      << e;
  // The defaults (camstick's own frames) are not in a libsurvive recording: the tree is listed.
  e = error_of([&] { import_recording(tmp.path() / "run.mcap", tmp.path() / "ds", {}); });
  EXPECT_NE(e.find("controller_1"), std::string::npos) << e;
  EXPECT_NE(e.find("LHR-0DFD3E1E"), std::string::npos) << e;
  EXPECT_NE(e.find("/tf [tf2_msgs/msg/TFMessage]"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(tmp.path() / "ds"));
}

TEST(Ros2Import, ARecordersDirectoryWithoutMetadataYamlImportsItsFilesInOrder) {
  TempDir tmp;
  const LibsurviveRecording r;
  fs::create_directories(tmp.path() / "bag");
  const std::size_t half = r.messages.size() / 2;
  testing::write_mcap(tmp.path() / "bag/bag_0.mcap", {r.messages.begin(), r.messages.begin() + half});
  testing::write_mcap(tmp.path() / "bag/bag_1.mcap", {r.messages.begin() + half, r.messages.end()});
  const RecordingImportSummary s = import_recording(tmp.path() / "bag", tmp.path() / "ds", libsurvive_options());
  EXPECT_EQ(s.storage, "rosbag2 directory of 2 MCAP files");
  EXPECT_EQ(s.samples[0], 250);
  EXPECT_EQ(s.samples[1], 250);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("no metadata.yaml"), std::string::npos);
}

TEST(Ros2Import, TheOutputSetIsCheckedBeforeTheRecordingIsRead) {
  TempDir tmp;
  const LibsurviveRecording r;
  fs::create_directories(tmp.path() / "bag");
  testing::write_mcap(tmp.path() / "bag/bag_0.mcap", r.messages);
  const std::string before = io::read_file(tmp.path() / "bag/bag_0.mcap");
  std::string e = error_of([&] { import_recording(tmp.path() / "bag", tmp.path() / "bag/ds", libsurvive_options()); });
  EXPECT_NE(e.find("bag"), std::string::npos) << e;
  fs::create_directories(tmp.path() / "thesis");
  io::write_file_atomically(tmp.path() / "thesis/chapter1.tex", "x");
  e = error_of([&] { import_recording(tmp.path() / "bag", tmp.path() / "thesis", libsurvive_options()); });
  EXPECT_NE(e.find("chapter1.tex"), std::string::npos) << e;
  EXPECT_EQ(io::read_file(tmp.path() / "thesis/chapter1.tex"), "x");
  EXPECT_EQ(io::read_file(tmp.path() / "bag/bag_0.mcap"), before);
  EXPECT_EQ(fs::directory_iterator(tmp.path() / "bag") == fs::directory_iterator(), false);
  EXPECT_FALSE(fs::exists(tmp.path() / "bag/ds"));
  // A second import replaces the first (the same command's set).
  import_recording(tmp.path() / "bag", tmp.path() / "ds", libsurvive_options());
  import_recording(tmp.path() / "bag", tmp.path() / "ds", libsurvive_options());
  EXPECT_TRUE(io::is_output_set(tmp.path() / "ds"));
}

TEST(TrackerPresets, NamesAndRefusals) {
  const drivers::TrackerNames v = drivers::resolve_tracker_preset("vive_ros", {"LHR-1F2A3B4C", "LHR-5D6E7F80"});
  EXPECT_EQ(v.world_frame, "world_vive");
  EXPECT_EQ(v.tracker_frames[0], "controller_LHR_1F2A3B4C");
  EXPECT_EQ(v.imu_topics[0], "");
  const drivers::TrackerNames l = drivers::resolve_tracker_preset("libsurvive_ros", {"LHR-1", "LHR-2"});
  EXPECT_EQ(l.world_frame, "libsurvive_world");
  EXPECT_EQ(l.imu_topics[1], "/imu");
  EXPECT_EQ(l.imu_frames[1], "LHR-2_imu");
  const drivers::TrackerNames c = drivers::resolve_tracker_preset("camstick", {});
  EXPECT_EQ(c.tracker_frames[1], "controller_2");
  EXPECT_EQ(c.imu_topics[1], "/controller_2/imu");
  EXPECT_NE(error_of([] {
              drivers::resolve_tracker_preset("libsurvive_ros2", {"LHR-1"});
            }).find("--trackers SERIAL1,SERIAL2"),
            std::string::npos);
  EXPECT_NE(error_of([] { drivers::resolve_tracker_preset("steamvr", {}); }).find("camstick, libsurvive_ros2"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              drivers::resolve_tracker_preset("libsurvive_ros2", {"A", "A"});
            }).find("twice"),
            std::string::npos);
}

}  // namespace
}  // namespace camstick::ros2
