#include "drivers/ros2/qos_profile.h"

namespace camstick::ros2 {

std::string offered_qos_profiles_text(const QosProfile& p) {
  const std::string infinite = "\n    sec: 9223372036\n    nsec: 854775807";
  return "- history: 1\n  depth: " + std::to_string(p.depth) + "\n  reliability: " + (p.reliable ? "1" : "2") +
         "\n  durability: " + (p.transient_local ? "1" : "2") + "\n  deadline:" + infinite +
         "\n  lifespan:" + infinite + "\n  liveliness: 1\n  liveliness_lease_duration:" + infinite +
         "\n  avoid_ros_namespace_conventions: false";
}

}  // namespace camstick::ros2
