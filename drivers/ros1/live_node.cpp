#include "drivers/ros1/live_node.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <ros/callback_queue.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <algorithm>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <thread>
#include <variant>

#include "core/errors.h"
#include "core/system/interrupt.h"
#include "drivers/live/live_node_core.h"
#include "drivers/live/node_calibration.h"
#include "drivers/ros1/conversions.h"

namespace camstick::drivers {
namespace {

std::string strip_slash(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

/// ROS parameters (XML-RPC values) as YAML, so that the file and the parameters go
/// through the same strict reader.
YAML::Node to_yaml(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: return YAML::Node(static_cast<bool>(v));
    case XmlRpc::XmlRpcValue::TypeInt: return YAML::Node(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: return YAML::Node(static_cast<double>(v));
    case XmlRpc::XmlRpcValue::TypeString: return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int k = 0; k < v.size(); ++k) seq.push_back(to_yaml(v[k]));
      return seq;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto& kv : v) map[kv.first] = to_yaml(kv.second);
      return map;
    }
    default: return YAML::Node();
  }
}

/// The ROS 1 side of the node: roscpp's subscribers and publishers around the live core
/// (drivers/live/live_node_core.h), which holds everything that is not ROS 1.
class LiveNode : public LiveNodeTransport {
 public:
  LiveNode(const NodeConfig& config, const NodeCalibration& calibration, std::string command)
      : config_(config), core_(config, calibration, std::move(command), *this) {}

  int run();

  void publish_pose(const fusion::CameraEstimate& estimate, std::int64_t stamp_ns) override {
    // t = 0 after an origin at the stamp: the message carries the stamp's ns exactly.
    pose_pub_.publish(
        pose_with_covariance_msg(estimate.T_W_C, estimate.covariance, 0.0, stamp_ns, config_.world_frame));
  }
  void publish_tf(const fusion::CameraEstimate& estimate, std::int64_t stamp_ns) override {
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(
        transform_stamped_msg(estimate.T_W_C, 0.0, stamp_ns, config_.world_frame, config_.camera_frame));
    tf_pub_.publish(tf);
  }
  void publish_diagnostics(const DiagnosticReport& report) override {
    diagnostic_msgs::DiagnosticArray array;
    array.header.stamp = ros::Time::now();
    diagnostic_msgs::DiagnosticStatus status;
    status.level = static_cast<std::uint8_t>(report.level);
    status.name = report.name;
    status.message = report.message;
    status.hardware_id = report.hardware_id;
    for (const auto& [key, value] : report.values) {
      diagnostic_msgs::KeyValue kv;
      kv.key = key;
      kv.value = value;
      status.values.push_back(kv);
    }
    array.status.push_back(status);
    diagnostics_pub_.publish(array);
  }

 private:
  void start_io();
  void on_tf(const tf2_msgs::TFMessage::ConstPtr& msg);
  std::int64_t origin(const ros::Time& stamp) { return core_.origin_ns(to_ns(stamp)); }

  NodeConfig config_;
  LiveNodeCore core_;
  ros::NodeHandle nh_;
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher pose_pub_, tf_pub_, diagnostics_pub_;
};

void LiveNode::on_tf(const tf2_msgs::TFMessage::ConstPtr& msg) {
  for (const geometry_msgs::TransformStamped& t : msg->transforms) {
    const std::string parent = strip_slash(t.header.frame_id), child = strip_slash(t.child_frame_id);
    core_.note_tf_frame(parent, child);
    if (parent != config_.world_frame) continue;
    for (int k = 0; k < 2; ++k) {
      if (child != config_.controller_frames[k]) continue;
      core_.receive(0, sample_from_msg(t, k + 1, origin(t.header.stamp)));
    }
  }
}

void LiveNode::start_io() {
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  const int q = config_.queue_size;
  switch (config_.input) {
    case NodeConfig::Input::kTf:
      subscribers_.push_back(nh_.subscribe<tf2_msgs::TFMessage>(
          "/tf", q, boost::function<void(const tf2_msgs::TFMessage::ConstPtr&)>([this](const auto& m) { on_tf(m); }),
          ros::VoidConstPtr(), hints));
      break;
    case NodeConfig::Input::kPoseStamped:
      for (int k = 0; k < 2; ++k) {
        subscribers_.push_back(nh_.subscribe<geometry_msgs::PoseStamped>(
            config_.controller_topics[k], q,
            boost::function<void(const geometry_msgs::PoseStamped::ConstPtr&)>([this, k](const auto& m) {
              core_.receive(core_.pose_stream(k), sample_from_msg(*m, k + 1, origin(m->header.stamp)));
            }),
            ros::VoidConstPtr(), hints));
      }
      break;
    case NodeConfig::Input::kPoseWithCovariance:
      for (int k = 0; k < 2; ++k) {
        subscribers_.push_back(nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
            config_.controller_topics[k], q,
            boost::function<void(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr&)>([this, k](const auto& m) {
              core_.receive(core_.pose_stream(k), sample_from_msg(*m, k + 1, origin(m->header.stamp)));
            }),
            ros::VoidConstPtr(), hints));
      }
      break;
  }
  for (int k = 0; k < 2; ++k) {
    if (config_.imu_topics[k].empty()) continue;
    subscribers_.push_back(
        nh_.subscribe<sensor_msgs::Imu>(config_.imu_topics[k], q,
                                        boost::function<void(const sensor_msgs::Imu::ConstPtr&)>(
                                            [this, k, stream = core_.imu_stream(k)](const auto& m) {
                                              core_.receive(stream, imu_from_msg(*m, k + 1, origin(m->header.stamp)));
                                            }),
                                        ros::VoidConstPtr(), hints));
  }
  if (!config_.camera_topic.empty()) {
    if (config_.camera_kind == NodeConfig::CameraKind::kCompressedImage) {
      subscribers_.push_back(nh_.subscribe<sensor_msgs::CompressedImage>(
          config_.camera_topic, q,
          boost::function<void(const sensor_msgs::CompressedImage::ConstPtr&)>(
              [this](const auto& m) { core_.on_image(to_ns(m->header.stamp)); }),
          ros::VoidConstPtr(), hints));
    } else if (config_.camera_kind == NodeConfig::CameraKind::kImage) {
      subscribers_.push_back(nh_.subscribe<sensor_msgs::Image>(
          config_.camera_topic, q, boost::function<void(const sensor_msgs::Image::ConstPtr&)>([this](const auto& m) {
            core_.on_image(to_ns(m->header.stamp));
          }),
          ros::VoidConstPtr(), hints));
    } else {
      subscribers_.push_back(
          nh_.subscribe<sensor_msgs::CameraInfo>(config_.camera_topic, q,
                                                 boost::function<void(const sensor_msgs::CameraInfo::ConstPtr&)>(
                                                     [this](const auto& m) { core_.on_image(to_ns(m->header.stamp)); }),
                                                 ros::VoidConstPtr(), hints));
    }
  }
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>(config_.output_topic, q);
  if (config_.publish_tf) tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", q);
  diagnostics_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>(config_.diagnostics_topic, 10, true);
}

int LiveNode::run() {
  start_io();
  core_.start();
  // The master is polled from a thread of its own: a call to a dead master must not
  // delay the callbacks. Every 2 s, at the lowest priority: each check is an XML-RPC call
  // that wakes the master's Python process, which competes with the callbacks for the cores.
  std::atomic<bool> master_lost{false}, stop_watch{false};
  std::thread watch([&] {
    ::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 19);
    while (!stop_watch) {
      if (!ros::master::check()) {
        master_lost = true;
        return;
      }
      for (int k = 0; k < 20 && !stop_watch; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  while (ros::ok() && !master_lost && !system::stop_requested()) {
    queue->callAvailable(ros::WallDuration(0.002));
    core_.poll();
  }
  stop_watch = true;
  watch.join();
  queue->callAvailable();  // what already arrived is still processed
  core_.finish();
  if (master_lost) {
    throw std::runtime_error(fmt::format("camstick node: lost the ROS master at {}; outputs written{}; exiting",
                                         ros::master::getURI(),
                                         config_.out_dir.empty() ? "" : " to " + config_.out_dir));
  }
  core_.publish_final_diagnostics();
  return 0;
}

}  // namespace

/// How long the start waits for the ROS master (s).
constexpr double kMasterWaitS = 2.0;

int run_live_node(const NodeArguments& arguments) {
  std::vector<std::string> args = {"camstick_node"};
  args.insert(args.end(), arguments.ros_args.begin(), arguments.ros_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  // Ctrl-C and SIGTERM reach camstick's stop flag (core/system/interrupt.h), not roscpp's
  // handler: one way to stop, polled by the loop, which then writes the outputs.
  // ros::init sets `_param:=value` arguments on the master and, by default, waits for it
  // for ever: a bounded wait lets the check below say "no ROS master" instead of a hang.
  ros::master::setRetryTimeout(ros::WallDuration(kMasterWaitS));
  ros::init(argc, argv.data(), "camstick", ros::init_options::NoRosout | ros::init_options::NoSigintHandler);
  if (argc > 1)
    throw InputError(
        fmt::format("camstick node: argument '{}' is not a ROS remapping (expected name:=value)", argv[1]));
  if (!ros::master::check()) {
    throw std::runtime_error(
        fmt::format("camstick node: no ROS master at {} (start roscore first)", ros::master::getURI()));
  }
  ros::master::setRetryTimeout(ros::WallDuration(0));  // 0: wait as roscpp does, the master is up
  ros::start();
  YAML::Node overrides;
  XmlRpc::XmlRpcValue private_params;
  if (ros::param::get(ros::this_node::getName(), private_params) &&
      private_params.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    overrides = to_yaml(private_params);
  }
  const NodeConfig config =
      NodeConfig::load(arguments.config_file, overrides, "ROS parameters of " + ros::this_node::getName());
  const NodeCalibration calibration = load_node_calibration(
      config, arguments.config_file.empty() ? "ROS parameters of " + ros::this_node::getName() : arguments.config_file);
  print_start_notes(config, calibration);
  LiveNode node(config, calibration, arguments.command.empty() ? "camstick node" : arguments.command);
  const int code = node.run();
  ros::shutdown();
  return code;
}

}  // namespace camstick::drivers
