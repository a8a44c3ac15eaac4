#include "core/fusion/paper_ukf.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::fusion {
namespace {

using Vector15 = PaperUkf::Vector15;
using Matrix15 = PaperUkf::Matrix15;

Matrix15 random_covariance(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> n(0.0, 1.0);
  Matrix15 A;
  for (int i = 0; i < 15; ++i) {
    for (int j = 0; j < 15; ++j) A(i, j) = n(rng);
  }
  return scale * (A * A.transpose() + Matrix15::Identity());
}

// Wan and van der Merwe's weights: the mean weights sum to 1, the covariance weights to
// 1 + (1 - alpha^2 + beta); the sigma points reproduce the mean and covariance exactly.
TEST(PaperUkf, SigmaPointsCarryTheMeanAndCovariance) {
  FusionOptions o;
  const PaperUkf ukf(o);
  EXPECT_NEAR(ukf.mean_weights().sum(), 1.0, 1e-9);
  EXPECT_NEAR(ukf.covariance_weights().sum(), 2.0 - o.paper_ukf.alpha * o.paper_ukf.alpha + o.paper_ukf.beta, 1e-9);
  std::mt19937_64 rng(2);
  Vector15 x;
  for (int i = 0; i < 15; ++i) x[i] = 0.1 * i - 0.5;
  const Matrix15 P = random_covariance(rng, 1e-4);
  const PaperUkf::SigmaPoints X = ukf.sigma_points(x, P);
  const Vector15 mean = X * ukf.mean_weights();
  const PaperUkf::SigmaPoints D = X.colwise() - mean;
  const Matrix15 cov = D * ukf.covariance_weights().asDiagonal() * D.transpose();
  // The centre weight is -1e6 for alpha = 1e-3: cancellation costs about 6 digits.
  EXPECT_LT((mean - x).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((cov - P).cwiseAbs().maxCoeff(), 1e-8 * P.cwiseAbs().maxCoeff());
}

// Newton's laws as the paper states them: p += v dt + a dt^2/2, v += a dt, q = exp(av dt) q
// with av in W; the quaternion's real part is recovered (>= 0).
TEST(PaperUkf, MotionModelIsConstantAccelerationAndWorldAngularVelocity) {
  Vector15 x = Vector15::Zero();
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  x.segment<3>(0) << 1.0, 2.0, 3.0;
  x.segment<3>(3) = q.vec();
  x.segment<3>(6) << 0.1, -0.2, 0.05;
  x.segment<3>(9) << 0.3, 0.1, -0.2;
  x.segment<3>(12) << 0.01, 0.02, -0.03;
  const double dt = 0.5;
  const Vector15 y = PaperUkf::motion(x, dt);
  EXPECT_LT((y.segment<3>(0) - (x.segment<3>(0) + dt * x.segment<3>(6) + 0.5 * dt * dt * x.segment<3>(12))).norm(),
            1e-15);
  EXPECT_LT((y.segment<3>(6) - (x.segment<3>(6) + dt * x.segment<3>(12))).norm(), 1e-15);
  const Eigen::Matrix3d R = so3::exp(dt * x.segment<3>(9)) * q.toRotationMatrix();
  Eigen::Quaterniond expected(R);
  if (expected.w() < 0) expected.coeffs() *= -1.0;
  EXPECT_LT((y.segment<3>(3) - expected.vec()).norm(), 1e-14);
  EXPECT_EQ(y.segment<6>(9), x.segment<6>(9));
}

// The measurement vector [p; q_xyz] with q_w >= 0 and its Jacobian with respect to a
// body-frame perturbation, against central differences (h = 1e-6: error ~1e-10).
TEST(PaperUkf, MeasurementVectorJacobianMatchesFiniteDifferences) {
  // A rotation whose quaternion Eigen may return with w < 0 (2.5 rad about an axis).
  const Pose T = se3::from_rt(so3::exp(Eigen::Vector3d(1.5, -1.2, 1.4)), Eigen::Vector3d(0.2, -0.4, 1.1));
  Matrix6d J;
  const Vector6d z = PaperUkf::measurement_vector(T, &J);
  const double w = std::sqrt(1.0 - z.tail<3>().squaredNorm());
  EXPECT_GE(w, 0.0);
  Eigen::Quaterniond q(T.linear());
  EXPECT_LT((z.tail<3>() - Eigen::Vector3d(q.w() < 0 ? Eigen::Vector3d(-q.vec()) : Eigen::Vector3d(q.vec()))).norm(),
            1e-15);
  constexpr double h = 1e-6;
  for (int j = 0; j < 6; ++j) {
    Vector6d d = Vector6d::Zero();
    d[j] = h;
    const Vector6d column =
        (PaperUkf::measurement_vector(T * se3::exp(d)) - PaperUkf::measurement_vector(T * se3::exp(-d))) / (2 * h);
    EXPECT_LT((column - J.col(j)).cwiseAbs().maxCoeff(), 1e-8) << j;
  }
}

// The update of the linear measurement [p; q_xyz] in closed form equals the unscented
// update through sigma points (mean of h(X), covariance and cross-covariance with the
// Wan-van der Merwe weights). The sigma-point mean cancels weights of -1e6 and +3e4 at
// alpha = 1e-3: its rounding error is about |w_0| eps |z|, which the gain carries into
// the state; the tolerance is ten times that.
TEST(PaperUkf, ClosedFormUpdateEqualsTheSigmaPointUpdate) {
  FusionOptions o;
  PaperUkf ukf(o);
  const Pose T0 = se3::from_rt(so3::exp(Eigen::Vector3d(0.3, 0.2, -0.1)), Eigen::Vector3d(1.0, 0.5, 1.2));
  Matrix6d C = Matrix6d::Identity() * 1e-6;
  C(0, 4) = C(4, 0) = 3e-7;
  ukf.update({0.0, 1, T0, C});
  ukf.predict(0.1);
  const Vector15 x = ukf.state();
  const Matrix15 P = ukf.covariance();
  const Pose T1 = T0 * se3::exp((Vector6d() << 1e-3, -2e-3, 1e-3, 2e-3, 1e-3, -1e-3).finished());
  Matrix6d J;
  const Vector6d z = PaperUkf::measurement_vector(T1, &J);
  const Matrix6d Rz = J * C * J.transpose();
  // The unscented update, written out.
  const PaperUkf::SigmaPoints X = ukf.sigma_points(x, P);
  const auto& wm = ukf.mean_weights();
  const auto& wc = ukf.covariance_weights();
  const Eigen::Matrix<double, 6, 31> Z = X.topRows<6>();
  const Vector6d z_mean = Z * wm;
  const Eigen::Matrix<double, 6, 31> DZ = Z.colwise() - z_mean;
  const PaperUkf::SigmaPoints DX = X.colwise() - x;
  const Matrix6d S = DZ * wc.asDiagonal() * DZ.transpose() + Rz;
  const Eigen::Matrix<double, 15, 6> Pxz = DX * wc.asDiagonal() * DZ.transpose();
  const Eigen::Matrix<double, 15, 6> K = Pxz * S.inverse();
  const Vector15 x_ut = x + K * (z - z_mean);
  const Matrix15 P_ut = P - K * S * K.transpose();
  ukf.update({0.1, 2, T1, C});
  const double rounding = std::abs(wm[0]) * std::numeric_limits<double>::epsilon() * z.norm();
  EXPECT_LT((ukf.state() - x_ut).cwiseAbs().maxCoeff(), 10.0 * K.cwiseAbs().maxCoeff() * rounding);
  EXPECT_LT((ukf.covariance() - P_ut).cwiseAbs().maxCoeff(), 1e-7 * P.cwiseAbs().maxCoeff());
}

// The covariance of the estimate, mapped back to body-frame [rho; phi], is that of the
// measurement right after initialisation (the map and its inverse are consistent).
TEST(PaperUkf, EstimateCovarianceRoundTripsTheMeasurementCovariance) {
  FusionOptions o;
  PaperUkf ukf(o);
  const Pose T = se3::from_rt(so3::exp(Eigen::Vector3d(-1.0, 0.5, 0.8)), Eigen::Vector3d(0.3, 0.3, 0.3));
  Matrix6d C = Matrix6d::Zero();
  C.diagonal() << 1e-6, 2e-6, 3e-6, 4e-6, 5e-6, 6e-6;
  C(1, 3) = C(3, 1) = 1e-6;
  ukf.update({0.0, 1, T, C});
  const CameraEstimate e = ukf.estimate(0.0);
  EXPECT_LT((e.T_W_C.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((e.covariance - C).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace camstick::fusion
