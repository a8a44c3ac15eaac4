#pragma once
/// Poses as Ceres parameter blocks, shared by the hand-eye least-squares problems (the
/// joint refinement over samples, joint_refinement.h, and the refinement over a whole
/// recording, recording_refinement.h). A block is [t (3, m); q_xyzw (4)] on
/// ProductManifold<EuclideanManifold<3>, EigenQuaternionManifold>. Ceres' tangent of such
/// a block at T = (R, t) is [dt in the parent frame; delta] with
/// q' = [cos|delta|, sin|delta| delta / |delta|] q, a rotation by 2 delta in the parent
/// frame; the body-frame tangent [rho; phi] of camstick (T' = T exp([rho; phi])) is
/// [R^T dt; 2 R^T delta] to first order (tangent_to_body).
///
/// Included by .cpp files only: it pulls in Ceres.
#include <ceres/ceres.h>

#include <Eigen/Geometry>

#include "core/geometry/se3.h"
#include "core/geometry/types.h"

namespace camstick::handeye {

using PoseManifold = ceres::ProductManifold<ceres::EuclideanManifold<3>, ceres::EigenQuaternionManifold>;

/// A pose as a Ceres parameter block [t (3, m); q_xyzw (4)].
struct PoseBlock {
  double values[7];
  explicit PoseBlock(const Pose& T) {
    Eigen::Map<Eigen::Vector3d>{values} = T.translation();
    Eigen::Map<Eigen::Quaterniond>{values + 3} = Eigen::Quaterniond(T.linear()).normalized();
  }
  Pose pose() const {
    return se3::from_tq(Eigen::Map<const Eigen::Vector3d>(values),
                        Eigen::Quaterniond(Eigen::Map<const Eigen::Quaterniond>(values + 3)));
  }
};

/// [t; 2 vec(q)] of the pose (t, q), q's sign chosen with w >= 0: the body-frame tangent
/// [rho; phi] of a small pose to second order (m, rad). For Jets and doubles.
template <typename T>
Eigen::Matrix<T, 6, 1> small_pose_vector(const Eigen::Matrix<T, 3, 1>& t, const Eigen::Quaternion<T>& q) {
  Eigen::Matrix<T, 6, 1> e;
  e.template head<3>() = t;
  const T sign = q.w() < T(0) ? T(-2) : T(2);
  e.template tail<3>() = sign * q.vec();
  return e;
}

/// The 6x6 map from Ceres' tangent of a PoseBlock at T to the body-frame [rho; phi]:
/// diag(R^T, 2 R^T) (see the file comment).
inline Matrix6d tangent_to_body(const Pose& T) {
  Matrix6d J = Matrix6d::Zero();
  const Eigen::Matrix3d R_T = T.linear().transpose();
  J.topLeftCorner<3, 3>() = R_T;
  J.bottomRightCorner<3, 3>() = 2.0 * R_T;
  return J;
}

/// diag(sigma_t^2 I3, sigma_r^2 I3): per-axis body-frame noise (m, rad).
inline Matrix6d per_axis_covariance(double translation_sigma_m, double rotation_sigma_rad) {
  Vector6d variances;
  variances << Eigen::Vector3d::Constant(translation_sigma_m * translation_sigma_m),
      Eigen::Vector3d::Constant(rotation_sigma_rad * rotation_sigma_rad);
  return variances.asDiagonal();
}

}  // namespace camstick::handeye
