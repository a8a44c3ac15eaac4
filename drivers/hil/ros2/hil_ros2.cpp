// The ROS 2 side of `camstick hil --ros2`: this process's Fast DDS participant as the player
// (libsurvive_ros2's tf: libsurvive_world -> one frame per tracker serial on /tf, a static
// world -> libsurvive_world on /tf_static; CameraInfo stamps; sensor_msgs/Imu) and as the
// recorder of the node's fused poses and diagnostics; the node under test is `camstick node
// --ros2` on Cyclone DDS, in its own process. Everything on the loopback, in one DDS domain.
// The steps between are drivers/hil/hil_steps.h, as for ROS 1.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <limits>
#include <mutex>
#include <thread>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/system/interrupt.h"
#include "drivers/hil/hil_process.h"
#include "drivers/hil/hil_steps.h"
#include "drivers/live/process.h"
#include "drivers/ros2/dds/loopback_config.h"
#include "drivers/ros2/fastdds/fastdds_participant.h"
#include "drivers/ros2/message_checks.h"

namespace camstick::drivers {
namespace {

namespace msg = ros2::msg;
using ros2::fastdds::Publisher;
using ros2::fastdds::Subscription;

/// libsurvive_ros2's frames: its tracking frame and the trackers' serials.
constexpr const char* kLibsurviveWorld = "libsurvive_world";
const std::array<std::string, 2> kTrackerSerials = {"LHR-5A1B0001", "LHR-5A1B0002"};

/// The user's static world -> libsurvive_world: not the identity, so that the node's tf
/// composition is exercised (libsurvive's frame is where its calibration put it).
Pose world_to_libsurvive_world() {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.25, -0.4, 0.3);
  return T;
}

int hil_domain(const HilOptions& options) {
  return options.domain_id >= 0 ? options.domain_id : 100 + static_cast<int>(::getpid() % 100);
}

/// The fused poses and the diagnostics the node publishes, as they arrive.
class Recorder {
 public:
  Recorder(ros2::fastdds::Participant& participant, std::size_t expected)
      : poses_(participant, "/camstick/camera_pose", {100000, true, false},
               [this](const msg::PoseWithCovarianceStamped& m) {
                 const double now = hil::wall_now();
                 const ros2::Checked<std::int64_t> stamp = ros2::stamp_ns(m.header.stamp);
                 const ros2::Checked<Pose> pose = ros2::pose_from_msg(m.pose.pose);
                 std::lock_guard<std::mutex> lock(mutex_);
                 if (stamp && pose) recorded_.push_back({now, *stamp.value, *pose.value});
                 else ++undecodable_;
               }),
        diagnostics_(participant, "/diagnostics", {1000, true, false}, [this](const msg::DiagnosticArray& m) {
          const double now = hil::wall_now();
          std::lock_guard<std::mutex> lock(mutex_);
          for (const msg::DiagnosticStatus& s : m.status) {
            DiagnosticRecord r;
            r.wall_s = now;
            r.level = s.level;
            r.message = s.message;
            for (const msg::KeyValue& kv : s.values) r.values[kv.key] = kv.value;
            diagnostic_records_.push_back(std::move(r));
          }
        }) {
    recorded_.reserve(expected + 16);
  }
  bool connected() const { return poses_.matched() >= 1 && diagnostics_.matched() >= 1; }
  std::vector<hil::RecordedPose> poses() {
    std::lock_guard<std::mutex> lock(mutex_);
    return recorded_;
  }
  std::vector<DiagnosticRecord> diagnostics() {
    std::lock_guard<std::mutex> lock(mutex_);
    return diagnostic_records_;
  }
  /// The node's diagnostics say that each of its inputs has a publisher it is matched with
  /// (Fast DDS may know the node's readers well before the node knows the player's writers)
  /// and that it has the static transform.
  bool node_has_its_inputs() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const DiagnosticRecord& r : diagnostic_records_) {
      bool all = r.values.count("tf_static_received") != 0 && r.values.at("tf_static_received") != "0";
      for (const auto& [key, value] : r.values) {
        if (key.rfind("publishers_", 0) == 0 && value == "0") all = false;
      }
      if (all) return true;
    }
    return false;
  }
  long undecodable() {
    std::lock_guard<std::mutex> lock(mutex_);
    return undecodable_;
  }

 private:
  std::mutex mutex_;
  std::vector<hil::RecordedPose> recorded_;
  std::vector<DiagnosticRecord> diagnostic_records_;
  long undecodable_ = 0;
  Subscription<msg::PoseWithCovarianceStamped> poses_;
  Subscription<msg::DiagnosticArray> diagnostics_;
};

/// The player's topics, as libsurvive_ros2 publishes them (tf2_ros's QoS).
class Players {
 public:
  Players(ros2::fastdds::Participant& participant, const std::set<int>& imu_devices)
      : tf_static_(participant, "/tf_static", ros2::QosProfile::static_broadcaster()),
        tf_(participant, "/tf", {100, true, false}),
        camera_(participant, "/camera/camera_info", ros2::QosProfile::publisher_default()) {
    for (const int d : imu_devices) {
      imu_.emplace(d, std::make_unique<Publisher<msg::Imu>>(participant, fmt::format("/controller_{}/imu", d),
                                                            ros2::QosProfile{1000, true, false}));
    }
  }
  bool connected() const {
    if (tf_.matched() < 1 || tf_static_.matched() < 1 || camera_.matched() < 1) return false;
    for (const auto& [d, pub] : imu_) {
      if (pub->matched() < 1) return false;
    }
    return true;
  }
  void publish_static() {
    msg::TFMessage tf;
    tf.transforms.push_back(ros2::transform_stamped_msg(T_W_LW_, 0.0, 0, "world", kLibsurviveWorld));
    tf_static_.publish(tf);
  }
  hil::Publisher publisher() {
    hil::Publisher p;
    p.sample = [this](const PoseSample& s, std::int64_t origin_ns) {
      msg::TFMessage tf;
      tf.transforms.push_back(ros2::transform_stamped_msg(T_LW_W_ * s.T_W_H, s.t_s, origin_ns, kLibsurviveWorld,
                                                          kTrackerSerials[s.device - 1]));
      // A flagged sample travels as a NaN translation, as in the ROS 1 HIL.
      if (!s.valid) tf.transforms[0].transform.translation.x = std::numeric_limits<double>::quiet_NaN();
      tf_.publish(tf);
      return ros2::ns_at(s.t_s, origin_ns);
    };
    p.image = [this](const ImageStamp& image, std::int64_t origin_ns) {
      msg::CameraInfo info;
      info.header = {ros2::time_from_ns(ros2::ns_at(image.t_s, origin_ns)), "camera"};
      camera_.publish(info);
    };
    p.imu = [this](const ImuSample& s, std::int64_t origin_ns) {
      imu_.at(s.device)->publish(ros2::imu_msg(s, origin_ns, fmt::format("{}_imu", kTrackerSerials[s.device - 1])));
    };
    return p;
  }

 private:
  Pose T_W_LW_ = world_to_libsurvive_world();
  Pose T_LW_W_ = T_W_LW_.inverse();
  Publisher<msg::TFMessage> tf_static_;
  Publisher<msg::TFMessage> tf_;
  Publisher<msg::CameraInfo> camera_;
  std::map<int, std::unique_ptr<Publisher<msg::Imu>>> imu_;
};

}  // namespace

HilReport run_hil_ros2(const HilOptions& options) {
  hil::validate(options);
  if (options.domain_id > 232) {
    throw InputError(fmt::format("hil --domain {}: expected a DDS domain in 0..232", options.domain_id));
  }
  const hil::SimulatedRun run = hil::simulate(options);
  const hil::PlayedInput input = hil::inject(options, run);
  HilReport report = hil::report_of_run(options, input);
  report.played_onto = fmt::format(
      "over ROS 2 in DDS domain {} on the loopback, from a Fast DDS player as libsurvive_ros2 publishes (tf {} -> "
      "{} / {} on /tf, one message per tracker and sample; a static world -> {} on /tf_static; image stamps as "
      "CameraInfo; the IMU samples as sensor_msgs/Imu when the filter uses them) into `camstick node --ros2` on "
      "Cyclone DDS, recorded on Fast DDS",
      hil_domain(options), kLibsurviveWorld, kTrackerSerials[0], kTrackerSerials[1], kLibsurviveWorld);

  const std::filesystem::path out = options.out_dir, node_out = out / "node";
  NodeConfig node_config = hil::node_config(options, run, input, out / "handeye.yaml", node_out);
  node_config.controller_frames = kTrackerSerials;  // the world -> serial path goes through libsurvive_world
  const CalibrationFile calibration = hil::write_node_inputs(out, run, node_config);
  const NodeConfig config = NodeConfig::load((out / "node.yaml").string(), YAML::Node(), "");
  report.timeout_s = config.fusion.timeout_s;
  const int domain = hil_domain(options);
  const std::map<std::string, std::string> environment = {{"ROS_DOMAIN_ID", std::to_string(domain)},
                                                          {"CYCLONEDDS_URI", ros2::dds::cyclone_loopback_config()}};

  const PinnedThread pinned_player(options.cpu);
  ros2::fastdds::Participant participant(domain);
  Recorder recorder(participant, input.stream.size());
  Players players(participant, input.imu_devices);
  players.publish_static();
  const std::string program = hil::node_program(options);
  if (options.progress) options.progress(fmt::format("hil: starting the node under test: {} node --ros2", program));
  const pid_t node = hil::spawn_node(program, out, environment, {"--ros2"});
  NodeGuard guard{node};
  hil::wait_for_node(
      guard, [&] { return players.connected() && recorder.connected(); }, 30.0, "connect", out);
  // The node's /tf_static reader gets the sample of before its match as historical data,
  // which Fast DDS may send only at its next heartbeat (up to 3 s): once more, now matched.
  players.publish_static();
  // Play once the node's diagnostics say it has a publisher on each input and the static
  // transform (its tf path).
  hil::wait_for_node(
      guard, [&] { return recorder.node_has_its_inputs(); }, 15.0,
      "match the player's topics and get /tf_static (its diagnostics)", out);

  const hil::PlayLog log = hil::play(options, input, hil::play_order(input), players.publisher(), report);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  if (options.progress) options.progress("hil: stopping the node under test");
  const int node_status = stop_process(node, 20.0);
  guard.running = false;
  const std::vector<hil::RecordedPose> recorded = recorder.poses();
  if (node_status != 0) {
    throw std::runtime_error(fmt::format("the node under test exited with {}: {}", node_status, hil::node_stderr(out)));
  }
  if (recorder.undecodable() > 0) {
    report.failures.push_back(fmt::format("{} fused poses the recorder could not read", recorder.undecodable()));
  }

  const auto summary_file = node_out / "node.yaml";
  const NodeSummary summary = NodeSummary::parse(io::read_file(summary_file), summary_file.string());
  hil::take_node_summary(summary, recorded, report);
  for (const auto& [reason, n] : summary.messages_refused) report.node_rejected["message_" + reason] += n;
  hil::compare(hil::offline_reference(input, calibration, config), recorded, node_out, run, log.origin_ns, report);
  const std::vector<double> latencies = hil::latency(recorded, log, out, report);
  if (options.outage) {
    hil::outage(input, log, recorded, recorder.diagnostics(), node_out, config.fusion.timeout_s, report);
  }
  hil::verdict(options, report);  // keeps the failures found before it
  if (options.plot && !latencies.empty()) hil::plot_latency(options, run, out, report);
  return report;
}

}  // namespace camstick::drivers
