// Accuracy and consistency of the filters on the paper scenario (simulated, perfect
// hand-eye): the raw single-controller error matches its closed form, fusing beats each
// controller and their average, the smoother beats the causal filter, and the better
// filter's NEES lies within its 95 % chi-square bounds.
#include <gtest/gtest.h>

#include <random>

#include "core/fusion/camera_measurement.h"
#include "core/fusion/consistency.h"
#include "core/fusion/offline_fusion.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "experiments/fusion_evaluation.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

TEST(FusionAccuracy, FiltersBeatSingleControllersAndTheirAverageAndTheSmootherBeatsTheFilter) {
  const sim::Scenario scenario = testing::paper_square(30.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const FusionOptions o = testing::fusion_options_of(scenario);
  const std::vector<PoseSample> stream = d.measured.pose_stream();
  const std::vector<double> stamps = testing::stamps_of(d.truth_camera);
  const auto mean_error = [&](const FusionRun& r) {
    return testing::mean_of(testing::translation_errors(r, d.truth_camera));
  };
  const double c1 = mean_error(fuse(stream, stamps, d.T_H1_C, d.T_H2_C, o, "controller1"));
  const double c2 = mean_error(fuse(stream, stamps, d.T_H1_C, d.T_H2_C, o, "controller2"));
  const double average = mean_error(fuse(stream, stamps, d.T_H1_C, d.T_H2_C, o, "average"));
  const double ukf = mean_error(fuse(stream, stamps, d.T_H1_C, d.T_H2_C, o, "paper-ukf"));
  const double eskf = mean_error(fuse(stream, stamps, d.T_H1_C, d.T_H2_C, o, "eskf"));
  const double rts = mean_error(smooth(stream, stamps, d.T_H1_C, d.T_H2_C, o));

  // The raw errors are independent per sample: the mean of n = 7501 norms has standard
  // error sqrt((trace C - E|x|^2) / n); 4 standard errors around the closed form.
  const auto check_closed_form = [&](double measured, const Matrix6d& C, const char* what) {
    const Eigen::Matrix3d Ct = C.topLeftCorner<3, 3>();
    const double expected = experiments::expected_gaussian_norm(Ct);
    const double se = std::sqrt((Ct.trace() - expected * expected) / stamps.size());
    EXPECT_NEAR(measured, expected, 4.0 * se) << what;
  };
  const Matrix6d C1 = propagate_to_camera(d.T_H1_C, controller_covariance(o.controller_noise));
  const Matrix6d C2 = propagate_to_camera(d.T_H2_C, controller_covariance(o.controller_noise));
  check_closed_form(c1, C1, "controller 1");
  check_closed_form(c2, C2, "controller 2");
  check_closed_form(average, 0.25 * (C1 + C2), "average");
  // The orderings hold by wide margins (E4: 2.6, 1.9, 1.7, 0.33, 0.13 mm), far beyond the
  // few-per-cent sampling error of a 30 s mean, so they are asserted without tolerance.
  EXPECT_LT(average, std::min(c1, c2));
  EXPECT_LT(ukf, average);
  EXPECT_LT(eskf, 0.5 * ukf);
  EXPECT_LT(rts, eskf);
}

// NEES of the better filter on datasets 2 and 3 of the paper scenario, whole length
// (dataset 1 chose the process noise; these are independent data): mean over samples
// 1 s apart after a 5 s burn-in, within the 95 % bounds of chi-square(6 n) / n.
TEST(FusionAccuracy, BetterFilterNeesIsWithinItsChiSquareBoundsOnThePaperScenario) {
  const sim::Scenario scenario = testing::paper_square(1e9);
  const FusionOptions o = testing::fusion_options_of(scenario);
  for (int index : {2, 3}) {
    const sim::SimulatedDataset d = sim::simulate(scenario, index);
    const FusionRun r =
        fuse(d.measured.pose_stream(), testing::stamps_of(d.truth_camera), d.T_H1_C, d.T_H2_C, o, "eskf");
    const experiments::FusionErrors e = experiments::evaluate_run(r, d.truth_camera);
    const NeesSummary n = summarize_nees(e.t_s, e.nees, 5.0, 1.0);
    EXPECT_GT(n.samples, 100) << index;
    EXPECT_TRUE(n.within) << "dataset " << index << ": mean NEES " << n.mean << " outside [" << n.bounds.lower << ", "
                          << n.bounds.upper << "]";
  }
}

}  // namespace
}  // namespace camstick::fusion

namespace camstick::fusion {
namespace {

// The paper's UKF keeps only the quaternion's vector part, singular where q_w = 0: for a
// camera held 179.9 deg from the world frame (q_w = 0.0009, inside the 0.1 deg noise) the
// measured vector part flips between hemispheres, and with the process noise of our
// filter (so that it averages over time) the UKF's covariance breaks down: counted as a
// divergence, and it restarts. The error-state filter, with its orientation on SO(3),
// stays consistent there. Static camera, X = I, paper noise, 4 s.
TEST(FusionAccuracy, ErrorStateFilterHasNoSingularOrientationWhereThePaperUkfDiverges) {
  const Pose truth =
      se3::from_rt(so3::exp(Eigen::Vector3d(179.9 * M_PI / 180.0, 0.0, 0.0)), Eigen::Vector3d(0.1, 0.2, 1.0));
  const FusionOptions o = testing::fusion_options_of(testing::paper_square(1.0));
  FusionOptions tuned = o;
  for (int i = 0; i < 15; ++i) {
    tuned.paper_ukf.process_noise_per_s[i] = i < 9    ? 0.0
                                             : i < 12 ? o.eskf.angular_acceleration_psd_rad2_s3
                                                      : o.eskf.jerk_psd_m2_s5;
  }
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<PoseSample> stream;
  std::vector<double> stamps;
  for (int k = 0; k < 1000; ++k) {
    Vector6d xi;
    for (int i = 0; i < 3; ++i) xi[i] = o.controller_noise.translation_sigma_m * n(rng);
    for (int i = 3; i < 6; ++i) xi[i] = o.controller_noise.rotation_sigma_rad * n(rng);
    stream.push_back({0.004 * k, 1, truth * se3::exp(xi), std::nullopt, true});
    // Controller 2 (identity calibration too) with its own noise: a start needs both
    // controllers to agree (issue 12).
    for (int i = 0; i < 3; ++i) xi[i] = o.controller_noise.translation_sigma_m * n(rng);
    for (int i = 3; i < 6; ++i) xi[i] = o.controller_noise.rotation_sigma_rad * n(rng);
    stream.push_back({0.004 * k, 2, truth * se3::exp(xi), std::nullopt, true});
    stamps.push_back(0.004 * k);
  }
  const FusionRun eskf = fuse(stream, stamps, Pose::Identity(), Pose::Identity(), o, "eskf");
  double worst = 0.0;
  for (const CameraEstimate& e : eskf.estimates) {
    if (e.t_s >= 1.0) worst = std::max(worst, pose_nees(e, truth));
  }
  // As in the fault tests: a consistent filter stays below the 1 - 1e-6 quantile.
  EXPECT_LT(worst, chi_square_quantile(1.0 - 1e-6, 6.0));
  EXPECT_EQ(eskf.counters.divergences, 0);
  const FusionRun ukf = fuse(stream, stamps, Pose::Identity(), Pose::Identity(), tuned, "paper-ukf");
  EXPECT_GT(ukf.counters.divergences, 0);
}

}  // namespace
}  // namespace camstick::fusion
