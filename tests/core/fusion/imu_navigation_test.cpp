// ImuNavigation forms its covariance products block by block (propagation, the
// measurement's innovation and the Joseph update): each equals the dense product with the
// full 15 x 15 transition and the full 6 x 15 measurement Jacobian, built here from their
// definitions, to rounding. Errors are compared entry by entry on the scale of that entry,
// sqrt(P_ii P_jj), so that the small bias blocks are held to the same relative precision
// as the large velocity block. The same for ImuNavigationGm, whose transition also
// scales the two measurement-error states by a = exp(-dt / tau) and whose measurement
// Jacobian has I at its source's error columns.
#include "core/fusion/imu_navigation.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::fusion {
namespace {

using Matrix15 = ImuNavigation::MatrixN;
constexpr int kP = ImuNavigation::kP, kV = ImuNavigation::kV, kTheta = ImuNavigation::kTheta,
              kBg = ImuNavigation::kBg, kBa = ImuNavigation::kBa;

Eigen::Vector3d random_vector(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  return {n(rng), n(rng), n(rng)};
}

/// A random pose error of 1e-3 (m, rad) per axis.
Vector6d small_error(std::mt19937_64& rng) {
  Vector6d xi;
  xi << random_vector(rng, 1e-3), random_vector(rng, 1e-3);
  return xi;
}

/// `nav` some steps in, so that P is dense: from a random pose, 40 IMU samples and a
/// measurement of X = I T_I_X every fourth, of covariance `c` (with error states, of
/// the two sources in turn; the start correlated with source 0's error).
template <class Nav>
Nav warmed_up(std::mt19937_64& rng, Nav nav, const Pose& T_I_X, const Matrix6d& c) {
  const Pose T_W_I = se3::from_rt(so3::exp(random_vector(rng, 1.0)), random_vector(rng, 1.0));
  Matrix6d c_start = Matrix6d::Identity() * 1e-6;
  c_start.bottomRightCorner<3, 3>() *= 0.1;
  nav.initialize(0.0, T_W_I, c_start);
  constexpr bool kWithErrors = Nav::kN > 15;
  if constexpr (kWithErrors) nav.correlate_start_with_error(0, T_I_X);
  for (int k = 1; k <= 40; ++k) {
    ImuSample s;
    s.t_s = 0.001 * k;
    s.gyro_rad_s = random_vector(rng, 0.5);
    s.accel_m_s2 = Eigen::Vector3d(0.0, 0.0, 9.81) + random_vector(rng, 1.0);
    nav.set_imu(s);
    nav.propagate(s.t_s);
    if (k % 4 == 0) {
      const Pose noisy = nav.T_W_I() * T_I_X * se3::exp(small_error(rng));
      nav.update(noisy, c, T_I_X, kWithErrors ? (k / 4) % 2 : Nav::kNoError);
    }
  }
  return nav;
}

ImuNavigation warmed_up(std::mt19937_64& rng, const ImuNoise& noise) {
  const Pose T_I_X = se3::from_rt(so3::exp(random_vector(rng, 0.5)), Eigen::Vector3d(0.05, -0.4, 0.9));
  Matrix6d c = Matrix6d::Identity() * 1e-6;
  c.bottomRightCorner<3, 3>() *= 0.1;
  return warmed_up(rng, ImuNavigation(noise), T_I_X, c);
}

/// A random IMU sample (gravity's reaction plus 1 m/s^2, 0.5 rad/s per axis) at t_s.
ImuSample random_imu_sample(std::mt19937_64& rng, double t_s) {
  ImuSample s;
  s.t_s = t_s;
  s.gyro_rad_s = random_vector(rng, 0.5);
  s.accel_m_s2 = Eigen::Vector3d(0.0, 0.0, 9.81) + random_vector(rng, 1.0);
  return s;
}

/// The motion states' error transition over dt with sample s from `before` (the model of
/// imu_navigation.cpp: dp' = dv, dv' = -R hat(f) dtheta - R db_a,
/// dtheta' = -hat(omega) dtheta - db_g), dense.
template <class State>
Matrix15 dense_transition(const State& before, const ImuSample& s, double dt) {
  const Eigen::Matrix3d R = before.R_W_I;
  const Eigen::Vector3d omega = s.gyro_rad_s - before.b_g, f = s.accel_m_s2 - before.b_a;
  Matrix15 F = Matrix15::Identity();
  F.block<3, 3>(kP, kV) = Eigen::Matrix3d::Identity() * dt;
  F.block<3, 3>(kP, kTheta) = -0.5 * R * so3::hat(f) * dt * dt;
  F.block<3, 3>(kV, kTheta) = -R * so3::hat(f) * dt;
  F.block<3, 3>(kV, kBa) = -R * dt;
  F.block<3, 3>(kTheta, kTheta) = so3::exp(-omega * dt);
  F.block<3, 3>(kTheta, kBg) = -Eigen::Matrix3d::Identity() * dt;
  return F;
}

/// The motion states' process noise over dt, dense.
Matrix15 dense_noise(const ImuNoise& noise, double dt) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const double sa2 = noise.accel_noise_density * noise.accel_noise_density;
  const double sg2 = noise.gyro_noise_density * noise.gyro_noise_density;
  Matrix15 Q = Matrix15::Zero();
  Q.block<3, 3>(kP, kP) = sa2 * dt * dt * dt / 3.0 * I;
  Q.block<3, 3>(kP, kV) = Q.block<3, 3>(kV, kP) = sa2 * dt * dt / 2.0 * I;
  Q.block<3, 3>(kV, kV) = sa2 * dt * I;
  Q.block<3, 3>(kTheta, kTheta) = sg2 * dt * I;
  Q.block<3, 3>(kBg, kBg) = noise.gyro_bias_walk * noise.gyro_bias_walk * dt * I;
  Q.block<3, 3>(kBa, kBa) = noise.accel_bias_walk * noise.accel_bias_walk * dt * I;
  return Q;
}

/// The measurement Jacobian of X = I T_I_X in full: body-frame error of I is
/// [R^T dp; dtheta], that of X is Ad(T_I_X^-1) of it.
Eigen::Matrix<double, 6, 15> dense_jacobian(const ImuNavigation& nav, const Pose& T_I_X) {
  Eigen::Matrix<double, 6, 15> S = Eigen::Matrix<double, 6, 15>::Zero();
  S.block<3, 3>(0, kP) = nav.state().R_W_I.transpose();
  S.block<3, 3>(3, kTheta) = Eigen::Matrix3d::Identity();
  return se3::adjoint(T_I_X.inverse()) * S;
}

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// max_ij |A_ij - B_ij| / sqrt(P_ii P_jj): the difference on each entry's own scale.
template <class M>
double scaled_difference(const M& A, const M& B) {
  double worst = 0.0;
  for (int i = 0; i < A.rows(); ++i) {
    for (int j = 0; j < A.cols(); ++j) {
      worst = std::max(worst, std::abs(A(i, j) - B(i, j)) / std::sqrt(B(i, i) * B(j, j)));
    }
  }
  return worst;
}

/// Each entry of a product of 15 x 15 factors whose entries are at most about 1 sums 15
/// terms per factor: its rounding is within 15 ulps of the scale per factor, 2 factors.
constexpr double kProductTolerance = 2 * 15 * kEps;

TEST(ImuNavigation, PropagationEqualsTheDenseTransitionProduct) {
  std::mt19937_64 rng(3);
  const ImuNoise noise;
  for (int trial = 0; trial < 5; ++trial) {
    ImuNavigation nav = warmed_up(rng, noise);
    const ImuNavigation before = nav;
    const ImuSample s = random_imu_sample(rng, nav.time_s());
    nav.set_imu(s);
    const double dt = 0.004;
    nav.propagate(nav.time_s() + dt);
    const Matrix15 F = dense_transition(before.state(), s, dt);
    const Matrix15 expected = F * before.covariance() * F.transpose() + dense_noise(noise, dt);
    EXPECT_LT(scaled_difference(nav.covariance(), expected), kProductTolerance) << trial;
  }
}

TEST(ImuNavigation, InnovationPoseCovarianceAndJosephUpdateEqualTheDenseProducts) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    ImuNavigation nav = warmed_up(rng, ImuNoise{});
    const Pose T_I_X = se3::from_rt(so3::exp(random_vector(rng, 0.5)), random_vector(rng, 0.5));
    const Eigen::Matrix<double, 6, 15> H = dense_jacobian(nav, T_I_X);
    const Matrix15 P = nav.covariance();
    const Matrix6d HPHt = H * P * H.transpose();
    EXPECT_LT(scaled_difference(nav.pose_covariance(T_I_X), HPHt), kProductTolerance) << trial;

    Matrix6d R = Matrix6d::Identity() * 4e-6;
    R.bottomRightCorner<3, 3>() *= 0.25;
    const Pose T_W_X = nav.T_W_I() * T_I_X * se3::exp(small_error(rng));
    const Vector6d r = se3::log((nav.T_W_I() * T_I_X).inverse() * T_W_X);
    const Matrix6d S = HPHt + R;
    const double d2 = r.dot(S.inverse() * r);
    // The filter solves with S's LDLT, this with its inverse: the two differ by up to
    // cond(S) eps, relative (6 components), which the update carries into P.
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(S);
    const double cond = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
    EXPECT_NEAR(nav.mahalanobis2(T_W_X, R, T_I_X), d2, 6 * cond * kEps * d2) << trial;

    const Eigen::Matrix<double, 15, 6> K = P * H.transpose() * S.inverse();
    const Matrix15 I_KH = Matrix15::Identity() - K * H;
    const Matrix15 joseph = I_KH * P * I_KH.transpose() + K * R * K.transpose();
    EXPECT_NEAR(nav.update(T_W_X, R, T_I_X), d2, 6 * cond * kEps * d2) << trial;
    EXPECT_LT(scaled_difference(nav.covariance(), joseph), kProductTolerance + 6 * cond * kEps) << trial;
  }
}

using MatrixGm = ImuNavigationGm::MatrixN;
constexpr int kE0 = ImuNavigationGm::kE, kE1 = ImuNavigationGm::kE + 6;

/// A stationary covariance of an error state: random, with cross terms, about 1e-6.
Matrix6d error_sigma(std::mt19937_64& rng) {
  Eigen::Matrix<double, 6, 6> A;
  for (int i = 0; i < 36; ++i) A(i / 6, i % 6) = std::normal_distribution<double>(0.0, 1e-3)(rng);
  return A * A.transpose() + 1e-7 * Matrix6d::Identity();
}

ImuNavigationGm warmed_up_gm(std::mt19937_64& rng, double tau_s, const Pose& T_I_X) {
  ImuNavigationGm nav(ImuNoise{}, tau_s);
  nav.set_error_sigma(0, error_sigma(rng));
  nav.set_error_sigma(1, error_sigma(rng));
  Matrix6d white = Matrix6d::Identity() * 1e-7;
  white.bottomRightCorner<3, 3>() *= 0.1;
  return warmed_up(rng, nav, T_I_X, white);
}

// The start from a measurement of source 1: the pose's error is minus that measurement's,
// so a second measurement of the same source at the same instant (no white part) has an
// innovation covariance H P H^T of zero, whatever the mounting; the first source's error
// is uncorrelated with everything; restart_error cuts a source's error loose again.
TEST(ImuNavigationGm, StartsCorrelatedWithItsSourcesErrorAndRestartsAnErrorUncorrelated) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 5; ++trial) {
    ImuNavigationGm nav(ImuNoise{}, 0.6);
    const Matrix6d sigma0 = error_sigma(rng), sigma1 = error_sigma(rng);
    nav.set_error_sigma(0, sigma0);
    nav.set_error_sigma(1, sigma1);
    const Pose T_I_X = se3::from_rt(so3::exp(random_vector(rng, 0.5)), random_vector(rng, 0.5));
    const Pose T_W_I = se3::from_rt(so3::exp(random_vector(rng, 1.0)), random_vector(rng, 1.0));
    // The measurement's covariance sigma1 (of X) as the filter starts from it (of I).
    const Matrix6d Ad = se3::adjoint(T_I_X);
    nav.initialize(0.0, T_W_I, Ad * sigma1 * Ad.transpose());
    nav.correlate_start_with_error(1, T_I_X);
    const MatrixGm& P = nav.covariance();
    Eigen::Matrix<double, 6, 27> H = Eigen::Matrix<double, 6, 27>::Zero();
    H.block<6, 3>(0, kP) = se3::adjoint(T_I_X.inverse()).leftCols<3>() * T_W_I.linear().transpose();
    H.block<6, 3>(0, kTheta) = se3::adjoint(T_I_X.inverse()).rightCols<3>();
    H.block<6, 6>(0, kE1) = Matrix6d::Identity();
    const double scale = sigma1.diagonal().maxCoeff();
    EXPECT_LT((H * P * H.transpose()).cwiseAbs().maxCoeff(), 64 * kEps * scale) << trial;
    // Source 0's error: its own Sigma, and zero with everything else.
    EXPECT_TRUE((P.block<6, 6>(kE0, kE0) == sigma0)) << trial;
    EXPECT_EQ((P.block<15, 6>(0, kE0).cwiseAbs().maxCoeff()), 0.0) << trial;
    EXPECT_EQ((P.block<6, 6>(kE1, kE0).cwiseAbs().maxCoeff()), 0.0) << trial;
    // pose_covariance is the motion block's, as for ImuNavigation.
    const Matrix6d pose = H.leftCols<15>() * P.topLeftCorner<15, 15>() * H.leftCols<15>().transpose();
    EXPECT_LT(scaled_difference(nav.pose_covariance(T_I_X), pose), kProductTolerance) << trial;
    const Matrix6d fresh = error_sigma(rng);
    nav.restart_error(1, fresh);
    EXPECT_TRUE((nav.covariance().block<6, 6>(kE1, kE1) == fresh)) << trial;
    EXPECT_EQ((nav.covariance().block<21, 6>(0, kE1).cwiseAbs().maxCoeff()), 0.0) << trial;
    EXPECT_EQ((nav.covariance().block<6, 21>(kE1, 0).cwiseAbs().maxCoeff()), 0.0) << trial;
    EXPECT_EQ(nav.state().e.norm(), 0.0) << trial;
  }
  ImuNavigationGm nav;
  EXPECT_THROW(nav.set_error_sigma(2, Matrix6d::Identity()), std::out_of_range);
  EXPECT_THROW(nav.restart_error(-1, Matrix6d::Identity()), std::out_of_range);
}

TEST(ImuNavigationGm, PropagationEqualsTheDenseTransitionProduct) {
  std::mt19937_64 rng(7);
  const double tau = 0.6;
  const Pose T_I_X = se3::from_rt(so3::exp(random_vector(rng, 0.5)), Eigen::Vector3d(0.05, -0.4, 0.9));
  for (int trial = 0; trial < 5; ++trial) {
    ImuNavigationGm nav = warmed_up_gm(rng, tau, T_I_X);
    // New stationary covariances, known here, for the process noise of this step.
    const Matrix6d sigma0 = error_sigma(rng), sigma1 = error_sigma(rng);
    nav.set_error_sigma(0, sigma0);
    nav.set_error_sigma(1, sigma1);
    const ImuNavigationGm before = nav;
    const ImuSample s = random_imu_sample(rng, nav.time_s());
    nav.set_imu(s);
    const double dt = 0.004, a = std::exp(-dt / tau);
    nav.propagate(nav.time_s() + dt);
    // F = diag(the motion's transition, a I), Q = diag(the motion's, (1 - a^2) Sigma_k).
    MatrixGm F = MatrixGm::Zero(), Q = MatrixGm::Zero();
    F.topLeftCorner<15, 15>() = dense_transition(before.state(), s, dt);
    F.bottomRightCorner<12, 12>() = a * Eigen::Matrix<double, 12, 12>::Identity();
    Q.topLeftCorner<15, 15>() = dense_noise(ImuNoise{}, dt);
    Q.block<6, 6>(kE0, kE0) = (1.0 - a * a) * sigma0;
    Q.block<6, 6>(kE1, kE1) = (1.0 - a * a) * sigma1;
    const MatrixGm expected = F * before.covariance() * F.transpose() + Q;
    // As kProductTolerance, for 27 terms per entry.
    EXPECT_LT(scaled_difference(nav.covariance(), expected), 2 * 27 * kEps) << trial;
    const double e_max = before.state().e.cwiseAbs().maxCoeff();
    EXPECT_LT((nav.state().e - a * before.state().e).cwiseAbs().maxCoeff(), kEps * e_max) << trial;
  }
}

TEST(ImuNavigationGm, InnovationAndJosephUpdateOfEitherSourceEqualTheDenseProducts) {
  std::mt19937_64 rng(11);
  const Pose T_I_X = se3::from_rt(so3::exp(random_vector(rng, 0.5)), random_vector(rng, 0.5));
  for (int trial = 0; trial < 6; ++trial) {
    const int source = trial % 2;
    ImuNavigationGm nav = warmed_up_gm(rng, 0.6, T_I_X);
    Eigen::Matrix<double, 6, 27> H = Eigen::Matrix<double, 6, 27>::Zero();
    H.block<6, 3>(0, kP) = se3::adjoint(T_I_X.inverse()).leftCols<3>() * nav.state().R_W_I.transpose();
    H.block<6, 3>(0, kTheta) = se3::adjoint(T_I_X.inverse()).rightCols<3>();
    H.block<6, 6>(0, kE0 + 6 * source) = Matrix6d::Identity();
    const MatrixGm P = nav.covariance();
    Matrix6d W = Matrix6d::Identity() * 4e-7;
    W.bottomRightCorner<3, 3>() *= 0.25;
    const Pose T_W_X = nav.T_W_I() * T_I_X * se3::exp(small_error(rng));
    const Vector6d r = se3::log((nav.T_W_I() * T_I_X).inverse() * T_W_X) - nav.state().e.segment<6>(6 * source);
    const Matrix6d S = H * P * H.transpose() + W;
    const double d2 = r.dot(S.inverse() * r);
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(S);
    const double cond = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
    EXPECT_NEAR(nav.mahalanobis2(T_W_X, W, T_I_X, source), d2, 6 * cond * kEps * d2) << trial;
    const Eigen::Matrix<double, 27, 6> K = P * H.transpose() * S.inverse();
    const MatrixGm I_KH = MatrixGm::Identity() - K * H;
    const MatrixGm joseph = I_KH * P * I_KH.transpose() + K * W * K.transpose();
    const ImuNavigationGm before = nav;
    EXPECT_NEAR(nav.update(T_W_X, W, T_I_X, source), d2, 6 * cond * kEps * d2) << trial;
    EXPECT_LT(scaled_difference(nav.covariance(), joseph), 2 * 27 * kEps + 6 * cond * kEps) << trial;
    // The correction of every state is K r: the gain to cond(S) eps, relative; the states
    // themselves (positions of about 1 m) to their ulps.
    const Eigen::Matrix<double, 27, 1> dx = K * r;
    Eigen::Matrix<double, 27, 1> applied;
    const auto& x0 = before.state();
    const auto& x1 = nav.state();
    applied << x1.p_W - x0.p_W, x1.v_W - x0.v_W, so3::log(x0.R_W_I.transpose() * x1.R_W_I), x1.b_g - x0.b_g,
        x1.b_a - x0.b_a, x1.e - x0.e;
    const double state_scale = std::max({1.0, x0.p_W.cwiseAbs().maxCoeff(), x0.v_W.cwiseAbs().maxCoeff()});
    EXPECT_LT((applied - dx).cwiseAbs().maxCoeff(), 6 * cond * kEps * dx.cwiseAbs().maxCoeff() + 4 * kEps * state_scale)
        << trial;
  }
}

}  // namespace
}  // namespace camstick::fusion
