#pragma once
/// SE(3) over Eigen::Isometry3d with tangent order xi = [rho (m); phi (rad)].
/// exp(xi) = [exp(phi), Jl(phi) rho; 0, 1]; log is its inverse for |phi| < pi.
/// Adjoint: T * exp(xi) * T^-1 = exp(adjoint(T) * xi), and
/// hat(adjoint(T) * xi) = T * hat(xi) * T^-1.
/// Body-frame perturbation (camstick's noise convention): T_noisy = T * exp(xi).
#include "core/geometry/types.h"

namespace camstick::se3 {

/// 4x4 matrix of the twist xi = [rho; phi].
Eigen::Matrix4d hat(const Vector6d& xi);
/// Inverse of hat.
Vector6d vee(const Eigen::Matrix4d& Xi);
/// Pose of the twist xi = [rho (m); phi (rad)].
Pose exp(const Vector6d& xi);
/// Twist [rho; phi] of T, with |phi| in [0, pi].
Vector6d log(const Pose& T);
/// 6x6 adjoint of T = (R, t) in [rho; phi] order: [[R, hat(t) R], [0, R]].
Matrix6d adjoint(const Pose& T);
/// Pose from a translation (m) and a rotation matrix; the rotation is not re-projected.
Pose from_rt(const Eigen::Matrix3d& R, const Eigen::Vector3d& t);
/// Pose from a translation (m) and a quaternion (normalised here).
Pose from_tq(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);
/// True when the rotation block of T is orthonormal with det +1 to within tol.
bool is_valid(const Pose& T, double tol = 1e-9);

}  // namespace camstick::se3
