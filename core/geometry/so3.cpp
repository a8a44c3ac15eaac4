#include "core/geometry/so3.h"

#include <Eigen/SVD>
#include <cmath>

namespace camstick::so3 {
namespace {
// Below this angle the series expansions are used; their next terms are O(theta^4)
// and vanish in double precision.
constexpr double kSmallAngle = 1e-5;
}  // namespace

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return W;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& W) {
  return Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) * 0.5;
}

Eigen::Matrix3d exp(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d Phi = hat(phi);
  if (theta < kSmallAngle) {
    return Eigen::Matrix3d::Identity() + Phi + 0.5 * Phi * Phi;
  }
  return Eigen::Matrix3d::Identity() + (std::sin(theta) / theta) * Phi +
         ((1.0 - std::cos(theta)) / (theta * theta)) * Phi * Phi;
}

Eigen::Vector3d log(const Eigen::Matrix3d& R) {
  // The quaternion route is stable at both ends: 2*atan2(|v|, w) keeps full precision
  // near 0 and near pi, where acos of the trace loses half the digits.
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < kSmallAngle) {
    // 2*atan2(s, w)/s -> 2/w (1 - s^2/(3 w^2)) for small s.
    return v * (2.0 / q.w()) * (1.0 - s * s / (3.0 * q.w() * q.w()));
  }
  const double theta = 2.0 * std::atan2(s, q.w());
  return v * (theta / s);
}

double angle(const Eigen::Matrix3d& R) { return log(R).norm(); }

Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d Phi = hat(phi);
  if (theta < kSmallAngle) {
    return Eigen::Matrix3d::Identity() + 0.5 * Phi + Phi * Phi / 6.0;
  }
  const double t2 = theta * theta;
  return Eigen::Matrix3d::Identity() + ((1.0 - std::cos(theta)) / t2) * Phi +
         ((theta - std::sin(theta)) / (t2 * theta)) * Phi * Phi;
}

Eigen::Matrix3d left_jacobian_inverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d Phi = hat(phi);
  if (theta < kSmallAngle) {
    return Eigen::Matrix3d::Identity() - 0.5 * Phi + Phi * Phi / 12.0;
  }
  const double half = 0.5 * theta;
  const double cot_term = (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
  return Eigen::Matrix3d::Identity() - 0.5 * Phi + cot_term * Phi * Phi;
}

Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& phi) { return left_jacobian(-phi); }

Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& phi) {
  return left_jacobian_inverse(-phi);
}

Eigen::Matrix3d project_to_rotation(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

}  // namespace camstick::so3
