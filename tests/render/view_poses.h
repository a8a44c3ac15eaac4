#pragma once
// Camera poses for the render and vision tests: views of the target's corner from inside
// its open octant, the way the hand-eye motion sees it.
#include <cmath>
#include <random>

#include "core/geometry/types.h"
#include "core/vision/target_model.h"

namespace camstick::test {

/// T_W_C of a camera at eye_W looking at target_W, image "down" as close to -z_W as the
/// view allows, then rolled by roll_rad about the optical axis.
inline Pose look_at(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W, double roll_rad = 0.0) {
  const Eigen::Vector3d z = (target_W - eye_W).normalized();
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ() + z * z.z();
  if (down.norm() < 1e-6) down = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = down.normalized();
  const Eigen::Vector3d x = y.cross(z);
  Pose T_W_C = Pose::Identity();
  T_W_C.linear().col(0) = x;
  T_W_C.linear().col(1) = y;
  T_W_C.linear().col(2) = z;
  T_W_C.linear() = T_W_C.linear() * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_W_C.translation() = eye_W;
  return T_W_C;
}

/// A camera at `distance_m` from the target's centre point (0.06, 0.06, 0.06) in B,
/// along the direction of azimuth/elevation (rad) in B (azimuth 45 deg, elevation 35 deg
/// is the corner's diagonal), looking at a point `aim_offset_B` beside the centre.
inline Pose view_of_target(const Pose& T_W_B, double distance_m, double azimuth_rad, double elevation_rad,
                           double roll_rad, const Eigen::Vector3d& aim_offset_B = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d center_B(0.06, 0.06, 0.06);
  const Eigen::Vector3d dir_B(std::cos(elevation_rad) * std::cos(azimuth_rad),
                              std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad));
  return look_at(T_W_B * (center_B + distance_m * dir_B), T_W_B * (center_B + aim_offset_B), roll_rad);
}

}  // namespace camstick::test
