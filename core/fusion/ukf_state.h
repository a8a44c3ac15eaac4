#pragma once
/// The state layout shared by paper-ukf and rl-ukf (robot_localization's): position
/// p = T_W_C translation (m) and the rotation as the vector part v of its unit quaternion
/// (real part sqrt(1 - |v|^2) >= 0), with the covariance of [p; v] in world coordinates.
/// These helpers turn that state into a unit quaternion and a camstick CameraEstimate,
/// whose covariance is of the body-frame [rho (m); phi (rad)] (filter.h).
#include <Eigen/Geometry>

#include "core/fusion/filter.h"

namespace camstick::fusion {

/// The unit quaternion with vector part v; a vector longer than 1 (possible after an
/// update) is scaled back onto the unit sphere.
Eigen::Quaterniond quaternion_of_vector_part(const Eigen::Vector3d& v);

/// Puts the vector part back inside the unit ball (scaled when |v| > 1).
void recover_real_part(Eigen::Ref<Eigen::Vector3d> v);

/// The valid estimate at t_s of position p (m), quaternion vector part v and the 6x6
/// covariance of [p; v] (m^2, 1): rho = R^T dp, phi = 2 (w I + hat(v))^-1 dv.
CameraEstimate estimate_from_vector_part_state(double t_s, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                               const Matrix6d& covariance_p_v);

}  // namespace camstick::fusion
