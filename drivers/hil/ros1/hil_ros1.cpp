// The ROS 1 side of `camstick hil`: a roscore, this process's ROS client, the player's
// publishers (vive_ros' tf, CameraInfo stamps, sensor_msgs/Imu), the recorder of the
// node's fused poses and its diagnostics; the steps between are drivers/hil/hil_steps.h.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <fmt/format.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sched.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>

#include <condition_variable>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/system/interrupt.h"
#include "drivers/hil/hil_process.h"
#include "drivers/hil/hil_steps.h"
#include "drivers/hil/ros1/ros_client.h"
#include "drivers/live/process.h"
#include "drivers/ros1/conversions.h"
#include "drivers/ros1/ros_master.h"

namespace camstick::drivers {
namespace {

std::mutex g_client_mutex;
std::string g_client_uri;

/// The fused poses the node publishes, as they arrive.
class Recorder {
 public:
  explicit Recorder(std::size_t expected) {
    nh_.setCallbackQueue(&queue_);
    recorded_.reserve(expected + 16);
    subscriber_ = nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        "/camstick/camera_pose", 100000,
        boost::function<void(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr&)>([this](const auto& m) {
          const double now = hil::wall_now();
          std::lock_guard<std::mutex> lock(mutex_);
          recorded_.push_back({now, to_ns(m->header.stamp), pose_from_msg(m->pose.pose)});
        }),
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    spinner_.start();
  }
  bool connected() const { return subscriber_.getNumPublishers() >= 1; }
  /// Stops recording; what arrived so far.
  std::vector<hil::RecordedPose> stop() {
    spinner_.stop();
    std::lock_guard<std::mutex> lock(mutex_);
    return recorded_;
  }

 private:
  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  ros::Subscriber subscriber_;
  ros::AsyncSpinner spinner_{1, &queue_};
  std::mutex mutex_;
  std::vector<hil::RecordedPose> recorded_;
};

/// The player's topics, as vive_ros and libsurvive publish them.
class RosPublishers {
 public:
  explicit RosPublishers(const std::set<int>& imu_devices) {
    for (const int d : imu_devices)
      imu_[d] = nh_.advertise<sensor_msgs::Imu>(fmt::format("/controller_{}/imu", d), 10000);
  }
  bool connected() const {
    if (tf_.getNumSubscribers() < 1 || camera_.getNumSubscribers() < 1) return false;
    for (const auto& [d, pub] : imu_) {
      if (pub.getNumSubscribers() < 1) return false;
    }
    return true;
  }
  hil::Publisher publisher() {
    hil::Publisher p;
    p.sample = [this](const PoseSample& s, std::int64_t origin_ns) {
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(
          transform_stamped_msg(s.T_W_H, s.t_s, origin_ns, "world", fmt::format("controller_{}", s.device)));
      // A driver that lost tracking says so the vive_ros way: no message. The fusion counts
      // flagged samples; here the flag travels as a NaN translation instead.
      if (!s.valid) tf.transforms[0].transform.translation.x = std::numeric_limits<double>::quiet_NaN();
      tf_.publish(tf);
      return to_ns(tf.transforms[0].header.stamp);
    };
    p.image = [this](const ImageStamp& image, std::int64_t origin_ns) {
      sensor_msgs::CameraInfo info;
      info.header.stamp = stamp_at(image.t_s, origin_ns);
      info.header.frame_id = "camera";
      camera_.publish(info);
    };
    p.imu = [this](const ImuSample& s, std::int64_t origin_ns) {
      imu_[s.device].publish(imu_msg(s, origin_ns, fmt::format("controller_{}", s.device)));
    };
    return p;
  }

 private:
  ros::NodeHandle nh_;
  ros::Publisher tf_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 10000);
  ros::Publisher camera_ = nh_.advertise<sensor_msgs::CameraInfo>("/camera/camera_info", 1000);
  std::map<int, ros::Publisher> imu_;
};

/// A roscore of our own, or the environment of the master the options name.
std::map<std::string, std::string> master_environment(const HilOptions& options,
                                                      std::unique_ptr<RosMasterProcess>& master, std::string& uri) {
  uri = options.master_uri;
  if (!uri.empty()) return {{"ROS_MASTER_URI", uri}, {"ROS_HOSTNAME", "localhost"}};
  if (options.progress) options.progress("hil: starting roscore");
  master = std::make_unique<RosMasterProcess>();
  uri = master->uri();
  return master->environment();
}

}  // namespace

void start_ros_client(const std::string& master_uri) {
  std::lock_guard<std::mutex> lock(g_client_mutex);
  if (!g_client_uri.empty()) {
    if (g_client_uri != master_uri) {
      throw std::runtime_error(
          fmt::format("the ROS client of this process runs on {}; cannot switch to {}", g_client_uri, master_uri));
    }
    return;
  }
  ros::M_string remappings{{"__master", master_uri}, {"__hostname", "localhost"}};
  ros::init(remappings, "camstick_hil",
            ros::init_options::AnonymousName | ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  if (!ros::master::check()) throw std::runtime_error("no ROS master at " + master_uri);
  ros::start();
  g_client_uri = master_uri;
}

struct DiagnosticsListener::Impl {
  ros::CallbackQueue queue;
  ros::NodeHandle nh;
  ros::Subscriber subscriber;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  mutable std::mutex mutex;
  std::condition_variable changed;
  std::vector<DiagnosticRecord> records;
};

DiagnosticsListener::DiagnosticsListener(const std::string& topic) : impl_(new Impl) {
  impl_->nh.setCallbackQueue(&impl_->queue);
  impl_->subscriber = impl_->nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      topic, 1000, boost::function<void(const diagnostic_msgs::DiagnosticArray::ConstPtr&)>([this](const auto& m) {
        const double now = hil::wall_now();
        std::lock_guard<std::mutex> lock(impl_->mutex);
        for (const diagnostic_msgs::DiagnosticStatus& s : m->status) {
          DiagnosticRecord r;
          r.wall_s = now;
          r.level = s.level;
          r.message = s.message;
          for (const auto& kv : s.values) r.values[kv.key] = kv.value;
          impl_->records.push_back(std::move(r));
        }
        impl_->changed.notify_all();
      }));
  impl_->spinner = std::make_unique<ros::AsyncSpinner>(1, &impl_->queue);
  impl_->spinner->start();
}

DiagnosticsListener::~DiagnosticsListener() {
  impl_->spinner->stop();
  impl_->subscriber.shutdown();
  delete impl_;
}

bool DiagnosticsListener::wait_for(const std::function<bool(const DiagnosticRecord&)>& match, double timeout_s,
                                   DiagnosticRecord* found) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  size_t seen = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    for (; seen < impl_->records.size(); ++seen) {
      if (match(impl_->records[seen])) {
        if (found) *found = impl_->records[seen];
        return true;
      }
    }
    if (impl_->changed.wait_until(lock, deadline) == std::cv_status::timeout && seen == impl_->records.size()) {
      return false;
    }
  }
}

std::vector<DiagnosticRecord> DiagnosticsListener::records() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->records;
}

HilReport run_hil(const HilOptions& options) {
  hil::validate(options);
  const hil::SimulatedRun run = hil::simulate(options);
  const hil::PlayedInput input = hil::inject(options, run);
  HilReport report = hil::report_of_run(options, input);

  // The node under test and its inputs; the offline reference reads its configuration back
  // as the node does.
  const std::filesystem::path out = options.out_dir, node_out = out / "node";
  const CalibrationFile calibration =
      hil::write_node_inputs(out, run, hil::node_config(options, run, input, out / "handeye.yaml", node_out));
  const NodeConfig config = NodeConfig::load((out / "node.yaml").string(), YAML::Node(), "");
  report.timeout_s = config.fusion.timeout_s;
  std::unique_ptr<RosMasterProcess> master;
  std::string uri;
  const std::map<std::string, std::string> environment = master_environment(options, master, uri);
  // --cpu: the player's thread, the threads it starts (roscpp's, when this run is the
  // process's first ROS client, and the recorder's) and the node it spawns share the CPU;
  // roscpp's threads keep it for the process's life.
  const PinnedThread pinned_player(options.cpu);
  start_ros_client(uri);
  Recorder recorder(input.stream.size());
  DiagnosticsListener diagnostics;
  RosPublishers publishers(input.imu_devices);
  const std::string program = hil::node_program(options);
  if (options.progress) options.progress("hil: starting the node under test: " + program + " node");
  const pid_t node = hil::spawn_node(program, out, environment, {"__name:=camstick_hil_node"});
  NodeGuard guard{node};
  hil::wait_for_node(
      guard, [&] { return publishers.connected() && recorder.connected(); }, 30.0, "connect", out);

  const hil::PlayLog log = hil::play(options, input, hil::play_order(input), publishers.publisher(), report);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  if (options.progress) options.progress("hil: stopping the node under test");
  const int node_status = stop_process(node, 20.0);
  guard.running = false;
  const std::vector<hil::RecordedPose> recorded = recorder.stop();
  if (node_status != 0) {
    throw std::runtime_error(fmt::format("the node under test exited with {}: {}", node_status, hil::node_stderr(out)));
  }

  const auto summary_file = node_out / "node.yaml";
  hil::take_node_summary(NodeSummary::parse(io::read_file(summary_file), summary_file.string()), recorded, report);
  hil::compare(hil::offline_reference(input, calibration, config), recorded, node_out, run, log.origin_ns, report);
  const std::vector<double> latencies = hil::latency(recorded, log, out, report);
  if (options.outage) {
    hil::outage(input, log, recorded, diagnostics.records(), node_out, config.fusion.timeout_s, report);
  }
  hil::verdict(options, report);
  if (options.plot && !latencies.empty()) hil::plot_latency(options, run, out, report);
  return report;
}

}  // namespace camstick::drivers
