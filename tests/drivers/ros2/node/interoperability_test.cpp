// The node's messages against encoders and decoders that are not camstick's codec: Cyclone
// DDS's own C types (idlc, from the same IDL) and Fast DDS's (fastddsgen) for the pose topics
// and the node's tf. A stationary controller pair gives the fused camera pose exactly (the
// filter's innovations are zero), so every decoded output can be checked to 1e-9.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <ros2_messages.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>

#include "core/io/calibration_file.h"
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

using testing::read_text;
using testing::wait_until;

/// The controllers' (and, with an identity hand-eye, the camera's) pose in the world.
Pose stationary_pose() {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, -0.5, 0.25).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.8, -0.3, 1.1);
  return T;
}

constexpr std::int64_t kFirstStampNs = 1'700'000'000'000'000'000;
constexpr int kSamples = 150;  ///< per controller, 4 ms apart

/// A node fusing with an identity hand-eye, its outputs in dir/out, in `domain`.
pid_t spawn_fusing_node(const std::filesystem::path& dir, const std::string& extra_config, int domain) {
  io::write_calibration(dir / "handeye.yaml", CalibrationFile{});
  std::ofstream(dir / "node.yaml") << "calibration: " << (dir / "handeye.yaml").string()
                                   << "\nout_dir: " << (dir / "out").string() << "\n"
                                   << extra_config;
  return spawn_process(
      {CAMSTICK_BINARY, "node", "--ros2", "--config", (dir / "node.yaml").string()},
      {{"ROS_DOMAIN_ID", std::to_string(domain)}, {"CYCLONEDDS_URI", ros2::dds::cyclone_loopback_config()}},
      dir / "stdout", dir / "stderr");
}

void expect_pose_near(const Pose& actual, const Pose& expected, const std::string& what) {
  EXPECT_LE((actual.translation() - expected.translation()).norm(), 1e-9) << what;
  EXPECT_LE((actual.linear() - expected.linear()).norm(), 1e-9) << what;
}

/// A Cyclone participant of the test's own, with idlc's types, on the loopback.
class CycloneGeneratedPeer {
 public:
  explicit CycloneGeneratedPeer(int domain) {
    setenv("CYCLONEDDS_URI", ros2::dds::cyclone_loopback_config().c_str(), 1);
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    qos_ = dds_create_qos();
    dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_INFINITY);
    dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, 1000);
  }
  ~CycloneGeneratedPeer() {
    dds_delete_qos(qos_);
    dds_delete(participant_);
  }
  dds_entity_t writer(const char* topic, const dds_topic_descriptor_t* type) {
    return dds_create_writer(participant_, dds_create_topic(participant_, type, topic, nullptr, nullptr), qos_,
                             nullptr);
  }
  dds_entity_t reader(const char* topic, const dds_topic_descriptor_t* type) {
    return dds_create_reader(participant_, dds_create_topic(participant_, type, topic, nullptr, nullptr), qos_,
                             nullptr);
  }
  static int matched(dds_entity_t writer) {
    dds_publication_matched_status_t status{};
    dds_get_publication_matched_status(writer, &status);
    return static_cast<int>(status.current_count);
  }
  bool ok() const { return participant_ > 0; }

 private:
  dds_entity_t participant_ = 0;
  dds_qos_t* qos_ = nullptr;
};

Pose pose_of(const geometry_msgs_msg_dds__Point_& p, const geometry_msgs_msg_dds__Quaternion_& q) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  T.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).toRotationMatrix();
  return T;
}

// tf in, written by Cyclone's generated serialiser; the node's pose and tf out, read by it.
TEST(Ros2Interoperability, CycloneGeneratedTypesBothWays) {
  TempDir tmp;
  const int domain = 171;
  const pid_t node = spawn_fusing_node(tmp.path(), "diagnostics_period_s: 0.1\n", domain);
  CycloneGeneratedPeer peer(domain);
  ASSERT_TRUE(peer.ok());
  const dds_entity_t tf_writer = peer.writer("rt/tf", &tf2_msgs_msg_dds__TFMessage__desc);
  const dds_entity_t pose_reader =
      peer.reader("rt/camstick/camera_pose", &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc);
  ASSERT_GT(tf_writer, 0);
  ASSERT_GT(pose_reader, 0);
  ros2::fastdds::Participant observer(domain);  // reads the node's diagnostics
  ASSERT_TRUE(testing::wait_for_node_publishers(observer, {"rt/tf"}, 20.0)) << read_text(tmp.path() / "stderr");
  ASSERT_TRUE(wait_until([&] { return CycloneGeneratedPeer::matched(tf_writer) >= 1; }, 20.0));

  const Pose T = stationary_pose();
  const msg::Transform t = ros2::transform_to_msg(T);
  const char* frames[2] = {"controller_1", "controller_2"};
  for (int i = 0; i < kSamples; ++i) {
    for (int k = 0; k < 2; ++k) {
      geometry_msgs_msg_dds__TransformStamped_ ts{};
      const msg::Time stamp = ros2::time_from_ns(kFirstStampNs + 4'000'000LL * i);
      ts.header.stamp.sec = stamp.sec;
      ts.header.stamp.nanosec = stamp.nanosec;
      ts.header.frame_id = const_cast<char*>("world");
      ts.child_frame_id = const_cast<char*>(frames[k]);
      ts.transform.translation = {t.translation.x, t.translation.y, t.translation.z};
      ts.transform.rotation = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
      tf2_msgs_msg_dds__TFMessage_ message{};
      message.transforms._length = message.transforms._maximum = 1;
      message.transforms._buffer = &ts;
      ASSERT_EQ(dds_write(tf_writer, &message), DDS_RETCODE_OK);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));

  long decoded = 0;
  for (;;) {
    void* samples[64] = {nullptr};
    dds_sample_info_t infos[64];
    const dds_return_t n = dds_take(pose_reader, samples, infos, 64, 64);
    ASSERT_GE(n, 0);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* m = static_cast<const geometry_msgs_msg_dds__PoseWithCovarianceStamped_*>(samples[i]);
      EXPECT_STREQ(m->header.frame_id, "world");
      expect_pose_near(pose_of(m->pose.pose.position, m->pose.pose.orientation), T, "fused pose");
      EXPECT_GT(m->pose.covariance[0], 0.0);
      ++decoded;
    }
    dds_return_loan(pose_reader, samples, n);
    if (n < 64) break;
  }
  EXPECT_EQ(stop_process(node, 20.0), 0) << read_text(tmp.path() / "stderr");
  const NodeSummary summary = NodeSummary::parse(read_text(tmp.path() / "out" / "node.yaml"), "node.yaml");
  EXPECT_EQ(summary.samples_received[0], kSamples);
  EXPECT_EQ(summary.samples_received[1], kSamples);
  EXPECT_TRUE(summary.messages_refused.empty());
  EXPECT_GT(summary.published, kSamples);  // after the first few, one per sample
  EXPECT_EQ(decoded, summary.published);   // every fused pose read by Cyclone's own decoder
}

// PoseWithCovarianceStamped topics in and tf out, on Fast DDS's generated types.
TEST(Ros2Interoperability, FastDdsPoseTopicsInAndTfOut) {
  TempDir tmp;
  const int domain = 172;
  const pid_t node = spawn_fusing_node(
      tmp.path(),
      "input: pose_with_covariance\ncontroller_topics: [/vive/c1/pose, /vive/c2/pose]\ndiagnostics_period_s: 0.1\n",
      domain);
  ros2::fastdds::Participant participant(domain);
  ros2::fastdds::Publisher<msg::PoseWithCovarianceStamped> c1(participant, "/vive/c1/pose", {100, true, false});
  ros2::fastdds::Publisher<msg::PoseWithCovarianceStamped> c2(participant, "/vive/c2/pose", {100, true, false});
  std::mutex mutex;
  std::vector<msg::TransformStamped> tf_out;
  ros2::fastdds::Subscription<msg::TFMessage> tf(participant, "/tf", {1000, true, false}, [&](const msg::TFMessage& m) {
    std::lock_guard<std::mutex> lock(mutex);
    tf_out.insert(tf_out.end(), m.transforms.begin(), m.transforms.end());
  });
  ASSERT_TRUE(testing::wait_for_node_publishers(participant, {"rt/vive/c1/pose", "rt/vive/c2/pose"}, 20.0))
      << read_text(tmp.path() / "stderr");
  ASSERT_TRUE(wait_until([&] { return tf.matched() >= 1; }, 20.0));
  const Pose T = stationary_pose();
  Matrix6d covariance = Matrix6d::Identity() * 1e-6;
  for (int i = 0; i < kSamples; ++i) {
    const double t_s = 0.004 * i;
    c1.publish(ros2::pose_with_covariance_msg(T, covariance, t_s, kFirstStampNs, "world"));
    c2.publish(ros2::pose_with_covariance_msg(T, covariance, t_s, kFirstStampNs, "world"));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(stop_process(node, 20.0), 0) << read_text(tmp.path() / "stderr");
  const NodeSummary summary = NodeSummary::parse(read_text(tmp.path() / "out" / "node.yaml"), "node.yaml");
  EXPECT_EQ(summary.samples_received[0], kSamples)
      << read_text(tmp.path() / "out" / "node.yaml") << read_text(tmp.path() / "stderr");
  EXPECT_EQ(summary.samples_received[1], kSamples);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_GT(tf_out.size(), static_cast<std::size_t>(kSamples / 2));
  std::int64_t previous_ns = 0;
  for (const msg::TransformStamped& m : tf_out) {
    EXPECT_EQ(m.header.frame_id, "world");
    EXPECT_EQ(m.child_frame_id, "camera");
    const ros2::Checked<Pose> pose = ros2::pose_from_msg(m.transform);
    ASSERT_TRUE(pose);
    expect_pose_near(*pose.value, T, "tf out");
    const std::int64_t ns = *ros2::stamp_ns(m.header.stamp).value;
    EXPECT_GT(ns, previous_ns);                      // one transform per stamp, in order
    EXPECT_EQ((ns - kFirstStampNs) % 4'000'000, 0);  // at the input stamps
    previous_ns = ns;
  }
}

}  // namespace
}  // namespace camstick::drivers
