#include <Eigen/Dense>
#include <cmath>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "core/handeye/solvers.h"

namespace camstick::handeye {
namespace {

/// Unit dual quaternion (q, q') of T, q' = 0.5 (0, t) q, with the sign chosen so that
/// w >= 0: A and B of one pair rotate by the same angle, so their scalar parts then
/// agree, which the linear equations below assume.
void dual_quaternion(const Pose& T, Eigen::Quaterniond& q, Eigen::Quaterniond& q_dual) {
  q = Eigen::Quaterniond(T.linear());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d t = T.translation();
  q_dual = Eigen::Quaterniond(0.0, t.x(), t.y(), t.z()) * q;
  q_dual.coeffs() *= 0.5;
}

}  // namespace

Pose solve_daniilidis(const std::vector<MotionPair>& pairs) {
  // q_A q_X = q_X q_B and its dual part give, per pair (a, b vector parts):
  //   [a - b,   [a + b]x, 0,     0       ] [w; v; w'; v'] = 0
  //   [a' - b', [a' + b']x, a - b, [a + b]x]
  const Eigen::Index k = static_cast<Eigen::Index>(pairs.size());
  Eigen::MatrixXd T(6 * k, 8);
  T.setZero();
  for (Eigen::Index p = 0; p < k; ++p) {
    Eigen::Quaterniond qa, qa_dual, qb, qb_dual;
    dual_quaternion(pairs[static_cast<size_t>(p)].A, qa, qa_dual);
    dual_quaternion(pairs[static_cast<size_t>(p)].B, qb, qb_dual);
    const Eigen::Vector3d a = qa.vec(), b = qb.vec(), a_dual = qa_dual.vec(), b_dual = qb_dual.vec();
    T.block<3, 1>(6 * p, 0) = a - b;
    T.block<3, 3>(6 * p, 1) = so3::hat(a + b);
    T.block<3, 1>(6 * p + 3, 0) = a_dual - b_dual;
    T.block<3, 3>(6 * p + 3, 1) = so3::hat(a_dual + b_dual);
    T.block<3, 1>(6 * p + 3, 4) = a - b;
    T.block<3, 3>(6 * p + 3, 5) = so3::hat(a + b);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(T, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 8, 1> v7 = svd.matrixV().col(6), v8 = svd.matrixV().col(7);
  const Eigen::Vector4d u1 = v7.head<4>(), w1 = v7.tail<4>(), u2 = v8.head<4>(), w2 = v8.tail<4>();
  // x = l1 v7 + l2 v8 with |q| = 1 and q . q' = 0; with s = l1 / l2 the second is
  // s^2 u1.w1 + s (u1.w2 + u2.w1) + u2.w2 = 0.
  const double a = u1.dot(w1), b = u1.dot(w2) + u2.dot(w1), c = u2.dot(w2);
  double best_norm = -1.0, best_s = 0.0;
  const auto consider = [&](double s) {
    const double norm = s * s * u1.squaredNorm() + 2.0 * s * u1.dot(u2) + u2.squaredNorm();
    if (norm > best_norm) {
      best_norm = norm;
      best_s = s;
    }
  };
  if (std::abs(a) < 1e-15) {
    consider(std::abs(b) > 1e-15 ? -c / b : 0.0);
  } else {
    const double discriminant = std::max(0.0, b * b - 4.0 * a * c);
    consider((-b + std::sqrt(discriminant)) / (2.0 * a));
    consider((-b - std::sqrt(discriminant)) / (2.0 * a));
  }
  const double l2 = 1.0 / std::sqrt(best_norm);
  const double l1 = best_s * l2;
  const Eigen::Matrix<double, 8, 1> x = l1 * v7 + l2 * v8;
  const Eigen::Quaterniond q(x(0), x(1), x(2), x(3));
  const Eigen::Quaterniond q_dual(x(4), x(5), x(6), x(7));
  const Eigen::Quaterniond t = q_dual * q.conjugate();
  return se3::from_tq(2.0 * t.vec(), q);
}

}  // namespace camstick::handeye
