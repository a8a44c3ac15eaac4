#pragma once
/// ROS 1 messages <-> camstick's core types. The only driver header with ROS types:
/// include it from ROS translation units (C++17) only, never from cli/ or core/.
/// Times: camstick works in seconds (double) since a time origin (an integer number of
/// nanoseconds of ROS time), so that stamps near 1.7e9 s keep nanosecond resolution;
/// stamp <-> seconds conversions go through integer nanoseconds and round trip exactly
/// to the ns. Poses: geometry_msgs position (m) and orientation quaternion; a quaternion
/// that is not of unit norm is NOT normalised: it becomes a matrix that is not a rotation,
/// which the fusion counts as invalid_rotation (nothing is silently repaired).
/// Covariances: see covariance_convention.h (ROS [x y z rx ry rz] in the parent frame vs
/// camstick's body-frame [rho; phi]).
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <sensor_msgs/Imu.h>

#include <cstdint>
#include <optional>
#include <string>

#include "core/geometry/types.h"
#include "core/stream/imu_sample.h"
#include "core/stream/pose_sample.h"

namespace camstick::drivers {

std::int64_t to_ns(const ros::Time& stamp);
ros::Time time_from_ns(std::int64_t ns);
/// Seconds of `stamp` after `origin_ns`.
double seconds_since(const ros::Time& stamp, std::int64_t origin_ns);
/// The ROS time of t_s seconds after origin_ns, rounded to the ns.
ros::Time stamp_at(double t_s, std::int64_t origin_ns);

Pose pose_from_msg(const geometry_msgs::Pose& msg);
Pose pose_from_msg(const geometry_msgs::Transform& msg);
geometry_msgs::Pose pose_to_msg(const Pose& T);
geometry_msgs::Transform transform_to_msg(const Pose& T);

/// A controller sample (device 1 or 2) from each message kind; the time is relative to
/// origin_ns. A PoseWithCovarianceStamped whose covariance is all zeros carries none
/// (ROS's "unknown"); otherwise it is converted to the body frame.
PoseSample sample_from_msg(const geometry_msgs::PoseStamped& msg, int device, std::int64_t origin_ns);
PoseSample sample_from_msg(const geometry_msgs::PoseWithCovarianceStamped& msg, int device, std::int64_t origin_ns);
PoseSample sample_from_msg(const geometry_msgs::TransformStamped& msg, int device, std::int64_t origin_ns);
/// An IMU sample of `device` (its IMU frame is the controller's H) from sensor_msgs/Imu:
/// angular_velocity (rad/s) and linear_acceleration (m/s^2, specific force as ROS's REP
/// 145 has it: +9.81 up at rest) are camstick's gyro and accelerometer; the orientation
/// field is not used.
ImuSample imu_from_msg(const sensor_msgs::Imu& msg, int device, std::int64_t origin_ns);
/// The sample as sensor_msgs/Imu in `frame_id`: orientation unknown (covariance[0] = -1,
/// REP 145), rate and specific force covariances unknown (zeros).
sensor_msgs::Imu imu_msg(const ImuSample& sample, std::int64_t origin_ns, const std::string& frame_id);

/// A pose T_parent_child at t_s as each message kind; `covariance` is body-frame [rho; phi]
/// (written in ROS's convention; all zeros when absent).
geometry_msgs::PoseStamped pose_stamped_msg(const Pose& T, double t_s, std::int64_t origin_ns,
                                            const std::string& frame_id);
geometry_msgs::PoseWithCovarianceStamped pose_with_covariance_msg(const Pose& T,
                                                                  const std::optional<Matrix6d>& covariance,
                                                                  double t_s, std::int64_t origin_ns,
                                                                  const std::string& frame_id);
geometry_msgs::TransformStamped transform_stamped_msg(const Pose& T, double t_s, std::int64_t origin_ns,
                                                      const std::string& parent_frame, const std::string& child_frame);

}  // namespace camstick::drivers
