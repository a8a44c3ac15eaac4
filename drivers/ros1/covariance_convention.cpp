#include "drivers/ros1/covariance_convention.h"

namespace camstick::drivers {
namespace {

Matrix6d rotation_jacobian(const Pose& T) {
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = T.linear();
  J.bottomRightCorner<3, 3>() = T.linear();
  return J;
}

}  // namespace

Matrix6d ros_covariance_from_body(const Pose& T, const Matrix6d& body_covariance) {
  const Matrix6d J = rotation_jacobian(T);
  return J * body_covariance * J.transpose();
}

Matrix6d body_covariance_from_ros(const Pose& T, const Matrix6d& ros_covariance) {
  const Matrix6d J = rotation_jacobian(T);  // orthogonal: its inverse is its transpose
  return J.transpose() * ros_covariance * J;
}

}  // namespace camstick::drivers
