#include "core/geometry/so3.h"

#include <Eigen/SVD>
#include <cmath>

namespace camstick::so3 {
namespace {
// Below this angle (rad) the coefficients of exp, log and the Jacobians are their Taylor
// series in t = theta^2, to the t^3 term: the first term left out is below 3e-22 of the
// coefficient (t^4 / 9! for sin(theta) / theta), far under double precision, while the
// closed forms lose digits there to cancellation (1 - cos(theta) at 1e-3 rad keeps 10 of
// 16) and cost a sin, a cos or an atan2. Rotations between samples and errors of poses
// are mostly below it.
constexpr double kSeriesAngle = 1e-2;

/// sin(theta) / theta.
double sin_over(double theta) {
  if (theta < kSeriesAngle) {
    const double t = theta * theta;
    return 1.0 - t / 6.0 * (1.0 - t / 20.0 * (1.0 - t / 42.0));
  }
  return std::sin(theta) / theta;
}

/// (1 - cos(theta)) / theta^2.
double one_minus_cos_over(double theta) {
  if (theta < kSeriesAngle) {
    const double t = theta * theta;
    return 0.5 * (1.0 - t / 12.0 * (1.0 - t / 30.0 * (1.0 - t / 56.0)));
  }
  return (1.0 - std::cos(theta)) / (theta * theta);
}

/// (theta - sin(theta)) / theta^3.
double theta_minus_sin_over(double theta) {
  if (theta < kSeriesAngle) {
    const double t = theta * theta;
    return (1.0 - t / 20.0 * (1.0 - t / 42.0 * (1.0 - t / 72.0))) / 6.0;
  }
  return (theta - std::sin(theta)) / (theta * theta * theta);
}

/// (1 - (theta / 2) cot(theta / 2)) / theta^2.
double inverse_jacobian_coefficient(double theta) {
  if (theta < kSeriesAngle) {
    const double t = theta * theta;
    return 1.0 / 12.0 + t * (1.0 / 720.0 + t * (1.0 / 30240.0 + t / 1209600.0));
  }
  const double half = 0.5 * theta;
  return (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
}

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
  return Eigen::Matrix3d::Identity() + sin_over(theta) * Phi + one_minus_cos_over(theta) * Phi * Phi;
}

Eigen::Vector3d log(const Eigen::Matrix3d& R) {
  // Near the identity (errors, and the increments between samples): the antisymmetric
  // part of R is sin(theta) a, and theta / sin(theta) = asin(x) / x is its series in
  // x = sin(theta) < 1e-2 (next term 63/2816 x^10 < 3e-22); cos(theta) > 0 tells theta
  // from pi - theta.
  const Eigen::Vector3d s(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(theta) a
  const double x2 = 0.25 * s.squaredNorm();
  if (x2 < kSeriesAngle * kSeriesAngle && R.trace() > 1.0) {
    const double asin_over =
        1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0 + x2 * (35.0 / 1152.0))));
    return (0.5 * asin_over) * s;
  }
  // Elsewhere the quaternion route is stable at both ends: 2*atan2(|v|, w) keeps full
  // precision near pi, where acos of the trace loses half the digits.
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const Eigen::Vector3d v = q.vec();
  const double sin_half = v.norm();
  if (sin_half == 0.0) return Eigen::Vector3d::Zero();  // no rotation (a scaled identity, not a rotation, as input)
  return v * (2.0 * std::atan2(sin_half, q.w()) / sin_half);
}

double angle(const Eigen::Matrix3d& R) { return log(R).norm(); }

Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d Phi = hat(phi);
  return Eigen::Matrix3d::Identity() + one_minus_cos_over(theta) * Phi + theta_minus_sin_over(theta) * Phi * Phi;
}

Eigen::Matrix3d left_jacobian_inverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d Phi = hat(phi);
  return Eigen::Matrix3d::Identity() - 0.5 * Phi + inverse_jacobian_coefficient(theta) * Phi * Phi;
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
