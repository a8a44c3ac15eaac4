#pragma once
/// node.yaml, the summary a live node writes beside its outputs (rewritten with them): what
/// it fused, counted and measured. One struct with its one writer and its one reader: the
/// nodes write it, the HILs read it back for their reports. Latencies in ms.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "drivers/live/latency_histogram.h"

namespace camstick::drivers {

struct NodeSummary {
  std::string filter;
  std::string tracker_error_model;             ///< filter_registry.h tracker_error_model
  std::string calibration;                     ///< the calibration file's path
  bool fusing = false;                         ///< false without a calibration
  std::optional<std::int64_t> time_origin_ns;  ///< the origin of every output time; none before the first message
  std::vector<int> cpus;                       ///< the CPUs the node may run on
  long samples_received[2] = {0, 0};           ///< per controller
  long accepted = 0, not_used = 0, rejected = 0, reinitializations = 0, divergences = 0;
  std::map<std::string, long> rejected_by_reason;
  long estimates_valid = 0, estimates_invalid = 0, published = 0;
  long images_received = 0, images_refused_not_increasing = 0, images_answered = 0, images_valid = 0;
  long imu_received = 0, imu_not_used = 0;
  /// Samples the connection merge released after merge_max_wait_s, and after one that
  /// fuse reads after them.
  long merge_timed_out = 0, merge_misordered = 0;
  /// Input messages refused before the fusion, by reason (the ROS 2 node's message checks,
  /// drivers/ros2/message_checks.h: a stamp out of range, a non-finite value, ...).
  std::map<std::string, long> messages_refused;
  double latency_max_ms = 0;  ///< the largest latency of any diagnostics window
  LatencySummary latency;     ///< message stamp -> fused publish over the whole run (10 us bins)
  LatencySummary in_node;     ///< of it, the node's part: the message's callback -> publish

  /// The node.yaml text.
  std::string to_yaml() const;
  /// Parses node.yaml text (InputError naming `source` and the key on a missing or
  /// malformed key, or an unknown one).
  static NodeSummary parse(const std::string& text, const std::string& source);
};

}  // namespace camstick::drivers
