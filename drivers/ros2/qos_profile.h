#pragma once
/// The QoS of a recorded topic as rosbag2 stores it (`offered_qos_profiles`: a YAML list
/// of profiles serialised to a string, in the MCAP channel metadata, the sqlite3 topics
/// table and metadata.yaml). camstick writes the integer form of rosbag2 before metadata
/// version 9 (Humble), which Jazzy's rosbag2 also reads (it tells the two forms apart).
/// rmw enums: history 1 keep_last, 2 keep_all; reliability 1 reliable, 2 best_effort;
/// durability 1 transient_local, 2 volatile; liveliness 1 automatic. Durations are
/// rmw's "infinite" {sec: 9223372036, nsec: 854775807}.
#include <string>

namespace camstick::ros2 {

struct QosProfile {
  int depth = 10;                ///< keep_last depth (rclcpp's default 10; tf_static 1)
  bool reliable = true;          ///< false: best effort
  bool transient_local = false;  ///< true for /tf_static (latched)

  /// rclcpp's default publisher profile (keep last 10, reliable, volatile).
  static QosProfile publisher_default() { return {}; }
  /// tf2_ros's static broadcaster (keep last 1, reliable, transient local).
  static QosProfile static_broadcaster() { return {1, true, true}; }
};

/// The offered_qos_profiles string of one publisher with `profile`.
std::string offered_qos_profiles_text(const QosProfile& profile);

}  // namespace camstick::ros2
