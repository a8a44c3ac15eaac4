#pragma once
/// The middleware-free body of every live node (ROS 1: drivers/ros1/live_node.cpp, ROS 2:
/// drivers/ros2/node/ros2_node.cpp): the time origin, the connection merge
/// (stamp_order_merge.h) in front of the live fusion (live_fusion.h), the checks of the
/// inputs (a silent controller named with the frames seen), the diagnostics' content, the
/// latency statistics, node.yaml (node_summary.h) and the output files (output_writer.h).
/// A node converts its middleware's messages to core samples and stamps, hands them here,
/// calls poll() from its loop, and publishes what this asks for through a LiveNodeTransport.
/// Stamps are ns since the epoch of the clock the driver stamps with; core times (t_s) are
/// s since the origin (NodeConfig::time_origin_s, or the whole second of the first stamp).
/// Wall times are CLOCK_REALTIME s; the merge runs on the steady clock.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/fusion/streaming_fusion.h"
#include "core/io/calibration_file.h"
#include "drivers/live/latency_histogram.h"
#include "drivers/live/live_fusion.h"
#include "drivers/live/node_calibration.h"
#include "drivers/live/node_config.h"
#include "drivers/live/node_summary.h"
#include "drivers/live/output_writer.h"
#include "drivers/live/stamp_order_merge.h"

namespace camstick::drivers {

/// One diagnostic_msgs/DiagnosticStatus without a middleware.
struct DiagnosticReport {
  static constexpr int kOk = 0, kWarn = 1, kError = 2;
  int level = kOk;
  std::string name;
  std::string message;
  std::string hardware_id;
  std::vector<std::pair<std::string, std::string>> values;
};

/// What a node's middleware publishes on the core's behalf.
class LiveNodeTransport {
 public:
  virtual ~LiveNodeTransport() = default;
  /// The fused camera pose T_world_camera (valid), stamped `stamp_ns`.
  virtual void publish_pose(const fusion::CameraEstimate& estimate, std::int64_t stamp_ns) = 0;
  /// tf world_frame -> camera_frame at `stamp_ns` (called once per stamp at most).
  virtual void publish_tf(const fusion::CameraEstimate& estimate, std::int64_t stamp_ns) = 0;
  virtual void publish_diagnostics(const DiagnosticReport& report) = 0;
  /// Values of the middleware's own to add to the diagnostics (e.g. the ROS 2 tf paths).
  virtual void add_diagnostic_values(DiagnosticReport&) {}
};

/// Says on stderr, at a node's start, why it does not fuse (calibration.problem) and the
/// filter's warning about a correlated tracker error (filter_registry.h), when there are.
void print_start_notes(const NodeConfig& config, const NodeCalibration& calibration);

/// The wall clock (s, CLOCK_REALTIME): drivers stamp with it.
double live_wall_now_s();

class LiveNodeCore {
 public:
  LiveNodeCore(const NodeConfig& config, const NodeCalibration& calibration, std::string command,
               LiveNodeTransport& transport);

  /// The origin (ns), fixed by the first call from the first message's stamp.
  std::int64_t origin_ns(std::int64_t first_stamp_ns);
  /// t_s of a stamp (ns), fixing the origin at the first call.
  double seconds_at(std::int64_t stamp_ns);

  /// The merge's connection of controller k's pose topic (0 for /tf), and of IMU k: -1
  /// for an IMU the filter does not take (counted, never merged).
  int pose_stream(int k) const;
  int imu_stream(int k) const;

  /// A tf edge seen, for the message naming a silent controller.
  void note_tf_frame(const std::string& parent, const std::string& child);
  /// An item that arrived on merge connection `stream` (-1: an IMU sample counted only).
  void receive(int stream, const StampOrderMerge::Item& item);
  /// A camera stamp (ns).
  void on_image(std::int64_t stamp_ns);
  /// Input messages refused before the fusion (message checks), by reason.
  void refuse_message(const std::string& reason, long count = 1);

  /// Opens the output writer (InputError for an out_dir that may not be replaced).
  void start();
  /// Called from the node's loop: releases what waited for a silent connection, checks the
  /// inputs, publishes the diagnostics when due (or when validity changed), hands the
  /// outputs over when due.
  void poll();
  /// End of input: releases every held sample, answers the waiting images and writes the
  /// outputs one last time.
  void finish();
  /// The diagnostics once more (after finish()).
  void publish_final_diagnostics();

  const LiveFusion& fusion() const { return fusion_; }
  NodeSummary summary() const;

 private:
  void process(const std::vector<StampOrderMerge::Released>& items);
  void on_sample(const PoseSample& sample, double arrival_steady_s);
  void check_inputs(double now_wall_s);
  void publish_diagnostics(bool stale);
  void hand_over();
  std::string input_name(int k) const;

  NodeConfig config_;
  std::string calibration_problem_;
  std::string command_;
  LiveNodeTransport& transport_;
  LiveFusion fusion_;
  StampOrderMerge merge_;
  std::optional<std::int64_t> origin_ns_;
  std::unique_ptr<OutputWriter> writer_;
  std::int64_t last_tf_ns_ = -1;
  double start_wall_s_ = 0;
  double next_diagnostics_s_ = 0, next_hand_over_s_ = 0;
  std::array<double, 2> last_sample_wall_s_{-1, -1};
  std::array<bool, 2> reported_missing_{false, false};
  std::array<long, 2> window_received_{};
  double window_start_wall_s_ = 0;
  std::vector<double> latency_window_s_;
  double latency_max_total_s_ = 0;
  LatencyHistogram latency_run_;  ///< stamp -> publish over the whole run
  LatencyHistogram in_node_run_;  ///< arrival in the node -> publish over the whole run
  long published_ = 0;
  std::set<std::string> frames_seen_;
  std::map<std::string, long> messages_refused_;
  bool stale_ = false;
};

}  // namespace camstick::drivers
