#pragma once
/// Covariance conventions of a pose, between ROS and camstick (no ROS types here).
/// ROS (geometry_msgs/PoseWithCovariance, REP 103): the 6x6 covariance of
/// [x y z rx ry rz], the position error in the parent frame and the rotation error as a
/// rotation vector about the parent's fixed axes: p_true = p + dp, R_true = Exp(dtheta) R.
/// camstick (core/geometry/se3.h): a body-frame perturbation xi = [rho; phi] with
/// T_true = T * exp(xi). To first order dp = R rho and dtheta = R phi, so
/// Sigma_ros = J Sigma_camstick J^T with J = diag(R, R) (not the SE(3) adjoint: ROS
/// perturbs position and rotation separately, both expressed in the parent frame).
/// Units: m^2, rad^2 (and m rad off the diagonal blocks).
#include "core/geometry/types.h"

namespace camstick::drivers {

/// Sigma of [x y z rx ry rz] (parent frame, fixed axes) from the body-frame [rho; phi]
/// covariance of pose T (the rotation of T, parent <- child, is what matters).
Matrix6d ros_covariance_from_body(const Pose& T, const Matrix6d& body_covariance);
/// The inverse: the body-frame [rho; phi] covariance from the ROS one.
Matrix6d body_covariance_from_ros(const Pose& T, const Matrix6d& ros_covariance);

}  // namespace camstick::drivers
