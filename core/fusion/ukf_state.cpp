#include "core/fusion/ukf_state.h"

#include <cmath>

#include "core/geometry/so3.h"

namespace camstick::fusion {

Eigen::Quaterniond quaternion_of_vector_part(const Eigen::Vector3d& v) {
  const double n2 = v.squaredNorm();
  if (n2 >= 1.0) {
    const Eigen::Vector3d u = v / std::sqrt(n2);
    return Eigen::Quaterniond(0.0, u.x(), u.y(), u.z());
  }
  return Eigen::Quaterniond(std::sqrt(1.0 - n2), v.x(), v.y(), v.z());
}

void recover_real_part(Eigen::Ref<Eigen::Vector3d> v) {
  const double n2 = v.squaredNorm();
  if (n2 > 1.0) v /= std::sqrt(n2);
}

CameraEstimate estimate_from_vector_part_state(double t_s, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                               const Matrix6d& covariance_p_v) {
  const Eigen::Quaterniond q = quaternion_of_vector_part(v);
  CameraEstimate e;
  e.t_s = t_s;
  e.T_W_C.linear() = q.toRotationMatrix();
  e.T_W_C.translation() = p;
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = e.T_W_C.linear().transpose();
  J.bottomRightCorner<3, 3>() = 2.0 * (q.w() * Eigen::Matrix3d::Identity() + so3::hat(q.vec())).inverse();
  e.covariance = J * covariance_p_v * J.transpose();
  e.valid = true;
  e.status = CameraEstimate::Status::kValid;
  return e;
}

}  // namespace camstick::fusion
