#include "drivers/ros1/conversions.h"

#include <cmath>

#include "drivers/ros1/covariance_convention.h"

namespace camstick::drivers {
namespace {

constexpr std::int64_t kNsPerS = 1000000000;

Pose pose_from(double x, double y, double z, double qx, double qy, double qz, double qw) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  // Eigen's conversion of a non-unit quaternion is not a rotation; the fusion refuses it.
  T.linear() = Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix();
  return T;
}

}  // namespace

std::int64_t to_ns(const ros::Time& stamp) { return static_cast<std::int64_t>(stamp.sec) * kNsPerS + stamp.nsec; }

ros::Time time_from_ns(std::int64_t ns) {
  ros::Time t;
  t.sec = static_cast<std::uint32_t>(ns / kNsPerS);
  t.nsec = static_cast<std::uint32_t>(ns % kNsPerS);
  return t;
}

double seconds_since(const ros::Time& stamp, std::int64_t origin_ns) {
  return static_cast<double>(to_ns(stamp) - origin_ns) * 1e-9;
}

ros::Time stamp_at(double t_s, std::int64_t origin_ns) { return time_from_ns(origin_ns + std::llround(t_s * 1e9)); }

Pose pose_from_msg(const geometry_msgs::Pose& m) {
  return pose_from(m.position.x, m.position.y, m.position.z, m.orientation.x, m.orientation.y, m.orientation.z,
                   m.orientation.w);
}

Pose pose_from_msg(const geometry_msgs::Transform& m) {
  return pose_from(m.translation.x, m.translation.y, m.translation.z, m.rotation.x, m.rotation.y, m.rotation.z,
                   m.rotation.w);
}

geometry_msgs::Pose pose_to_msg(const Pose& T) {
  geometry_msgs::Pose m;
  const Eigen::Quaterniond q(T.linear());
  m.position.x = T.translation().x();
  m.position.y = T.translation().y();
  m.position.z = T.translation().z();
  m.orientation.x = q.x();
  m.orientation.y = q.y();
  m.orientation.z = q.z();
  m.orientation.w = q.w();
  return m;
}

geometry_msgs::Transform transform_to_msg(const Pose& T) {
  const geometry_msgs::Pose p = pose_to_msg(T);
  geometry_msgs::Transform m;
  m.translation.x = p.position.x;
  m.translation.y = p.position.y;
  m.translation.z = p.position.z;
  m.rotation = p.orientation;
  return m;
}

PoseSample sample_from_msg(const geometry_msgs::PoseStamped& msg, int device, std::int64_t origin_ns) {
  return {seconds_since(msg.header.stamp, origin_ns), device, pose_from_msg(msg.pose), std::nullopt, true};
}

ImuSample imu_from_msg(const sensor_msgs::Imu& msg, int device, std::int64_t origin_ns) {
  return {seconds_since(msg.header.stamp, origin_ns), device,
          {msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z},
          {msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z}};
}

sensor_msgs::Imu imu_msg(const ImuSample& sample, std::int64_t origin_ns, const std::string& frame_id) {
  sensor_msgs::Imu msg;
  msg.header.stamp = stamp_at(sample.t_s, origin_ns);
  msg.header.frame_id = frame_id;
  msg.orientation_covariance[0] = -1.0;
  msg.angular_velocity.x = sample.gyro_rad_s.x();
  msg.angular_velocity.y = sample.gyro_rad_s.y();
  msg.angular_velocity.z = sample.gyro_rad_s.z();
  msg.linear_acceleration.x = sample.accel_m_s2.x();
  msg.linear_acceleration.y = sample.accel_m_s2.y();
  msg.linear_acceleration.z = sample.accel_m_s2.z();
  return msg;
}

PoseSample sample_from_msg(const geometry_msgs::PoseWithCovarianceStamped& msg, int device, std::int64_t origin_ns) {
  PoseSample s{seconds_since(msg.header.stamp, origin_ns), device, pose_from_msg(msg.pose.pose), std::nullopt, true};
  Matrix6d ros_covariance;
  bool any = false;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      ros_covariance(r, c) = msg.pose.covariance[6 * r + c];
      any = any || ros_covariance(r, c) != 0.0;
    }
  }
  if (any) s.covariance = body_covariance_from_ros(s.T_W_H, ros_covariance);
  return s;
}

PoseSample sample_from_msg(const geometry_msgs::TransformStamped& msg, int device, std::int64_t origin_ns) {
  return {seconds_since(msg.header.stamp, origin_ns), device, pose_from_msg(msg.transform), std::nullopt, true};
}

geometry_msgs::PoseStamped pose_stamped_msg(const Pose& T, double t_s, std::int64_t origin_ns,
                                            const std::string& frame_id) {
  geometry_msgs::PoseStamped m;
  m.header.stamp = stamp_at(t_s, origin_ns);
  m.header.frame_id = frame_id;
  m.pose = pose_to_msg(T);
  return m;
}

geometry_msgs::PoseWithCovarianceStamped pose_with_covariance_msg(const Pose& T,
                                                                  const std::optional<Matrix6d>& covariance,
                                                                  double t_s, std::int64_t origin_ns,
                                                                  const std::string& frame_id) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = stamp_at(t_s, origin_ns);
  m.header.frame_id = frame_id;
  m.pose.pose = pose_to_msg(T);
  if (covariance) {
    const Matrix6d ros_covariance = ros_covariance_from_body(T, *covariance);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) m.pose.covariance[6 * r + c] = ros_covariance(r, c);
    }
  }
  return m;
}

geometry_msgs::TransformStamped transform_stamped_msg(const Pose& T, double t_s, std::int64_t origin_ns,
                                                      const std::string& parent_frame, const std::string& child_frame) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = stamp_at(t_s, origin_ns);
  m.header.frame_id = parent_frame;
  m.child_frame_id = child_frame;
  m.transform = transform_to_msg(T);
  return m;
}

}  // namespace camstick::drivers
