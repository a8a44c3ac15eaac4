#include "drivers/ros2/node/ros2_node.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>
#include <vector>

#include "core/errors.h"
#include "core/system/interrupt.h"
#include "drivers/live/live_node_core.h"
#include "drivers/ros2/dds/ros2_participant.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/tf/tf_tracker_stream.h"

namespace camstick::drivers {
namespace {

using ros2::dds::CdrReader;
using ros2::dds::Participant;
using ros2::dds::ReaderWaitSet;
using ros2::dds::Writer;
namespace msg = ros2::msg;

/// tf2_ros's QoS (tf2_ros/qos.hpp): /tf keep last 100; /tf_static transient local, the
/// listener keep last 100 and the static broadcaster keep last 1. Depth is no matching
/// rule, so the inputs keep queue_size messages.
ros2::QosProfile tf_listener_qos(int depth) { return {depth, true, false}; }
ros2::QosProfile tf_static_listener_qos(int depth) { return {depth, true, true}; }

/// One input topic: its reader and what to do with each decoded message.
struct Input {
  std::unique_ptr<CdrReader> reader;
  std::function<void(std::span<const std::uint8_t>)> on_cdr;
};

class Ros2Node : public LiveNodeTransport {
 public:
  Ros2Node(const NodeConfig& config, const NodeCalibration& calibration, std::string command, int domain_id)
      : config_(config),
        participant_(domain_id),
        core_(config, calibration, std::move(command), *this),
        tf_stream_(
            TfTrackerStream::Options{config.world_frame, {config.controller_frames[0], config.controller_frames[1]}}) {}

  int run();

  void publish_pose(const fusion::CameraEstimate& estimate, std::int64_t stamp_ns) override {
    pose_writer_->write(
        ros2::pose_with_covariance_msg(estimate.T_W_C, estimate.covariance, 0.0, stamp_ns, config_.world_frame));
  }
  void publish_tf(const fusion::CameraEstimate& estimate, std::int64_t stamp_ns) override {
    msg::TFMessage tf;
    tf.transforms.push_back(
        ros2::transform_stamped_msg(estimate.T_W_C, 0.0, stamp_ns, config_.world_frame, config_.camera_frame));
    tf_writer_->write(tf);
  }
  void add_diagnostic_values(DiagnosticReport& report) override {
    // Whether each input has a publisher the node is matched with ("is my driver there?").
    for (const Input& input : inputs_) {
      report.values.emplace_back("publishers_" + input.reader->topic(),
                                 std::to_string(input.reader->matched_writers()));
    }
    if (config_.input != NodeConfig::Input::kTf) return;
    report.values.emplace_back("tf_static_received", std::to_string(tf_static_received_));
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string path = tf_stream_.path_text(k);
      report.values.emplace_back(fmt::format("controller_{}_tf_path", k + 1), path.empty() ? "none yet" : path);
    }
  }
  void publish_diagnostics(const DiagnosticReport& report) override {
    msg::DiagnosticArray array;
    array.header.stamp = ros2::time_from_ns(static_cast<std::int64_t>(live_wall_now_s() * 1e9));
    msg::DiagnosticStatus status;
    status.level = static_cast<std::uint8_t>(report.level);
    status.name = report.name;
    status.message = report.message;
    status.hardware_id = report.hardware_id;
    for (const auto& [key, value] : report.values) status.values.push_back({key, value});
    array.status.push_back(status);
    diagnostics_writer_->write(array);
  }

 private:
  void start_io();
  /// Decodes one message of topic `topic`; a malformed one is counted and dropped.
  template <typename T>
  std::optional<T> decode(std::span<const std::uint8_t> cdr, const std::string& topic);
  template <typename T>
  void subscribe(const std::string& topic, const ros2::QosProfile& qos, std::function<void(const T&)> handle);
  /// A refused message: counted by reason, the first of each reason said on stderr.
  void refuse(const std::string& topic, const ros2::Refusal& refusal);
  void on_tf(const msg::TFMessage& message, bool is_static);
  void pass_composed_poses();
  template <typename Stamped>
  std::optional<std::int64_t> stamp_of(const Stamped& m, const std::string& topic);

  NodeConfig config_;
  Participant participant_;
  LiveNodeCore core_;
  TfTrackerStream tf_stream_;
  std::vector<Input> inputs_;
  std::unique_ptr<Writer<msg::PoseWithCovarianceStamped>> pose_writer_;
  std::unique_ptr<Writer<msg::TFMessage>> tf_writer_;
  std::unique_ptr<Writer<msg::DiagnosticArray>> diagnostics_writer_;
  std::set<std::string> reasons_said_;
  long tf_not_composed_ = 0;
  long tf_static_received_ = 0;
};

void Ros2Node::refuse(const std::string& topic, const ros2::Refusal& refusal) {
  core_.refuse_message(refusal.reason);
  if (reasons_said_.insert(refusal.reason).second) {
    std::fprintf(stderr, "camstick node: refused a message on %s: %s (counted as messages_refused.%s)\n", topic.c_str(),
                 refusal.detail.c_str(), refusal.reason.c_str());
  }
}

template <typename T>
std::optional<T> Ros2Node::decode(std::span<const std::uint8_t> cdr, const std::string& topic) {
  try {
    return ros2::decode_cdr<T>(cdr, topic);
  } catch (const InputError& e) {
    refuse(topic, {"malformed_cdr", e.what()});
    return std::nullopt;
  }
}

template <typename T>
void Ros2Node::subscribe(const std::string& topic, const ros2::QosProfile& qos, std::function<void(const T&)> handle) {
  Input input;
  input.reader = std::make_unique<CdrReader>(participant_, topic, T::kTypeName, qos);
  input.on_cdr = [this, topic, handle = std::move(handle)](std::span<const std::uint8_t> cdr) {
    if (const std::optional<T> m = decode<T>(cdr, topic)) handle(*m);
  };
  inputs_.push_back(std::move(input));
}

template <typename Stamped>
std::optional<std::int64_t> Ros2Node::stamp_of(const Stamped& m, const std::string& topic) {
  const ros2::Checked<std::int64_t> stamp = ros2::stamp_ns(m.header.stamp);
  if (!stamp) {
    refuse(topic, stamp.refusal);
    return std::nullopt;
  }
  return *stamp.value;
}

void Ros2Node::on_tf(const msg::TFMessage& message, bool is_static) {
  const std::string topic = is_static ? "/tf_static" : "/tf";
  for (const msg::TransformStamped& t : message.transforms) {
    const std::string parent = normalized_frame(t.header.frame_id), child = normalized_frame(t.child_frame_id);
    core_.note_tf_frame(parent, child);
    const std::optional<std::int64_t> stamp = stamp_of(t, topic);
    if (!stamp) continue;
    const ros2::Checked<Pose> pose = ros2::pose_from_msg(t.transform);
    if (!pose) {
      refuse(topic, pose.refusal);
      continue;
    }
    const StampedTransform transform{*stamp, parent, child, *pose.value};
    try {
      if (is_static) ++tf_static_received_;
      if (is_static) tf_stream_.add_static(transform);
      else if (tf_stream_.add_dynamic(transform) != TfAdded::kInserted) core_.refuse_message("tf_repeated_or_old");
    } catch (const InputError& e) {
      // Another node's tf that contradicts the tree (a second parent, a cycle): not ours to stop for.
      refuse(topic, {"tf_tree_conflict", e.what()});
    }
  }
  pass_composed_poses();
}

void Ros2Node::pass_composed_poses() {
  // Poses that waited for their path (a /tf_static that came after the first /tf) come out
  // together, tracker by tracker: into fuse's (stamp, device) order first.
  std::vector<TrackerPose> ready = tf_stream_.take_ready();
  std::stable_sort(ready.begin(), ready.end(), [](const TrackerPose& a, const TrackerPose& b) {
    return a.stamp_ns != b.stamp_ns ? a.stamp_ns < b.stamp_ns : a.tracker < b.tracker;
  });
  for (const TrackerPose& p : ready) {
    PoseSample sample;
    sample.t_s = core_.seconds_at(p.stamp_ns);
    sample.device = static_cast<int>(p.tracker) + 1;
    sample.T_W_H = p.T_target_tracker;
    core_.receive(core_.pose_stream(0), sample);
  }
  // Samples the tree could not compose (no path yet when they left its window, a stamp not
  // after the tracker's previous one, ...) never reach the fusion: counted here.
  long not_composed = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    for (const auto& [reason, n] : tf_stream_.rejected(k)) not_composed += n;
  }
  if (not_composed > tf_not_composed_) core_.refuse_message("tf_not_composed", not_composed - tf_not_composed_);
  tf_not_composed_ = not_composed;
}

void Ros2Node::start_io() {
  const int q = config_.queue_size;
  const ros2::QosProfile input_qos{q, true, false};
  switch (config_.input) {
    case NodeConfig::Input::kTf:
      subscribe<msg::TFMessage>("/tf_static", tf_static_listener_qos(std::max(q, 100)),
                                [this](const msg::TFMessage& m) { on_tf(m, true); });
      subscribe<msg::TFMessage>("/tf", tf_listener_qos(q), [this](const msg::TFMessage& m) { on_tf(m, false); });
      break;
    case NodeConfig::Input::kPoseStamped:
    case NodeConfig::Input::kPoseWithCovariance:
      for (int k = 0; k < 2; ++k) {
        const std::string topic = config_.controller_topics[k];
        const auto handle = [this, k, topic](const auto& m) {
          const std::optional<std::int64_t> stamp = stamp_of(m, topic);
          if (!stamp) return;
          const ros2::Checked<PoseSample> sample = ros2::sample_from_msg(m, k + 1, core_.origin_ns(*stamp));
          if (sample) core_.receive(core_.pose_stream(k), *sample.value);
          else refuse(topic, sample.refusal);
        };
        if (config_.input == NodeConfig::Input::kPoseStamped) subscribe<msg::PoseStamped>(topic, input_qos, handle);
        else subscribe<msg::PoseWithCovarianceStamped>(topic, input_qos, handle);
      }
      break;
  }
  for (int k = 0; k < 2; ++k) {
    if (config_.imu_topics[k].empty()) continue;
    const std::string topic = config_.imu_topics[k];
    subscribe<msg::Imu>(topic, input_qos, [this, k, topic, stream = core_.imu_stream(k)](const msg::Imu& m) {
      const std::optional<std::int64_t> stamp = stamp_of(m, topic);
      if (!stamp) return;
      const ros2::Checked<ImuSample> sample = ros2::imu_from_msg(m, k + 1, core_.origin_ns(*stamp));
      if (sample) core_.receive(stream, *sample.value);
      else refuse(topic, sample.refusal);
    });
  }
  if (!config_.camera_topic.empty()) {
    const std::string topic = config_.camera_topic;
    const auto image = [this, topic](const auto& m) {
      if (const std::optional<std::int64_t> stamp = stamp_of(m, topic)) core_.on_image(*stamp);
    };
    switch (config_.camera_kind) {
      case NodeConfig::CameraKind::kImage: subscribe<msg::Image>(topic, input_qos, image); break;
      case NodeConfig::CameraKind::kCompressedImage: subscribe<msg::CompressedImage>(topic, input_qos, image); break;
      case NodeConfig::CameraKind::kCameraInfo: subscribe<msg::CameraInfo>(topic, input_qos, image); break;
    }
  }
  pose_writer_ = std::make_unique<Writer<msg::PoseWithCovarianceStamped>>(participant_, config_.output_topic,
                                                                          ros2::QosProfile{q, true, false});
  if (config_.publish_tf) {
    tf_writer_ = std::make_unique<Writer<msg::TFMessage>>(participant_, "/tf", ros2::QosProfile{100, true, false});
  }
  diagnostics_writer_ = std::make_unique<Writer<msg::DiagnosticArray>>(participant_, config_.diagnostics_topic,
                                                                       ros2::QosProfile::publisher_default());
}

int Ros2Node::run() {
  start_io();
  core_.start();
  ReaderWaitSet waitset(participant_);
  for (const Input& input : inputs_) waitset.attach(*input.reader);
  const auto take_all = [&] {
    for (Input& input : inputs_) input.reader->take(input.on_cdr);
  };
  while (!system::stop_requested()) {
    waitset.wait(0.002);
    take_all();
    core_.poll();
  }
  take_all();  // what already arrived is still processed
  core_.finish();
  core_.publish_final_diagnostics();
  return 0;
}

}  // namespace

int run_ros2_node(const Ros2NodeArguments& arguments) {
  const int domain_id = ros2::dds::domain_id_from_environment();
  const NodeConfig config = NodeConfig::load(arguments.config_file, YAML::Node(), "");
  // Topic names are checked before anything starts.
  for (const std::string& topic : {config.output_topic, config.diagnostics_topic}) ros2::dds::dds_topic_name(topic);
  const NodeCalibration calibration =
      load_node_calibration(config, arguments.config_file.empty() ? "camstick node --ros2" : arguments.config_file);
  print_start_notes(config, calibration);
  Ros2Node node(config, calibration, arguments.command.empty() ? "camstick node --ros2" : arguments.command, domain_id);
  return node.run();
}

}  // namespace camstick::drivers
