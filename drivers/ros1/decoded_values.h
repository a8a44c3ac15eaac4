#pragma once
/// Checks of what a ROS 1 message decoded to, where it becomes a camstick sample: a
/// damaged bag (or a driver that lost tracking) decodes to NaN, to a quaternion that is
/// not a rotation, or to a stamp whose nanoseconds overflow; such a sample must be
/// refused and counted, never written. Include from ROS translation units only (C++17).
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <ros/time.h>

#include <string>

#include "core/geometry/types.h"

namespace camstick::drivers {

/// The reason `stamp` cannot be a sample's time ("invalid stamp (nsec >= 1e9)", and when
/// `zero_allowed` is false "zero stamp"), or "" when it can.
std::string stamp_problem(const ros::Time& stamp, bool zero_allowed);

/// A decoded pose as a rigid transform, or the reason it is none.
struct CheckedPose {
  Pose T = Pose::Identity();  ///< valid when problem is empty (m)
  /// "non-finite translation", "non-finite quaternion" or "quaternion norm not 1 (beyond
  /// 1e-3)"; a norm within 1e-3 of 1 (kTumQuaternionNormTolerance) is normalised.
  std::string problem;
  bool ok() const { return problem.empty(); }
};
CheckedPose checked_pose(const geometry_msgs::Transform& msg);
CheckedPose checked_pose(const geometry_msgs::Pose& msg);

}  // namespace camstick::drivers
