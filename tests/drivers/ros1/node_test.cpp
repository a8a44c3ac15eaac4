// The live node as users run it (`camstick node`, its own process) on a real roscore:
// equality with `camstick fuse` on the same samples through the hardware-in-the-loop
// player, and the bad inputs: no calibration, frames that never arrive, a bad key, and
// the master going away.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>
#include <yaml-cpp/yaml.h>

#include <sched.h>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "core/fusion/camera_measurement.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/groundtruth_csv.h"
#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "drivers/hil/hil.h"
#include "drivers/hil/ros1/ros_client.h"
#include "drivers/live/process.h"
#include "drivers/ros1/conversions.h"
#include "drivers/ros1/ros_master.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/drivers/ros_test_support.h"
#include "tests/support/temp_dir.h"

namespace camstick::drivers {
namespace {

using camstick::testing::shared_master_environment;
using camstick::testing::shared_master_uri;
using camstick::testing::TempDir;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `camstick node --config FILE` on `env`'s master; stderr to dir/stderr.
pid_t start_node(const std::filesystem::path& dir, const std::string& config_text,
                 const std::map<std::string, std::string>& env) {
  std::ofstream(dir / "node.yaml") << config_text;
  return spawn_process({CAMSTICK_BINARY, "node", "--config", (dir / "node.yaml").string()}, env, dir / "stdout",
                       dir / "stderr");
}

/// The HIL loop on 6 s of paper_square on the tests' master, into `out_dir`.
HilOptions six_seconds_of_paper_square(const std::filesystem::path& out_dir) {
  HilOptions options;
  options.scenario = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml";
  options.duration_s = 6.0;
  options.master_uri = shared_master_uri();
  options.node_binary = CAMSTICK_BINARY;
  options.out_dir = out_dir;
  options.plot = false;
  return options;
}

TEST(RosNode, EqualsOfflineFusionOnPaperSquare) {
  TempDir tmp;
  const HilReport r = run_hil(six_seconds_of_paper_square(tmp.path()));
  // Same samples, same order, same core: the differences are rounding of the message
  // doubles (quaternion <-> matrix, ~1e-16), far below the 1e-9.
  EXPECT_GT(r.equality_compared, 2 * 1000);  // live messages and camera.tum, ~1350 stamps each
  EXPECT_EQ(r.equality_mismatched_validity, 0);
  EXPECT_LE(r.equality_max_translation_m, 1e-9);
  EXPECT_LE(r.equality_max_rotation_rad, 1e-9);
  EXPECT_GT(r.equality_images_compared, 30);
  EXPECT_EQ(r.equality_images_mismatched_validity, 0);
  EXPECT_LE(r.equality_images_max_translation_m, 1e-9);
  EXPECT_LE(r.equality_images_max_rotation_rad, 1e-9);
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(r.fused_recorded, r.fused_published);
  // The paper tracker (1 mm, 0.1 deg per axis on each controller): the fused camera at
  // the images is well inside 3 mm / 0.2 deg of the truth (a bound, not a tuned value:
  // a single controller's noise through the 0.9 m lever alone is ~1.6 mm per axis).
  EXPECT_LT(r.truth_mean_translation_mm, 3.0);
  EXPECT_LT(r.truth_mean_rotation_deg, 0.2);
  // Controller 2 gone: the pose goes on from controller 1. Both gone: invalid after the
  // 0.1 s timeout (plus the node's 2 ms poll and the transport), valid again on return.
  EXPECT_EQ(r.one_controller_window_published, r.one_controller_window_expected);
  EXPECT_GE(r.invalid_after_s, r.timeout_s);
  EXPECT_LT(r.invalid_after_s, r.timeout_s + 0.1);
  EXPECT_GE(r.recovery_after_s, 0.0);
  EXPECT_LT(r.recovery_after_s, 0.5);
  EXPECT_EQ(r.outage_images_invalid, r.outage_images);
  EXPECT_TRUE(r.passed) << r.markdown("test", "");
}

// The IMU-aided filter through the same loop: the controllers' IMUs at 1000 Hz on topics
// of their own beside /tf, three connections whose messages interleave as they arrive;
// the node's merge (stamp_order_merge.h) puts them back in fuse's order, so the answers
// equal `camstick fuse --filter imu-eskf` on the same samples.
TEST(RosNode, ImuEskfEqualsOfflineFusionThroughTheHil) {
  TempDir tmp;
  HilOptions options = six_seconds_of_paper_square(tmp.path());
  options.filter = "imu-eskf";
  // Under ctest -j2 a starved node once held samples past the HIL's 0.2 s (6 of 18000
  // timed out, none out of order): a wait the loaded CI machine does not reach.
  options.merge_max_wait_s = 1.0;
  // Player and node on one CPU (the latency setting of docs/ros_node.md): the node says so.
  const std::vector<int> allowed = allowed_cpus();
  ASSERT_FALSE(allowed.empty());
  options.cpu = allowed.front();
  const HilReport r = run_hil(options);
  EXPECT_EQ(r.node_cpus, std::vector<int>{options.cpu});
  EXPECT_EQ(r.imu_played, 2 * 6001);  // two controllers, 1000 Hz, 6 s
  EXPECT_EQ(r.node_imu_received, r.imu_played);
  EXPECT_EQ(r.node_merge_timed_out, 0);
  EXPECT_EQ(r.node_merge_misordered, 0);
  EXPECT_GT(r.equality_compared, 2 * 1000);
  EXPECT_EQ(r.equality_mismatched_validity, 0);
  EXPECT_LE(r.equality_max_translation_m, 1e-9);
  EXPECT_LE(r.equality_max_rotation_rad, 1e-9);
  EXPECT_GT(r.equality_images_compared, 30);
  EXPECT_LE(r.equality_images_max_translation_m, 1e-9);
  EXPECT_LE(r.equality_images_max_rotation_rad, 1e-9);
  EXPECT_TRUE(r.passed) << r.markdown("test", "");
}

TEST(RosNode, HilRefusesACpuThatDoesNotExistAndALeadBeyondTheSamplePeriod) {
  TempDir tmp;
  HilOptions options = six_seconds_of_paper_square(tmp.path());
  options.cpu = CPU_SETSIZE;  // beyond any CPU
  EXPECT_THROW(run_hil(options), InputError);
  options.cpu = -1;
  options.player_lead_s = 0.005;
  EXPECT_THROW(run_hil(options), InputError);
}

// The other input kinds, as a driver other than vive_ros publishes them: each controller
// as geometry_msgs/PoseWithCovarianceStamped on a topic of its own (with the covariance the
// offline fusion assumes, in ROS's convention), the camera as sensor_msgs/Image. Two
// topics are two connections: ROS keeps the order within each, not across them; the
// node's merge puts the samples back in (stamp, device) order, so its answers at the
// images equal `camstick fuse` on the same samples.
TEST(RosNode, PoseWithCovarianceTopicsAndAnImageTopicAgreeWithOfflineFusion) {
  TempDir tmp;
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = 3.0;
  const sim::SimulatedDataset simulated = sim::simulate(scenario, 1);
  const Dataset& d = simulated.measured;
  CalibrationFile calibration;
  calibration.T_H1_C = simulated.T_H1_C;
  calibration.T_H2_C = simulated.T_H2_C;
  io::write_calibration(tmp.path() / "handeye.yaml", calibration);
  const fusion::FusionOptions defaults;
  const fusion::DatasetFusion offline = fusion::fuse_dataset(d, calibration, defaults, "eskf", false);

  const std::int64_t origin_ns = 1000LL * 1000000000LL;
  const pid_t node = start_node(tmp.path(),
                                "input: pose_with_covariance\n"
                                "controller_topics: [/camstick_test/c1/pose, /camstick_test/c2/pose]\n"
                                "camera_topic: /camstick_test/image_raw\ncamera_type: image\n"
                                "calibration: " +
                                    (tmp.path() / "handeye.yaml").string() +
                                    "\n"
                                    "time_origin_s: 1000\npublish_tf: false\n"
                                    // Longer than a loaded CI machine delays one connection against
                                    // the other (the default trades order for latency at 20 ms).
                                    "merge_max_wait_s: 0.5\n"
                                    "output_topic: /camstick_test/camera_pose\n"
                                    "diagnostics_topic: /camstick_test/pose_topics_diagnostics\n"
                                    "out_dir: " +
                                    (tmp.path() / "out").string() + "\n",
                                shared_master_environment());
  ros::NodeHandle nh;
  std::array<ros::Publisher, 2> pose = {
      nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("/camstick_test/c1/pose", 4000),
      nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("/camstick_test/c2/pose", 4000)};
  ros::Publisher image = nh.advertise<sensor_msgs::Image>("/camstick_test/image_raw", 1000);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while ((pose[0].getNumSubscribers() == 0 || pose[1].getNumSubscribers() == 0 || image.getNumSubscribers() == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GT(image.getNumSubscribers(), 0u) << slurp(tmp.path() / "stderr");
  const Matrix6d covariance = fusion::controller_covariance(defaults.controller_noise);
  size_t next_image = 0;
  const auto publish_image = [&] {
    sensor_msgs::Image msg;
    msg.header.stamp = stamp_at(d.images[next_image].t_s, origin_ns);
    msg.height = 2;
    msg.width = 2;
    msg.encoding = "mono8";
    msg.step = 2;
    msg.data.assign(4, 128);
    image.publish(msg);
    ++next_image;
  };
  for (const PoseSample& sample : d.pose_stream()) {
    // Each image goes out at its time: after every sample stamped before it.
    while (next_image < d.images.size() && d.images[next_image].t_s <= sample.t_s) publish_image();
    pose[sample.device - 1].publish(pose_with_covariance_msg(sample.T_W_H, covariance, sample.t_s, origin_ns, "world"));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  while (next_image < d.images.size()) publish_image();
  std::this_thread::sleep_for(std::chrono::seconds(1));  // delivery (a margin, not a measurement)
  ASSERT_EQ(stop_process(node), 0) << slurp(tmp.path() / "stderr");

  const auto csv = tmp.path() / "out" / "groundtruth_per_image.csv";
  const std::vector<fusion::GroundTruthRow> rows = fusion::parse_groundtruth_csv(io::read_file(csv), csv.string());
  ASSERT_EQ(rows.size(), d.images.size());
  // Nothing lost: the node counted every message of both topics.
  const YAML::Node summary = YAML::LoadFile((tmp.path() / "out" / "node.yaml").string());
  EXPECT_EQ(summary["samples"]["controller_1"].as<long>(), static_cast<long>(d.controller_1.size()));
  EXPECT_EQ(summary["samples"]["controller_2"].as<long>(), static_cast<long>(d.controller_2.size()));
  EXPECT_EQ(summary["merge_timed_out"].as<long>(), 0);
  EXPECT_EQ(summary["rejected"]["out_of_order"].as<long>(), 0);
  long valid = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(rows[k].t_s, d.images[k].t_s, 1e-9) << k;
    ASSERT_EQ(rows[k].valid, offline.at_images[k].valid) << k;
    if (!rows[k].valid) continue;
    ++valid;
    const PoseError e = pose_error(rows[k].T_W_C, offline.at_images[k].T_W_C);
    EXPECT_LE(e.translation_m, 1e-9) << k;
    EXPECT_LE(e.rotation_rad, 1e-9) << k;
  }
  EXPECT_GT(valid, static_cast<long>(d.images.size()) * 9 / 10);
}

TEST(RosNode, WithoutCalibrationSaysSoInOneLineAndInDiagnostics) {
  TempDir tmp;
  const auto env = shared_master_environment();
  DiagnosticsListener diagnostics("/camstick_test/no_calibration");
  const pid_t node = start_node(tmp.path(), "diagnostics_topic: /camstick_test/no_calibration\n", env);
  DiagnosticRecord found;
  const bool seen = diagnostics.wait_for([](const DiagnosticRecord& r) { return r.level == 2; }, 20.0, &found);
  EXPECT_EQ(stop_process(node), 0);
  ASSERT_TRUE(seen);
  EXPECT_NE(found.message.find("no calibration file"), std::string::npos) << found.message;
  const std::string err = slurp(tmp.path() / "stderr");
  EXPECT_NE(err.find("camstick node: no calibration file"), std::string::npos) << err;
}

// A configuration whose fusion options give the tracker error a correlation time: with
// a white-noise filter the node warns that its covariances understate the error, with
// eskf-gm it does not; node.yaml names the error model either way.
TEST(RosNode, WarnsWhenAWhiteNoiseFilterMeetsACorrelatedTrackerError) {
  for (const std::string filter : {"eskf", "eskf-gm"}) {
    TempDir tmp;
    const std::string diagnostics = "/camstick_test/correlated_" + std::string(filter == "eskf" ? "white" : "gm");
    const pid_t node = start_node(tmp.path(),
                                  "filter: " + filter +
                                      "\nfusion: {controller_noise: {correlation_time_s: 0.5}}\n"
                                      "diagnostics_topic: " +
                                      diagnostics + "\nout_dir: " + (tmp.path() / "out").string() + "\n",
                                  shared_master_environment());
    std::this_thread::sleep_for(std::chrono::seconds(2));  // started (a margin, not a measurement)
    ASSERT_EQ(stop_process(node), 0) << slurp(tmp.path() / "stderr");
    const std::string err = slurp(tmp.path() / "stderr");
    const bool warned = err.find(
                            "camstick node: warning: the fusion options give the tracker error a correlation "
                            "time of 0.5 s, but filter eskf") != std::string::npos;
    EXPECT_EQ(warned, filter == "eskf") << err;
    const YAML::Node summary = YAML::LoadFile((tmp.path() / "out" / "node.yaml").string());
    EXPECT_EQ(summary["tracker_error_model"].as<std::string>(),
              filter == "eskf" ? "white" : "Gauss-Markov, correlation time 0.5 s, white fraction 0");
  }
}

TEST(RosNode, FramesThatNeverArriveAreNamedWithTheFramesSeen) {
  TempDir tmp;
  const auto env = shared_master_environment();
  CalibrationFile calibration;
  io::write_calibration(tmp.path() / "handeye.yaml", calibration);
  DiagnosticsListener diagnostics("/camstick_test/frames");
  const pid_t node = start_node(tmp.path(),
                                "calibration: " + (tmp.path() / "handeye.yaml").string() +
                                    "\ninput_wait_s: 0.5\ndiagnostics_period_s: 0.2\n"
                                    "controller_frames: [controller_LHR_1, controller_LHR_2]\n"
                                    "diagnostics_topic: /camstick_test/frames\n",
                                env);
  ros::NodeHandle nh;
  ros::Publisher tf = nh.advertise<tf2_msgs::TFMessage>("/tf", 100);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (tf.getNumSubscribers() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  tf2_msgs::TFMessage other;
  other.transforms.push_back(
      transform_stamped_msg(Pose::Identity(), 0.0, to_ns(ros::Time::now()), "world", "some_tracker"));
  tf.publish(other);
  DiagnosticRecord found;
  const bool seen = diagnostics.wait_for(
      [](const DiagnosticRecord& r) {
        return r.level == 2 && r.message.find("no input for controller 2") != std::string::npos;
      },
      20.0, &found);
  EXPECT_EQ(stop_process(node), 0);
  ASSERT_TRUE(seen);
  EXPECT_NE(found.message.find("world -> controller_LHR_1"), std::string::npos) << found.message;
  const std::string err = slurp(tmp.path() / "stderr");
  EXPECT_NE(err.find("camstick node: no tf world -> controller_LHR_1"), std::string::npos) << err;
  EXPECT_NE(err.find("world->some_tracker"), std::string::npos) << err;
}

TEST(RosNode, UnknownKeyExitsTwoNamingIt) {
  TempDir tmp;
  const pid_t node = start_node(tmp.path(), "filtr: eskf\n", shared_master_environment());
  EXPECT_EQ(wait_process(node, 30.0), 2);
  const std::string err = slurp(tmp.path() / "stderr");
  EXPECT_NE(err.find("filtr"), std::string::npos) << err;
}

// A calibration path with a typo is bad input at start (issue 27, 3: the node ran on,
// "not fusing").
TEST(RosNode, ACalibrationPathThatDoesNotExistExitsTwoNamingIt) {
  TempDir tmp;
  const std::string missing = (tmp.path() / "handeye_typo.yaml").string();
  const pid_t node = start_node(tmp.path(), "calibration: " + missing + "\n", shared_master_environment());
  EXPECT_EQ(wait_process(node, 30.0), 2);
  const std::string err = slurp(tmp.path() / "stderr");
  EXPECT_NE(err.find("calibration: " + missing + " is not a file"), std::string::npos) << err;
}

// A private parameter (`_filter:=eskf`) and no master: one line and exit 1 after the
// bounded wait, not a node retrying for ever (issue 27, 3). The wait is bounded here by
// the test's own deadline, far above the node's 2 s.
TEST(RosNode, APrivateParameterWithoutAMasterSaysSoAndExits) {
  TempDir tmp;
  std::ofstream(tmp.path() / "node.yaml") << "filter: eskf\n";
  // A port nothing listens on: no master.
  const pid_t node = spawn_process({CAMSTICK_BINARY, "node", "--config", (tmp.path() / "node.yaml").string(),
                                    "_filter:=eskf"},
                                   {{"ROS_MASTER_URI", "http://127.0.0.1:1/"}}, tmp.path() / "stdout",
                                   tmp.path() / "stderr");
  const int code = wait_process(node, 60.0);
  if (code == -1) stop_process(node);
  EXPECT_EQ(code, 1);
  const std::string err = slurp(tmp.path() / "stderr");
  EXPECT_NE(err.find("no ROS master at http://127.0.0.1:1/"), std::string::npos) << err;
}

TEST(RosNode, LosingTheMasterWritesTheOutputsAndExitsOne) {
  TempDir tmp;
  RosMasterProcess master;  // its own, to be taken away
  CalibrationFile calibration;
  io::write_calibration(tmp.path() / "handeye.yaml", calibration);
  const pid_t node = start_node(
      tmp.path(),
      "calibration: " + (tmp.path() / "handeye.yaml").string() + "\nout_dir: " + (tmp.path() / "out").string() + "\n",
      master.environment());
  // Up once it has written its first (empty) output set, which follows its registration.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(tmp.path() / "out/camera.tum") && std::chrono::steady_clock::now() < deadline &&
         wait_process(node, 0.0) == -1) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(wait_process(node, 0.0), -1) << slurp(tmp.path() / "stderr");
  master.stop();
  const int status = wait_process(node, 20.0);
  if (status == -1) stop_process(node);
  EXPECT_EQ(status, 1);
  const std::string err = slurp(tmp.path() / "stderr");
  EXPECT_NE(err.find("lost the ROS master"), std::string::npos) << err;
  EXPECT_TRUE(std::filesystem::exists(tmp.path() / "out/camera.tum"));
  EXPECT_TRUE(std::filesystem::exists(tmp.path() / "out/node.yaml"));
}

}  // namespace
}  // namespace camstick::drivers
