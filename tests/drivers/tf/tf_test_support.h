#pragma once
// The tf tests' shared pieces: tf2's own BufferCore (ROS 1's tf2, an implementation
// independent of drivers/tf) fed with the same transforms, random walks of poses, and the
// error between two poses.
#include <geometry_msgs/TransformStamped.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>

#include <optional>
#include <random>
#include <string>

#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "drivers/ros1/conversions.h"
#include "drivers/tf/tf_tree.h"

namespace camstick::testing {

inline geometry_msgs::TransformStamped tf_msg(const drivers::StampedTransform& t) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = drivers::time_from_ns(t.stamp_ns);
  m.header.frame_id = t.parent;
  m.child_frame_id = t.child;
  m.transform = drivers::transform_to_msg(t.T_parent_child);
  return m;
}

/// tf2's buffer over the whole test (no pruning within 1000 s).
inline tf2::BufferCore tf2_buffer() { return tf2::BufferCore(ros::Duration(1000.0)); }

/// T_target_source from tf2, or nullopt where tf2 refuses (no path, extrapolation).
inline std::optional<Pose> tf2_lookup(const tf2::BufferCore& buffer, const std::string& target,
                                      const std::string& source, std::int64_t stamp_ns) {
  try {
    return drivers::pose_from_msg(buffer.lookupTransform(target, source, drivers::time_from_ns(stamp_ns)).transform);
  } catch (const tf2::TransformException&) {
    return std::nullopt;
  }
}

/// A pose that moves by at most `step_rad` and `step_m` from `T` (a random walk's step).
inline Pose walked(const Pose& T, std::mt19937_64& rng, double step_m, double step_rad) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d xi;
  xi << step_m * u(rng), step_m * u(rng), step_m * u(rng), step_rad * u(rng), step_rad * u(rng), step_rad * u(rng);
  return T * se3::exp(xi);
}

inline double pose_distance(const Pose& a, const Pose& b) {
  const PoseError e = pose_error(a, b);
  return std::max(e.translation_m, e.rotation_rad);
}

}  // namespace camstick::testing
