#include "core/fusion/rl_ukf.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <map>

#include "core/fusion/filter_registry.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

using Vector15 = RlUkf::Vector15;
using Matrix15 = RlUkf::Matrix15;

Matrix15 process_noise(const FusionOptions& o, double dt) {
  return Eigen::Map<const Vector15>(o.paper_ukf.process_noise_per_s.data()).asDiagonal() * dt;
}

// The first correction after a predict is the Kalman update of the linear measurement
// [p; q_xyz] with the prior covariance of the propagated sigma points, P - Q dt (they
// do not carry this step's process noise), and the covariance update P -= K Pzz K^T
// leaves out R. The second correction draws fresh sigma points: gain from the full P.
// Tolerances: the sigma-point sums cancel a centre weight of about -1e6 against 30 of
// +3.3e4 (alpha = 1e-3), which costs about 6 of double's 16 digits (as in
// paper_ukf_test.cpp): the partial sums of a state component reach 1e6 x 1.2 (the
// position), so the 31 roundings of one sum reach 31 x 0.5 ulp(1.2e6) = 4e-9 at worst.
// Each correction is checked against the filter's own state before it, so that this
// bound is not carried from one to the next.
TEST(RlUkf, FirstCorrectionReusesThePredictedSigmaPointsAndLeavesOutR) {
  const FusionOptions o;
  RlUkf ukf(o);
  const Pose T0 = se3::from_rt(so3::exp(Eigen::Vector3d(0.3, 0.2, -0.1)), Eigen::Vector3d(1.0, 0.5, 1.2));
  // The filter uses the controllers' noise as robot_localization receives it (rl_ukf.h),
  // whatever covariance a measurement carries: give the measurements another one.
  const Matrix6d C = controller_covariance(o.controller_noise);
  ukf.update({0.0, 1, T0, 4.0 * C});
  EXPECT_FALSE(ukf.reuses_predicted_sigma_points());
  const double dt = 0.004;
  ukf.predict(dt);
  EXPECT_TRUE(ukf.reuses_predicted_sigma_points());
  const Vector15 x = ukf.state();
  const Matrix15 P = ukf.covariance();
  const Matrix15 P_propagated = P - process_noise(o, dt);

  const Pose T1 = T0 * se3::exp((Vector6d() << 1e-3, -2e-3, 1e-3, 2e-3, 1e-3, -1e-3).finished());
  Matrix6d J;
  const Vector6d z1 = PaperUkf::measurement_vector(T1, &J);
  const Matrix6d R1 = J * C * J.transpose();
  const Eigen::Matrix<double, 15, 6> K1 =
      P_propagated.leftCols<6>() * (P_propagated.topLeftCorner<6, 6>() + R1).inverse();
  const Vector15 x1 = x + K1 * (z1 - x.head<6>());
  const Matrix15 P1 = P - K1 * P_propagated.topLeftCorner<6, 6>() * K1.transpose();
  ukf.update({dt, 1, T1, 4.0 * C});
  EXPECT_FALSE(ukf.reuses_predicted_sigma_points());
  EXPECT_LT((ukf.state() - x1).cwiseAbs().maxCoeff(), 4e-9);
  EXPECT_LT((ukf.covariance() - P1).cwiseAbs().maxCoeff(), 1e-7 * P.cwiseAbs().maxCoeff());

  const Vector15 x1_filter = ukf.state();
  const Matrix15 P1_filter = ukf.covariance();
  const Pose T2 = T0 * se3::exp((Vector6d() << -1e-3, 1e-3, 2e-3, -1e-3, 2e-3, 1e-3).finished());
  const Vector6d z2 = PaperUkf::measurement_vector(T2, &J);
  const Matrix6d R2 = J * C * J.transpose();
  const Eigen::Matrix<double, 15, 6> K2 =
      P1_filter.leftCols<6>() * (P1_filter.topLeftCorner<6, 6>() + R2).inverse();
  const Vector15 x2 = x1_filter + K2 * (z2 - x1_filter.head<6>());
  const Matrix15 P2 = P1_filter - K2 * P1_filter.topLeftCorner<6, 6>() * K2.transpose();
  ukf.update({dt, 2, T2, 4.0 * C});
  EXPECT_LT((ukf.state() - x2).cwiseAbs().maxCoeff(), 4e-9);
  EXPECT_LT((ukf.covariance() - P2).cwiseAbs().maxCoeff(), 1e-7 * P.cwiseAbs().maxCoeff());
}

/// Least-squares weights of the fused position error on the two controllers' camera
/// position errors (all against the truth, three axes pooled), with their standard errors.
struct Weights {
  double w1 = 0.0, w2 = 0.0, se1 = 0.0, se2 = 0.0;
};

/// Runs rl-ukf over a short paper_square run as robot_localization's node drives it
/// (predict once per stamp, then one correction per controller, controller 1 first),
/// or with both controllers stacked into one correction, and regresses.
Weights regressed_weights(bool stacked) {
  const sim::Scenario scenario = testing::paper_square(20.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const FusionOptions o = testing::fusion_options_of(scenario);
  const CameraMeasurementModel model(d.T_H1_C, d.T_H2_C, o.controller_noise);
  std::map<double, Pose> truth;
  for (const StampedPose& s : d.truth_camera) truth[s.t_s] = s.pose;
  std::map<double, std::vector<CameraMeasurement>> by_stamp;
  for (const PoseSample& s : d.measured.pose_stream()) by_stamp[s.t_s].push_back(model.convert(s));

  RlUkf ukf(o);
  std::vector<Eigen::Vector3d> fused, e1, e2;
  for (const auto& [t, zs] : by_stamp) {
    if (zs.size() != 2) continue;  // a stamp with one controller carries no weight pair
    ukf.predict(t);
    if (!ukf.initialized()) {
      ukf.update(zs[0]);
      continue;
    }
    if (stacked) {
      ukf.update_jointly(zs);
    } else {
      for (const CameraMeasurement& z : zs) ukf.update(z);
    }
    const Eigen::Vector3d p = truth.at(t).translation();
    if (t < 1.0) continue;  // past the start-up transient
    fused.push_back(ukf.estimate(t).T_W_C.translation() - p);
    e1.push_back(zs[0].device == 1 ? zs[0].T_W_C.translation() - p : zs[1].T_W_C.translation() - p);
    e2.push_back(zs[0].device == 1 ? zs[1].T_W_C.translation() - p : zs[0].T_W_C.translation() - p);
  }
  const long n = 3 * static_cast<long>(fused.size());
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  for (size_t k = 0; k < fused.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      A.row(3 * k + a) << e1[k][a], e2[k][a];
      y[3 * k + a] = fused[k][a];
    }
  }
  const Eigen::Matrix2d AtA_inv = (A.transpose() * A).inverse();
  const Eigen::Vector2d w = AtA_inv * A.transpose() * y;
  const Eigen::VectorXd r = y - A * w;
  // The regressors (this step's measurement noise) are independent of every earlier
  // step and of the residual (the prior's error, made of earlier noise), so the
  // heteroskedasticity-robust sandwich is the standard error; no autocorrelation term.
  Eigen::Matrix2d meat = Eigen::Matrix2d::Zero();
  for (long i = 0; i < n; ++i) meat += r[i] * r[i] * A.row(i).transpose() * A.row(i);
  const Eigen::Matrix2d cov = AtA_inv * meat * AtA_inv;
  return {w[0], w[1], std::sqrt(cov(0, 0)), std::sqrt(cov(1, 1))};
}

// robot_localization's UKF driven with two pose inputs per step (measured on ROS noetic):
// regressed weights 0.003 on the first controller and 0.995 on the second. Tolerance:
// four standard errors of the regression (plus 5e-4, the rounding of the quoted three decimals).
TEST(RlUkf, SecondControllerOverwritesTheFirst) {
  const Weights w = regressed_weights(false);
  std::printf("rl-ukf two corrections: w1 = %.5f +- %.5f, w2 = %.5f +- %.5f\n", w.w1, w.se1, w.w2, w.se2);
  EXPECT_NEAR(w.w1, 0.003, 4.0 * w.se1 + 5e-4);
  EXPECT_NEAR(w.w2, 0.995, 4.0 * w.se2 + 5e-4);
}

// The same filter with both poses in one correction weighs them alike (robot_localization's
// EKF, correcting each input properly, gave 0.499 / 0.499): the two weights agree within
// four standard errors of their difference and together take nearly all of the step.
TEST(RlUkf, OneCombinedCorrectionBalancesTheControllers) {
  const Weights w = regressed_weights(true);
  std::printf("rl-ukf one stacked correction: w1 = %.5f +- %.5f, w2 = %.5f +- %.5f\n", w.w1, w.se1, w.w2, w.se2);
  EXPECT_NEAR(w.w1, w.w2, 4.0 * std::hypot(w.se1, w.se2));
  EXPECT_NEAR(w.w1, 0.499, 4.0 * w.se1 + 5e-4);
  EXPECT_NEAR(w.w2, 0.499, 4.0 * w.se2 + 5e-4);
}

TEST(RlUkf, IsRegisteredBesideThePaperUkf) {
  const std::vector<std::string> names = filter_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "rl-ukf"), names.end());
  EXPECT_EQ(make_filter("rl-ukf", FusionOptions{})->name(), "rl-ukf");
}

}  // namespace
}  // namespace camstick::fusion
