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
#include "core/fusion/filter_registry.h"
#include "core/io/calibration_file.h"
#include "core/system/interrupt.h"
#include "drivers/live/latency_histogram.h"
#include "drivers/live/live_fusion.h"
#include "drivers/live/node_summary.h"
#include "drivers/live/output_writer.h"
#include "drivers/live/process.h"
#include "drivers/live/stamp_order_merge.h"
#include "drivers/ros1/conversions.h"

namespace camstick::drivers {
namespace {

/// The node's input connections, as stamp_order_merge.h numbers them: the pose input
/// (one /tf connection, or one topic per controller), then each IMU topic.
int pose_streams(const NodeConfig& config) { return config.input == NodeConfig::Input::kTf ? 1 : 2; }
/// IMU topics go through the merge only for a filter that uses them (the others only count
/// them, and must not hold poses back for them).
int imu_streams(const NodeConfig& config) {
  return fusion::filter_descriptor(config.filter).uses_imu ? config.imu_topic_count() : 0;
}

/// The merge's and the in-node latency's clock: steady (a wall-clock step must not hold
/// or release samples).
double steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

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

/// Percentiles of a window of latencies (s); the window is consumed.
struct LatencyStats {
  double p50 = 0, p99 = 0, max = 0;
  long count = 0;
};
LatencyStats stats_of(std::vector<double>& window) {
  LatencyStats s;
  s.count = static_cast<long>(window.size());
  if (window.empty()) return s;
  std::sort(window.begin(), window.end());
  const auto at = [&](double q) { return window[std::min(window.size() - 1, static_cast<size_t>(q * window.size()))]; };
  s.p50 = at(0.5);
  s.p99 = at(0.99);
  s.max = window.back();
  return s;
}

class LiveNode {
 public:
  LiveNode(const NodeConfig& config, std::optional<CalibrationFile> calibration, std::string calibration_problem,
           std::string command)
      : config_(config),
        calibration_problem_(std::move(calibration_problem)),
        command_(std::move(command)),
        fusion_(config, calibration),
        merge_(pose_streams(config), imu_streams(config), config.merge_max_wait_s) {}

  int run();

 private:
  void start_io();
  void on_tf(const tf2_msgs::TFMessage::ConstPtr& msg);
  /// An item that arrived on input connection `stream` (stamp_order_merge.h): into the
  /// merge, and whatever it releases into the fusion.
  void receive(int stream, const StampOrderMerge::Item& item);
  void process(const std::vector<StampOrderMerge::Released>& items);
  void on_sample(const PoseSample& sample, double arrival_steady_s);
  void on_camera(const ros::Time& stamp);
  void ensure_origin(const ros::Time& stamp);
  void check_inputs(double now_wall_s);
  void publish_diagnostics(bool stale);
  NodeSummary summary() const;
  void hand_over();

  NodeConfig config_;
  std::string calibration_problem_;
  std::string command_;
  LiveFusion fusion_;
  StampOrderMerge merge_;
  std::optional<std::int64_t> origin_ns_;
  ros::NodeHandle nh_;
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher pose_pub_, tf_pub_, diagnostics_pub_;
  std::unique_ptr<OutputWriter> writer_;
  std::int64_t last_tf_ns_ = -1;
  double start_wall_s_ = 0;
  std::array<double, 2> last_sample_wall_s_{-1, -1};
  std::array<bool, 2> reported_missing_{false, false};
  std::array<long, 2> window_received_{};
  double window_start_wall_s_ = 0;
  std::vector<double> latency_window_s_;
  LatencyStats last_latency_;
  double latency_max_total_s_ = 0;
  LatencyHistogram latency_run_;  ///< stamp -> publish over the whole run
  LatencyHistogram in_node_run_;  ///< arrival in the node -> publish over the whole run
  long published_ = 0;
  std::set<std::string> frames_seen_;
  bool stale_ = false;
};

void LiveNode::ensure_origin(const ros::Time& stamp) {
  if (origin_ns_) return;
  origin_ns_ = config_.time_origin_s ? *config_.time_origin_s * 1000000000LL
                                     : static_cast<std::int64_t>(stamp.sec) * 1000000000LL;
}

void LiveNode::on_tf(const tf2_msgs::TFMessage::ConstPtr& msg) {
  for (const geometry_msgs::TransformStamped& t : msg->transforms) {
    const std::string parent = strip_slash(t.header.frame_id), child = strip_slash(t.child_frame_id);
    if (frames_seen_.size() < 64) frames_seen_.insert(parent + "->" + child);
    if (parent != config_.world_frame) continue;
    for (int k = 0; k < 2; ++k) {
      if (child != config_.controller_frames[k]) continue;
      ensure_origin(t.header.stamp);
      receive(0, sample_from_msg(t, k + 1, *origin_ns_));
    }
  }
}

void LiveNode::receive(int stream, const StampOrderMerge::Item& item) {
  if (const auto* sample = std::get_if<PoseSample>(&item)) {
    // Input diagnostics count arrivals, whatever the merge holds.
    last_sample_wall_s_[sample->device - 1] = ros::WallTime::now().toSec();
    ++window_received_[sample->device - 1];
  }
  if (stream < 0) {  // an IMU topic the filter does not use: counted, not merged
    fusion_.on_imu(std::get<ImuSample>(item));
    return;
  }
  const double now = steady_now_s();
  merge_.push(stream, item, now);
  process(merge_.release(now));
}

void LiveNode::process(const std::vector<StampOrderMerge::Released>& items) {
  for (const StampOrderMerge::Released& released : items) {
    if (const auto* sample = std::get_if<PoseSample>(&released.item)) on_sample(*sample, released.arrival_s);
    else fusion_.on_imu(std::get<ImuSample>(released.item));
  }
}

void LiveNode::on_sample(const PoseSample& sample, double arrival_steady_s) {
  const std::optional<fusion::CameraEstimate> estimate = fusion_.on_sample(sample);
  if (!estimate || !estimate->valid) return;
  pose_pub_.publish(
      pose_with_covariance_msg(estimate->T_W_C, estimate->covariance, estimate->t_s, *origin_ns_, config_.world_frame));
  const ros::Time stamp = stamp_at(sample.t_s, *origin_ns_);
  const std::int64_t ns = to_ns(stamp);
  if (config_.publish_tf && ns > last_tf_ns_) {
    // tf refuses a second transform at the same stamp; the first answer of a stamp goes out.
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(
        transform_stamped_msg(estimate->T_W_C, estimate->t_s, *origin_ns_, config_.world_frame, config_.camera_frame));
    tf_pub_.publish(tf);
    last_tf_ns_ = ns;
  }
  ++published_;
  // End-to-end latency: the driver stamps its messages with the wall clock at acquisition.
  // Of it, the node's own part: from the message's arrival in the node (its callback) to
  // the publish, the merge's hold included.
  const double latency_s = ros::WallTime::now().toSec() - stamp.toSec();
  latency_window_s_.push_back(latency_s);
  latency_run_.add(latency_s);
  in_node_run_.add(steady_now_s() - arrival_steady_s);
}

void LiveNode::on_camera(const ros::Time& stamp) {
  ensure_origin(stamp);
  fusion_.on_image(seconds_since(stamp, *origin_ns_));
}

void LiveNode::check_inputs(double now_wall_s) {
  for (int k = 0; k < 2; ++k) {
    const double since = now_wall_s - (last_sample_wall_s_[k] < 0 ? start_wall_s_ : last_sample_wall_s_[k]);
    if (since > config_.input_wait_s && !reported_missing_[k]) {
      reported_missing_[k] = true;
      const std::string what = config_.input == NodeConfig::Input::kTf
                                   ? fmt::format("tf {} -> {}", config_.world_frame, config_.controller_frames[k])
                                   : fmt::format("topic {}", config_.controller_topics[k]);
      std::string seen;
      for (const std::string& f : frames_seen_) seen += (seen.empty() ? "" : ", ") + f;
      std::fprintf(stderr, "camstick node: no %s for %.1f s (controller %d)%s\n", what.c_str(), since, k + 1,
                   config_.input == NodeConfig::Input::kTf
                       ? (" ; tf frames seen: " + (seen.empty() ? std::string("none") : seen)).c_str()
                       : "");
    } else if (since <= config_.input_wait_s && reported_missing_[k]) {
      reported_missing_[k] = false;
      std::fprintf(stderr, "camstick node: controller %d is back\n", k + 1);
    }
  }
}

void LiveNode::publish_diagnostics(bool stale) {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "camstick: fused camera pose";
  status.hardware_id = config_.camera_frame;
  const double now = ros::WallTime::now().toSec();
  const double window = std::max(1e-9, now - window_start_wall_s_);
  std::string missing;
  for (int k = 0; k < 2; ++k) {
    if (reported_missing_[k]) {
      missing += fmt::format("{}no input for controller {} ({})", missing.empty() ? "" : "; ", k + 1,
                             config_.input == NodeConfig::Input::kTf
                                 ? config_.world_frame + " -> " + config_.controller_frames[k]
                                 : config_.controller_topics[k]);
    }
  }
  if (!fusion_.fusing()) {
    status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    status.message = calibration_problem_;
  } else if (reported_missing_[0] && reported_missing_[1]) {
    status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    status.message = missing;
  } else if (stale) {
    status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    status.message = fmt::format("camera pose invalid: no controller sample for more than {} s (fusion.timeout_s)",
                                 config_.fusion.timeout_s);
  } else if (!missing.empty()) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = missing;
  } else {
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.message = std::string("camera pose ") + fusion_.last_status();
  }
  const auto add = [&](const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    status.values.push_back(kv);
  };
  const fusion::FusionCounters& c = fusion_.counters();
  add("valid",
      stale || !fusion_.fusing() ? "false" : (std::string(fusion_.last_status()) == "valid" ? "true" : "false"));
  add("status", stale ? "timed_out" : fusion_.last_status());
  for (int k = 0; k < 2; ++k) {
    add(fmt::format("controller_{}_rate_hz", k + 1), fmt::format("{:.1f}", window_received_[k] / window));
    add(fmt::format("controller_{}_received", k + 1), std::to_string(fusion_.samples_received(k + 1)));
  }
  add("samples_accepted", std::to_string(c.accepted));
  add("samples_rejected", std::to_string(c.total_rejected()));
  for (const auto& [reason, n] : c.rejected_by_reason()) add("rejected_" + reason, std::to_string(n));
  add("reinitializations", std::to_string(c.reinitializations));
  add("divergences", std::to_string(c.divergences));
  add("estimates_valid", std::to_string(fusion_.estimates_valid()));
  add("estimates_invalid", std::to_string(fusion_.estimates_invalid()));
  add("published", std::to_string(published_));
  add("images_received", std::to_string(fusion_.images_received()));
  add("imu_received", std::to_string(fusion_.imu_received()));
  add("imu_not_used", std::to_string(fusion_.imu_not_used()));
  add("merge_held", std::to_string(merge_.held()));
  add("merge_timed_out", std::to_string(merge_.timed_out()));
  add("merge_misordered", std::to_string(merge_.misordered()));
  add("images_refused_not_increasing", std::to_string(fusion_.images_refused()));
  add("images_answered", std::to_string(fusion_.images_answered()));
  add("images_valid", std::to_string(fusion_.images_valid()));
  last_latency_ = stats_of(latency_window_s_);
  latency_max_total_s_ = std::max(latency_max_total_s_, last_latency_.max);
  add("latency_p50_ms", fmt::format("{:.3f}", 1e3 * last_latency_.p50));
  add("latency_p99_ms", fmt::format("{:.3f}", 1e3 * last_latency_.p99));
  add("latency_max_ms", fmt::format("{:.3f}", 1e3 * last_latency_.max));
  add("latency_max_since_start_ms", fmt::format("{:.3f}", 1e3 * latency_max_total_s_));
  add("time_origin_ns", origin_ns_ ? std::to_string(*origin_ns_) : "none yet");
  latency_window_s_.clear();
  window_received_ = {0, 0};
  window_start_wall_s_ = now;
  array.status.push_back(status);
  diagnostics_pub_.publish(array);
}

NodeSummary LiveNode::summary() const {
  const fusion::FusionCounters& c = fusion_.counters();
  NodeSummary s;
  s.filter = config_.filter;
  s.tracker_error_model = fusion::tracker_error_model(config_.filter, config_.fusion);
  s.calibration = config_.calibration;
  s.fusing = fusion_.fusing();
  s.time_origin_ns = origin_ns_;
  s.cpus = allowed_cpus();
  for (int k = 0; k < 2; ++k) s.samples_received[k] = fusion_.samples_received(k + 1);
  s.accepted = c.accepted;
  s.not_used = c.not_used;
  s.rejected = c.total_rejected();
  s.reinitializations = c.reinitializations;
  s.divergences = c.divergences;
  s.rejected_by_reason = c.rejected_by_reason();
  s.estimates_valid = fusion_.estimates_valid();
  s.estimates_invalid = fusion_.estimates_invalid();
  s.published = published_;
  s.images_received = fusion_.images_received();
  s.images_refused_not_increasing = fusion_.images_refused();
  s.images_answered = fusion_.images_answered();
  s.images_valid = fusion_.images_valid();
  s.imu_received = fusion_.imu_received();
  s.imu_not_used = fusion_.imu_not_used();
  s.merge_timed_out = merge_.timed_out();
  s.merge_misordered = merge_.misordered();
  s.latency_max_ms = 1e3 * latency_max_total_s_;
  s.latency = latency_run_.summary();
  s.in_node = in_node_run_.summary();
  return s;
}

void LiveNode::hand_over() {
  if (writer_) writer_->hand_over(fusion_.take_tum_lines(), fusion_.take_csv_rows(), summary().to_yaml());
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
              ensure_origin(m->header.stamp);
              receive(k, sample_from_msg(*m, k + 1, *origin_ns_));
            }),
            ros::VoidConstPtr(), hints));
      }
      break;
    case NodeConfig::Input::kPoseWithCovariance:
      for (int k = 0; k < 2; ++k) {
        subscribers_.push_back(nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
            config_.controller_topics[k], q,
            boost::function<void(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr&)>([this, k](const auto& m) {
              ensure_origin(m->header.stamp);
              receive(k, sample_from_msg(*m, k + 1, *origin_ns_));
            }),
            ros::VoidConstPtr(), hints));
      }
      break;
  }
  const bool merge_imu = merge_.streams() > pose_streams(config_);
  for (int k = 0, stream = pose_streams(config_); k < 2; ++k) {
    if (config_.imu_topics[k].empty()) continue;
    subscribers_.push_back(
        nh_.subscribe<sensor_msgs::Imu>(config_.imu_topics[k], q,
                                        boost::function<void(const sensor_msgs::Imu::ConstPtr&)>(
                                            [this, k, stream = merge_imu ? stream : -1](const auto& m) {
                                              ensure_origin(m->header.stamp);
                                              receive(stream, imu_from_msg(*m, k + 1, *origin_ns_));
                                            }),
                                        ros::VoidConstPtr(), hints));
    ++stream;
  }
  if (!config_.camera_topic.empty()) {
    if (config_.camera_kind == NodeConfig::CameraKind::kImage) {
      subscribers_.push_back(nh_.subscribe<sensor_msgs::Image>(
          config_.camera_topic, q, boost::function<void(const sensor_msgs::Image::ConstPtr&)>([this](const auto& m) {
            on_camera(m->header.stamp);
          }),
          ros::VoidConstPtr(), hints));
    } else {
      subscribers_.push_back(
          nh_.subscribe<sensor_msgs::CameraInfo>(config_.camera_topic, q,
                                                 boost::function<void(const sensor_msgs::CameraInfo::ConstPtr&)>(
                                                     [this](const auto& m) { on_camera(m->header.stamp); }),
                                                 ros::VoidConstPtr(), hints));
    }
  }
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>(config_.output_topic, q);
  if (config_.publish_tf) tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", q);
  diagnostics_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>(config_.diagnostics_topic, 10, true);
  if (!config_.out_dir.empty()) {
    writer_ = std::make_unique<OutputWriter>(
        config_.out_dir, command_,
        io::format_tum(
            {}, fmt::format("fused T_W_C ({}), camstick node, calibration {}; t in s since time_origin_ns of node.yaml",
                            config_.filter, config_.calibration)),
        LiveFusion::csv_header(), !config_.camera_topic.empty(), config_.write_period_s);
  }
}

int LiveNode::run() {
  start_io();
  start_wall_s_ = window_start_wall_s_ = ros::WallTime::now().toSec();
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
  double next_diagnostics = start_wall_s_, next_hand_over = start_wall_s_ + config_.write_period_s;
  while (ros::ok() && !master_lost && !system::stop_requested()) {
    queue->callAvailable(ros::WallDuration(0.002));
    const double now = ros::WallTime::now().toSec();
    process(merge_.release(steady_now_s()));  // what waited for a connection that stayed silent
    check_inputs(now);
    // The pose goes stale when the newest sample is older than the timeout: say so at once.
    // (Wall time since the newest sample arrived: stamps need not be on this clock.)
    const double newest_arrival = std::max(last_sample_wall_s_[0], last_sample_wall_s_[1]);
    const bool stale = fusion_.fusing() && newest_arrival >= 0 && now - newest_arrival > config_.fusion.timeout_s;
    if (now >= next_diagnostics || stale != stale_) {
      stale_ = stale;
      publish_diagnostics(stale);
      next_diagnostics = now + config_.diagnostics_period_s;
    }
    if (now >= next_hand_over) {
      hand_over();
      next_hand_over = now + config_.write_period_s;
    }
  }
  stop_watch = true;
  watch.join();
  queue->callAvailable();  // what already arrived is still processed
  process(merge_.release_all());
  fusion_.finish();
  hand_over();
  if (writer_) writer_->stop();
  if (master_lost) {
    throw std::runtime_error(fmt::format("camstick node: lost the ROS master at {}; outputs written{}; exiting",
                                         ros::master::getURI(),
                                         config_.out_dir.empty() ? "" : " to " + config_.out_dir));
  }
  publish_diagnostics(stale_);
  return 0;
}

}  // namespace

int run_live_node(const NodeArguments& arguments) {
  std::vector<std::string> args = {"camstick_node"};
  args.insert(args.end(), arguments.ros_args.begin(), arguments.ros_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  // Ctrl-C and SIGTERM reach camstick's stop flag (core/system/interrupt.h), not roscpp's
  // handler: one way to stop, polled by the loop, which then writes the outputs.
  ros::init(argc, argv.data(), "camstick", ros::init_options::NoRosout | ros::init_options::NoSigintHandler);
  if (argc > 1)
    throw InputError(
        fmt::format("camstick node: argument '{}' is not a ROS remapping (expected name:=value)", argv[1]));
  if (!ros::master::check()) {
    throw std::runtime_error(
        fmt::format("camstick node: no ROS master at {} (start roscore first)", ros::master::getURI()));
  }
  ros::start();
  YAML::Node overrides;
  XmlRpc::XmlRpcValue private_params;
  if (ros::param::get(ros::this_node::getName(), private_params) &&
      private_params.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    overrides = to_yaml(private_params);
  }
  const NodeConfig config =
      NodeConfig::load(arguments.config_file, overrides, "ROS parameters of " + ros::this_node::getName());
  std::optional<CalibrationFile> calibration;
  std::string problem;
  if (config.calibration.empty()) {
    problem = "no calibration file (parameter 'calibration'): not fusing";
  } else if (!std::filesystem::exists(config.calibration)) {
    problem = fmt::format("calibration file {} does not exist: not fusing", config.calibration);
  } else {
    calibration = io::read_calibration(config.calibration);  // malformed: InputError, exit 2
  }
  if (!problem.empty()) std::fprintf(stderr, "camstick node: %s\n", problem.c_str());
  if (const std::string warning = fusion::correlated_error_warning(config.filter, config.fusion); !warning.empty()) {
    std::fprintf(stderr, "camstick node: warning: %s\n", warning.c_str());
  }
  LiveNode node(config, calibration, problem, arguments.command.empty() ? "camstick node" : arguments.command);
  const int code = node.run();
  ros::shutdown();
  return code;
}

}  // namespace camstick::drivers
