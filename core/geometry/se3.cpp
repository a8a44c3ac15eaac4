#include "core/geometry/se3.h"

#include "core/geometry/so3.h"

namespace camstick::se3 {

Eigen::Matrix4d hat(const Vector6d& xi) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
  X.topLeftCorner<3, 3>() = so3::hat(xi.tail<3>());
  X.topRightCorner<3, 1>() = xi.head<3>();
  return X;
}

Vector6d vee(const Eigen::Matrix4d& X) {
  Vector6d xi;
  xi.head<3>() = X.topRightCorner<3, 1>();
  xi.tail<3>() = so3::vee(X.topLeftCorner<3, 3>());
  return xi;
}

Pose exp(const Vector6d& xi) {
  const Eigen::Vector3d phi = xi.tail<3>();
  Pose T = Pose::Identity();
  T.linear() = so3::exp(phi);
  T.translation() = so3::left_jacobian(phi) * xi.head<3>();
  return T;
}

Vector6d log(const Pose& T) {
  Vector6d xi;
  const Eigen::Vector3d phi = so3::log(T.linear());
  xi.tail<3>() = phi;
  xi.head<3>() = so3::left_jacobian_inverse(phi) * T.translation();
  return xi;
}

Matrix6d adjoint(const Pose& T) {
  Matrix6d A = Matrix6d::Zero();
  const Eigen::Matrix3d R = T.linear();
  A.topLeftCorner<3, 3>() = R;
  A.topRightCorner<3, 3>() = so3::hat(T.translation()) * R;
  A.bottomRightCorner<3, 3>() = R;
  return A;
}

Pose from_rt(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

Pose from_tq(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  return from_rt(q.normalized().toRotationMatrix(), t);
}

bool is_valid(const Pose& T, double tol) {
  const Eigen::Matrix3d R = T.linear();
  if (!T.matrix().allFinite()) return false;
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < tol &&
         std::abs(R.determinant() - 1.0) < tol;
}

}  // namespace camstick::se3
