#include "drivers/ros1/decoded_values.h"

#include <cmath>

#include "core/geometry/se3.h"
#include "core/io/tum.h"

namespace camstick::drivers {
namespace {

CheckedPose checked(double x, double y, double z, double qx, double qy, double qz, double qw) {
  CheckedPose out;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    out.problem = "non-finite translation";
    return out;
  }
  const Eigen::Quaterniond q(qw, qx, qy, qz);
  if (!q.coeffs().allFinite()) {
    out.problem = "non-finite quaternion";
    return out;
  }
  if (!(std::abs(q.norm() - 1.0) <= kTumQuaternionNormTolerance)) {
    out.problem = "quaternion norm not 1 (beyond 1e-3)";
    return out;
  }
  out.T = se3::from_tq(Eigen::Vector3d(x, y, z), q.normalized());
  return out;
}

}  // namespace

std::string stamp_problem(const ros::Time& stamp, bool zero_allowed) {
  if (stamp.nsec >= 1000000000u) return "invalid stamp (nsec >= 1e9)";
  if (!zero_allowed && stamp.sec == 0 && stamp.nsec == 0) return "zero stamp";
  return "";
}

CheckedPose checked_pose(const geometry_msgs::Transform& m) {
  return checked(m.translation.x, m.translation.y, m.translation.z, m.rotation.x, m.rotation.y, m.rotation.z,
                 m.rotation.w);
}

CheckedPose checked_pose(const geometry_msgs::Pose& m) {
  return checked(m.position.x, m.position.y, m.position.z, m.orientation.x, m.orientation.y, m.orientation.z,
                 m.orientation.w);
}

}  // namespace camstick::drivers
