#include "core/handeye/joint_refinement.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/handeye/procedure.h"
#include "tests/core/handeye/solver_test_support.h"

namespace camstick::handeye::testing {
namespace {

Vector6d body_error(const Pose& truth, const Pose& estimate) { return se3::log(truth.inverse() * estimate); }

TEST(HandEyeJointRefinement, RecoversTheTruthWithoutNoise) {
  const SyntheticTruth truth;
  const auto samples = make_samples(SyntheticSpec{}, truth);
  // Start 5 mm and about 1 deg away.
  Vector6d offset;
  offset << 0.005, -0.003, 0.002, 0.01, -0.015, 0.008;
  const JointResult r =
      refine_jointly(samples, truth.X_1 * se3::exp(offset), truth.X_2 * se3::exp(-offset), JointOptions{});
  EXPECT_TRUE(r.converged);
  for (const auto& [reference, estimate] :
       {std::pair{truth.X_1, r.T_H1_C}, std::pair{truth.X_2, r.T_H2_C}, std::pair{truth.T_W_B, r.T_W_B}}) {
    EXPECT_LT(pose_error(reference, estimate).translation_m, 1e-9);
    EXPECT_LT(pose_error(reference, estimate).rotation_rad, 1e-9);
  }
  EXPECT_EQ(r.outliers, 0);
}

// The covariance must describe the actual scatter: for the 18-vector e of body-frame
// errors of [X_1; X_2; T_W_B], e^T C^-1 e is chi-square with 18 degrees of freedom when
// C is right (mean 18, variance 36). Over S = 30 seeds the mean lies within
// 18 +- 3 sqrt(36 / 30) = 18 +- 3.3 (3 sigma); a covariance off by 30 % in scale would
// move it by 5 or more.
TEST(HandEyeJointRefinement, CovarianceMatchesTheScatter) {
  constexpr int kSeeds = 30;
  const SyntheticTruth truth;
  double sum = 0.0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const auto samples = make_samples(paper_noise_spec(seed, 100), truth);
    const JointResult r = refine_jointly(samples, truth.X_1, truth.X_2, JointOptions{});
    Eigen::Matrix<double, 18, 1> e;
    e << body_error(truth.X_1, r.T_H1_C), body_error(truth.X_2, r.T_H2_C), body_error(truth.T_W_B, r.T_W_B);
    sum += e.dot(r.covariance.ldlt().solve(e));
  }
  EXPECT_NEAR(sum / kSeeds, 18.0, 3.0 * std::sqrt(36.0 / kSeeds));
}

// chi2/dof of the whitened residuals is 1 in expectation when the noise is as stated;
// with 12 n - 18 = 1182 degrees of freedom its std is sqrt(2 / 1182) = 0.04, so
// 1 +- 0.2 holds with a wide margin, and doubling the stated sigmas (chi2/dof -> 1/4)
// is far outside it.
TEST(HandEyeJointRefinement, Chi2PerDofIsOneForTheStatedNoise) {
  const SyntheticTruth truth;
  const auto samples = make_samples(paper_noise_spec(11, 100), truth);
  EXPECT_NEAR(refine_jointly(samples, truth.X_1, truth.X_2, JointOptions{}).chi2_per_dof, 1.0, 0.2);
  JointOptions doubled;
  doubled.tracker_translation_sigma_m *= 2;
  doubled.tracker_rotation_sigma_deg *= 2;
  doubled.vision_translation_sigma_m *= 2;
  doubled.vision_rotation_sigma_deg *= 2;
  EXPECT_NEAR(refine_jointly(samples, truth.X_1, truth.X_2, doubled).chi2_per_dof, 0.25, 0.05);
}

// The joint refinement uses every sample once with its proper weight; the combination
// averages N estimates of closed-form solvers that ignore the noise structure. Over 20
// seeds the joint mean error must not exceed the combination's (the issue's "at least
// as good"); the margin is wide (seen: two thirds of it), so no tolerance is needed.
TEST(HandEyeJointRefinement, IsAtLeastAsGoodAsTheCombination) {
  const SyntheticTruth truth;
  double joint_t = 0, joint_r = 0, combined_t = 0, combined_r = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    CalibrationOptions options;
    options.set_count = 5;
    options.set_size = 20;
    const HandEyeCalibration c = calibrate(make_samples(paper_noise_spec(seed, 100), truth), options);
    for (int k = 0; k < 2; ++k) {
      const Pose& X = k == 0 ? truth.X_1 : truth.X_2;
      joint_t += pose_error(X, c.X(k + 1)).translation_m;
      joint_r += pose_error(X, c.X(k + 1)).rotation_rad;
      combined_t += pose_error(X, c.controllers[static_cast<size_t>(k)].combined.T).translation_m;
      combined_r += pose_error(X, c.controllers[static_cast<size_t>(k)].combined.T).rotation_rad;
    }
  }
  EXPECT_LE(joint_t, combined_t);
  EXPECT_LE(joint_r, combined_r);
}

// Gross outliers (a target pose 5 cm off) in 3 of 100 samples: the Huber loss caps
// their pull, so the robust estimate is closer to the truth than the unweighted least
// squares one, and every outlier is counted.
TEST(HandEyeJointRefinement, RobustLossLimitsOutliers) {
  const SyntheticTruth truth;
  auto samples = make_samples(paper_noise_spec(5, 100), truth);
  for (int k : {10, 40, 70}) samples[static_cast<size_t>(k)].T_C_B.translation() += Eigen::Vector3d(0.05, 0.0, 0.0);
  const JointResult robust = refine_jointly(samples, truth.X_1, truth.X_2, JointOptions{});
  JointOptions plain;
  plain.robust_loss = "none";
  const JointResult squares = refine_jointly(samples, truth.X_1, truth.X_2, plain);
  EXPECT_GE(robust.outliers, 3);
  EXPECT_LT(pose_error(truth.X_1, robust.T_H1_C).translation_m, pose_error(truth.X_1, squares.T_H1_C).translation_m);
  EXPECT_LT(pose_error(truth.T_W_B, robust.T_W_B).translation_m, pose_error(truth.T_W_B, squares.T_W_B).translation_m);
}

TEST(HandEyeJointRefinement, ValidatesItsOptions) {
  JointOptions bad;
  bad.robust_loss = "tukey";
  const auto samples = make_samples(SyntheticSpec{});
  try {
    refine_jointly(samples, Pose::Identity(), Pose::Identity(), bad);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
                              "calibration.joint_refinement.robust_loss = 'tukey' (expected huber, cauchy or none)"));
  }
}

}  // namespace
}  // namespace camstick::handeye::testing
