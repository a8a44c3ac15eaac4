#pragma once
/// The pose T_W_C of a camera (OpenCV optical frame: x right, y down, z forward) at
/// p_W (m) looking at target_W (m) with its image's "down" toward the world's -z, then
/// rolled by roll_rad (rad) about its optical axis. The view direction must not be
/// vertical (the down direction is then undefined).
#include "core/geometry/types.h"

namespace camstick {

Pose look_at(const Eigen::Vector3d& p_W, const Eigen::Vector3d& target_W, double roll_rad = 0.0);

}  // namespace camstick
