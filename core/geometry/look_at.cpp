#include "core/geometry/look_at.h"

namespace camstick {

Pose look_at(const Eigen::Vector3d& p_W, const Eigen::Vector3d& target_W, double roll_rad) {
  const Eigen::Vector3d z = (target_W - p_W).normalized();
  // World down, made perpendicular to the view direction.
  const Eigen::Vector3d y = (-Eigen::Vector3d::UnitZ() + z * z.z()).normalized();
  Pose T = Pose::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.linear() = T.linear() * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p_W;
  return T;
}

}  // namespace camstick
