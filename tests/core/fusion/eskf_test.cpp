#include "core/fusion/eskf.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <random>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "tests/support/random_poses.h"

namespace camstick::fusion {
namespace {

Eskf::State random_state(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eskf::State x;
  const Pose T = testing::random_pose(rng);
  x.R_W_C = T.linear();
  x.p_W = T.translation();
  x.v_W = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.2;
  x.omega_C = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.5;
  x.a_W = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.3;
  return x;
}

// F is the derivative of the error after a step with respect to the error before it:
// central differences with step h have truncation error O(h^2) ~ 1e-12 relative and
// rounding error ~1e-16 / h ~ 1e-10: tolerance 1e-7.
TEST(Eskf, TransitionIsTheDerivativeOfThePropagation) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eskf::State x = random_state(rng);
    const double dt = 0.004 + 0.05 * trial;
    const Eskf::Matrix15 F = Eskf::transition(x, dt);
    const Eskf::State y = Eskf::propagate(x, dt);
    constexpr double h = 1e-6;
    for (int j = 0; j < 15; ++j) {
      Eskf::Vector15 d = Eskf::Vector15::Zero();
      d[j] = h;
      const Eskf::Vector15 plus = Eskf::boxminus(Eskf::propagate(Eskf::boxplus(x, d), dt), y);
      const Eskf::Vector15 minus = Eskf::boxminus(Eskf::propagate(Eskf::boxplus(x, -d), dt), y);
      const Eskf::Vector15 column = (plus - minus) / (2.0 * h);
      EXPECT_LT((column - F.col(j)).cwiseAbs().maxCoeff(), 1e-7) << "column " << j << " dt " << dt;
    }
    // The structured covariance propagation is F P F^T.
    Eskf::Matrix15 A = Eskf::Matrix15::Random();
    const Eskf::Matrix15 P = A * A.transpose();
    EXPECT_LT((Eskf::propagate_covariance(x, P, dt) - F * P * F.transpose()).cwiseAbs().maxCoeff(), 1e-12 * P.norm());
  }
}

// Q is the covariance that white jerk (white angular acceleration) of spectral density q
// adds over dt: the integral of Phi(s) G q G^T Phi(s)^T ds for the chain a -> v -> p,
// here by Simpson's rule with 2000 intervals (error ~1e-13 relative).
TEST(Eskf, ProcessNoiseIsTheIntegratedWhiteJerk) {
  FusionOptions o;
  o.eskf.jerk_psd_m2_s5 = 2e-4;
  o.eskf.angular_acceleration_psd_rad2_s3 = 3e-5;
  const Eskf filter(o);
  const double dt = 0.37;
  const Eskf::Matrix15 Q = filter.process_noise(dt);
  // Per axis: [p, v, a] response to a jerk impulse s before the end: [s^2/2, s, 1].
  Eigen::Matrix3d Qj = Eigen::Matrix3d::Zero(), Qa = Eigen::Matrix3d::Zero();
  constexpr int kSteps = 2000;
  for (int k = 0; k <= kSteps; ++k) {
    const double s = dt * k / kSteps;
    const double w = (k == 0 || k == kSteps ? 1.0 : k % 2 ? 4.0 : 2.0) * dt / (3.0 * kSteps);
    const Eigen::Vector3d g(0.5 * s * s, s, 1.0);
    Qj += w * o.eskf.jerk_psd_m2_s5 * g * g.transpose();
    const Eigen::Vector3d h(s, 1.0, 0.0);  // [theta, omega] response to an angular acceleration impulse
    Qa += w * o.eskf.angular_acceleration_psd_rad2_s3 * h * h.transpose();
  }
  const int pva[3] = {Eskf::kP, Eskf::kV, Eskf::kA};
  const int tw[2] = {Eskf::kTheta, Eskf::kOmega};
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(Q(pva[i] + axis, pva[j] + axis), Qj(i, j), 1e-12 * Qj.norm());
    }
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) EXPECT_NEAR(Q(tw[i] + axis, tw[j] + axis), Qa(i, j), 1e-12 * Qa.norm());
    }
  }
}

// A static camera measured N times with covariance C: the filter's pose covariance is
// C / N when the motion states are pinned (tiny process noise, tiny initial motion
// sigma): the information of N equal measurements. And the estimate is their mean to
// within its own standard error (4 sigma per component).
TEST(Eskf, StaticCameraAveragesItsMeasurements) {
  FusionOptions o;
  o.eskf.jerk_psd_m2_s5 = 1e-30;
  o.eskf.angular_acceleration_psd_rad2_s3 = 1e-30;
  o.initial_sigma = {1e-12, 1e-12, 1e-12};
  Eskf filter(o);
  const Pose T_W_C = se3::from_rt(so3::exp(Eigen::Vector3d(0.4, -1.0, 2.0)), Eigen::Vector3d(0.3, 0.2, 1.4));
  Matrix6d C = Matrix6d::Zero();
  C.diagonal() << 4e-6, 1e-6, 2e-6, 3e-6, 1e-6, 2e-6;
  C(0, 4) = C(4, 0) = 1e-6;  // a lever-arm-like correlation
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::LLT<Matrix6d> llt(C);
  constexpr int kN = 400;
  for (int k = 0; k < kN; ++k) {
    Vector6d u;
    for (int i = 0; i < 6; ++i) u[i] = n(rng);
    const CameraMeasurement z{0.004 * k, 1, T_W_C * se3::exp(llt.matrixL() * u), C};
    filter.predict(z.t_s);
    filter.update(z);
  }
  const CameraEstimate e = filter.estimate(filter.time_s());
  EXPECT_LT(((e.covariance - C / kN).cwiseAbs().array() / (C / kN).diagonal().maxCoeff()).maxCoeff(), 0.02);
  const Vector6d xi = se3::log(T_W_C.inverse() * e.T_W_C);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(xi[i]), 4.0 * std::sqrt(C(i, i) / kN)) << i;
}

// The measurement Jacobian H = [I, Jl^-1(r_theta)]: the residual of a perturbed state
// changes by -H d to first order. The gate refuses a measurement 1 m away and keeps a
// consistent one.
TEST(Eskf, GatesAFarMeasurementAndReportsItsDistance) {
  FusionOptions o;
  Eskf filter(o);
  const Pose T = se3::from_rt(so3::exp(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(1.0, 0.0, 1.0));
  const Matrix6d C = Matrix6d::Identity() * 1e-6;
  EXPECT_EQ(filter.update({0.0, 1, T, C}).status, UpdateOutcome::Status::kInitialized);
  filter.predict(0.004);
  const UpdateOutcome near = filter.update({0.004, 2, T, C});
  EXPECT_EQ(near.status, UpdateOutcome::Status::kAccepted);
  filter.predict(0.008);
  Pose far = T;
  far.translation().x() += 1.0;
  const UpdateOutcome gated = filter.update({0.008, 1, far, C});
  EXPECT_EQ(gated.status, UpdateOutcome::Status::kGated);
  EXPECT_GT(gated.mahalanobis2, filter.gate_threshold());
  EXPECT_NEAR(filter.gate_threshold(), 27.856, 1e-3);  // chi-square(6) at 0.9999
}

// Predicting from a state with known motion moves the pose by the constant-acceleration,
// constant-angular-velocity model, and only grows the covariance.
TEST(Eskf, EstimateAheadFollowsTheMotionModelAndGrowsTheCovariance) {
  std::mt19937_64 rng(21);
  const Eskf::State x = random_state(rng);
  Eskf::Matrix15 P = Eskf::Matrix15::Identity() * 1e-6;
  FusionOptions o;
  Eskf filter(o);
  filter.set(2.0, x, P);
  const CameraEstimate now = filter.estimate(2.0);
  const CameraEstimate later = filter.estimate(2.5);
  const Eigen::Vector3d p = x.p_W + 0.5 * x.v_W + 0.125 * x.a_W;
  EXPECT_LT((later.T_W_C.translation() - p).norm(), 1e-12);
  EXPECT_LT((later.T_W_C.linear() - x.R_W_C * so3::exp(0.5 * x.omega_C)).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> growth(later.covariance - now.covariance);
  EXPECT_GT(growth.eigenvalues().minCoeff(), 0.0);
}

}  // namespace
}  // namespace camstick::fusion
