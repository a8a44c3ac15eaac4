#pragma once
/// Fixed-size Eigen types used throughout camstick. A pose is an Eigen::Isometry3d
/// `T_A_B` (pose of frame B in frame A, p_A = T_A_B * p_B; metres). Tangent vectors of
/// SE(3) are ordered [rho (translation, m); phi (rotation, rad)].
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace camstick {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Pose = Eigen::Isometry3d;

}  // namespace camstick
