#pragma once
/// SO(3) over Eigen: hat/vee, the exponential and logarithm maps and the left and right
/// Jacobians. Rotation vectors phi are in radians; the angle of a rotation is in [0, pi].
/// Defining identities: hat(a) * b = a x b; exp(hat(phi)) = R; log(exp(phi)) = phi for
/// |phi| < pi; R * exp(phi) * R^T = exp(R * phi).
#include "core/geometry/types.h"

namespace camstick::so3 {

/// Skew-symmetric matrix of w: hat(w) * v = w x v.
Eigen::Matrix3d hat(const Eigen::Vector3d& w);
/// Inverse of hat; reads the off-diagonal entries of a (nearly) skew-symmetric matrix.
Eigen::Vector3d vee(const Eigen::Matrix3d& W);
/// Rotation matrix of the rotation vector phi (rad); exact to machine precision near 0.
Eigen::Matrix3d exp(const Eigen::Vector3d& phi);
/// Rotation vector (rad, norm in [0, pi]) of R; stable near 0 and near pi.
Eigen::Vector3d log(const Eigen::Matrix3d& R);
/// Rotation angle of R in [0, pi] (rad), accurate near 0 and near pi.
double angle(const Eigen::Matrix3d& R);
/// Right Jacobian Jr(phi): exp(phi + d) ~= exp(phi) * exp(Jr(phi) d).
Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& phi);
/// Inverse of the right Jacobian: log(exp(phi) * exp(d)) ~= phi + Jr^-1(phi) d.
Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& phi);
/// Left Jacobian Jl(phi) = Jr(-phi): exp(phi + d) ~= exp(Jl(phi) d) * exp(phi).
Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& phi);
/// Inverse of the left Jacobian.
Eigen::Matrix3d left_jacobian_inverse(const Eigen::Vector3d& phi);
/// Closest rotation matrix (Frobenius norm) to M, via SVD; for re-orthonormalising.
Eigen::Matrix3d project_to_rotation(const Eigen::Matrix3d& M);

}  // namespace camstick::so3
