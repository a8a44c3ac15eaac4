// The ROS 2 node (`camstick node --ros2`, Cyclone DDS) against Fast DDS peers, on the
// loopback, each test in a DDS domain of its own (other tests and other users of this
// machine run DDS too).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "core/io/atomic_file.h"
#include "drivers/hil/hil.h"
#include "drivers/live/node_summary.h"
#include "drivers/live/process.h"
#include "drivers/ros2/dds/loopback_config.h"
#include "drivers/ros2/fastdds/fastdds_participant.h"
#include "drivers/ros2/message_checks.h"
#include "tests/drivers/ros2/node/node_test_support.h"
#include "tests/support/temp_dir.h"

namespace camstick::drivers {
namespace {

namespace msg = ros2::msg;
using camstick::testing::TempDir;

std::map<std::string, std::string> dds_environment(int domain) {
  return {{"ROS_DOMAIN_ID", std::to_string(domain)}, {"CYCLONEDDS_URI", ros2::dds::cyclone_loopback_config()}};
}

/// `camstick node --ros2` with `config_text` as its configuration, in `domain`.
pid_t spawn_node(const std::filesystem::path& dir, const std::string& config_text, int domain) {
  std::ofstream(dir / "node.yaml") << config_text;
  return spawn_process({CAMSTICK_BINARY, "node", "--ros2", "--config", (dir / "node.yaml").string()},
                       dds_environment(domain), dir / "stdout", dir / "stderr");
}

using testing::read_text;
using testing::wait_until;

HilOptions hil_options(const std::filesystem::path& out, int domain) {
  HilOptions options;
  options.scenario = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml";
  options.duration_s = 6.0;
  options.ros2 = true;
  options.domain_id = domain;
  options.node_binary = CAMSTICK_BINARY;
  options.out_dir = out;
  options.plot = false;
  return options;
}

// A Fast DDS player's tf (libsurvive_world -> serial, static world -> libsurvive_world) and
// CameraInfo reach the Cyclone node; its PoseWithCovarianceStamped and DiagnosticArray decode
// in a Fast DDS subscriber (fastddsgen's own code); the poses equal offline fuse's.
TEST(Ros2Node, EqualsOfflineFusionThroughFastDds) {
  TempDir tmp;
  const HilReport r = run_hil_ros2(hil_options(tmp.path(), 151));
  // Same samples, same order, same core: what differs is rounding in the messages and the
  // composition world -> libsurvive_world -> tracker (~1e-15), far below the 1e-9.
  EXPECT_GT(r.equality_compared, 2 * 1000);
  EXPECT_EQ(r.equality_mismatched_validity, 0);
  EXPECT_LE(r.equality_max_translation_m, 1e-9);
  EXPECT_LE(r.equality_max_rotation_rad, 1e-9);
  EXPECT_GT(r.equality_images_compared, 20);
  EXPECT_LE(r.equality_images_max_translation_m, 1e-9);
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(r.fused_recorded, r.fused_published);
  EXPECT_GE(r.invalid_after_s, 0.0);  // the diagnostics arrived, and said so
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front());
}

// IMUs from Fast DDS (sensor_msgs/Imu) reach the node's imu-eskf through its merge, with
// the answers of `fuse --filter imu-eskf` on the same samples.
TEST(Ros2Node, ImuFromFastDdsEqualsOfflineImuEskf) {
  TempDir tmp;
  HilOptions options = hil_options(tmp.path(), 152);
  options.duration_s = 4.0;
  options.filter = "imu-eskf";
  options.outage = false;
  const HilReport r = run_hil_ros2(options);
  EXPECT_GT(r.imu_played, 2 * 3000);
  EXPECT_EQ(r.node_imu_received, r.imu_played);
  EXPECT_LE(r.equality_max_translation_m, 1e-9);
  EXPECT_EQ(r.equality_mismatched_validity, 0);
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front());
}

TEST(Ros2Node, BadConfigurationExitsTwoNamingTheKey) {
  TempDir tmp;
  struct Case {
    std::string config, expected;
  };
  const Case cases[] = {
      {"filtre: eskf\n", "filtre"},
      {"calibration: " + (tmp.path() / "missing.yaml").string() + "\n", "calibration"},
      {"output_topic: 'camstick//pose'\n", "camstick//pose"},
  };
  for (const Case& c : cases) {
    const pid_t node = spawn_node(tmp.path(), c.config, 153);
    EXPECT_EQ(wait_process(node, 30.0), 2) << c.config;
    EXPECT_NE(read_text(tmp.path() / "stderr").find(c.expected), std::string::npos) << read_text(tmp.path() / "stderr");
  }
  std::ofstream(tmp.path() / "node.yaml") << "diagnostics_period_s: 1.0\n";
  std::map<std::string, std::string> env = dds_environment(153);
  env["ROS_DOMAIN_ID"] = "300";
  const pid_t node = spawn_process({CAMSTICK_BINARY, "node", "--ros2", "--config", (tmp.path() / "node.yaml").string()},
                                   env, tmp.path() / "stdout", tmp.path() / "stderr");
  EXPECT_EQ(wait_process(node, 30.0), 2);
  EXPECT_NE(read_text(tmp.path() / "stderr").find("ROS_DOMAIN_ID"), std::string::npos);
}

// SIGINT: the node writes its files as one output set and exits 0, as the ROS 1 node does.
TEST(Ros2Node, SigintWritesTheFilesAsOneSetAndExitsZero) {
  TempDir tmp;
  const std::filesystem::path out = tmp.path() / "out";
  const pid_t node = spawn_node(tmp.path(), "out_dir: " + out.string() + "\n", 154);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(wait_process(node, 0.0), -1) << read_text(tmp.path() / "stderr");  // still running
  EXPECT_EQ(stop_process(node, 20.0), 0) << read_text(tmp.path() / "stderr");
  for (const char* file : {"camera.tum", "node.yaml", "manifest.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
  const NodeSummary summary = NodeSummary::parse(read_text(out / "node.yaml"), "node.yaml");
  EXPECT_FALSE(summary.fusing);  // no calibration key: runs, fuses nothing, says so
}

/// Publishes `count` tf samples of controller 1 (world -> controller_1 directly) in `domain`.
void publish_tf(ros2::fastdds::Participant& participant, int count, std::int64_t first_ns) {
  ros2::fastdds::Publisher<msg::TFMessage> tf(participant, "/tf", {100, true, false});
  ASSERT_TRUE(testing::wait_for_node_publishers(participant, {"rt/tf"}, 20.0));
  ASSERT_TRUE(wait_until([&] { return tf.matched() >= 1; }, 20.0));
  for (int i = 0; i < count; ++i) {
    msg::TFMessage m;
    m.transforms.push_back(ros2::transform_stamped_msg(Pose::Identity(), 0.004 * i, first_ns, "world", "controller_1"));
    tf.publish(m);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

// ROS_DOMAIN_ID is honoured: a publisher in another domain never reaches the node, one in
// its own does.
TEST(Ros2Node, TwoDomainsDoNotSeeEachOther) {
  TempDir tmp;
  const std::filesystem::path out = tmp.path() / "out";
  const pid_t node = spawn_node(tmp.path(), "out_dir: " + out.string() + "\ndiagnostics_period_s: 0.1\n", 155);
  {
    ros2::fastdds::Participant other(156);
    ros2::fastdds::Publisher<msg::TFMessage> tf(other, "/tf", {100, true, false});
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    EXPECT_EQ(tf.matched(), 0);  // nothing in domain 156 subscribes to /tf
    msg::TFMessage m;
    m.transforms.push_back(
        ros2::transform_stamped_msg(Pose::Identity(), 0.0, 1'700'000'000'000'000'000, "world", "controller_1"));
    for (int i = 0; i < 20; ++i) tf.publish(m);
  }
  {
    ros2::fastdds::Participant same(155);
    publish_tf(same, 30, 1'700'000'001'000'000'000);
  }
  EXPECT_EQ(stop_process(node, 20.0), 0) << read_text(tmp.path() / "stderr");
  const NodeSummary summary = NodeSummary::parse(read_text(out / "node.yaml"), "node.yaml");
  EXPECT_EQ(summary.samples_received[0], 30);
  EXPECT_EQ(*summary.time_origin_ns, 1'700'000'001'000'000'000);
}

// Nothing leaves the loopback: the node's participant (Cyclone with the loopback
// configuration) and camstick's Fast DDS participants announce unicast locators on
// 127.0.0.1 only and no multicast locator; an observer on Fast DDS discovers both.
TEST(Ros2Node, ParticipantsAnnounceLoopbackLocatorsOnly) {
  TempDir tmp;
  const pid_t node = spawn_node(tmp.path(), "diagnostics_period_s: 1.0\n", 157);
  ros2::fastdds::Participant observer(157);
  {
    ros2::fastdds::Participant fastdds_peer(157);
    ASSERT_TRUE(wait_until([&] { return observer.discovered().size() >= 2; }, 20.0))
        << observer.discovered().size() << " participants discovered; " << read_text(tmp.path() / "stderr");
  }
  EXPECT_EQ(stop_process(node, 20.0), 0);
  const std::vector<ros2::fastdds::DiscoveredParticipant> seen = observer.discovered();
  ASSERT_EQ(seen.size(), 2u);
  for (const ros2::fastdds::DiscoveredParticipant& p : seen) {
    EXPECT_FALSE(p.unicast_locators.empty()) << p.guid_prefix;
    for (const std::string& l : p.unicast_locators) EXPECT_NE(l.find("[127.0.0.1]"), std::string::npos) << l;
    EXPECT_TRUE(p.multicast_locators.empty()) << p.guid_prefix << " " << p.multicast_locators.front();
  }
}

}  // namespace
}  // namespace camstick::drivers
