#include "core/handeye/combination.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/geometry/pose_ops.h"
#include "core/handeye/procedure.h"
#include "tests/core/handeye/solver_test_support.h"

namespace camstick::handeye::testing {
namespace {

TEST(HandEyeCombination, OfEqualPosesIsThatPose) {
  const SyntheticTruth truth;
  const CombinedPose c = combine_poses({truth.X_1, truth.X_1, truth.X_1});
  EXPECT_LT(pose_error(truth.X_1, c.T).translation_m, 1e-12);
  EXPECT_LT(pose_error(truth.X_1, c.T).rotation_rad, 1e-12);
  ASSERT_TRUE(c.covariance);
  EXPECT_LT(c.covariance->norm(), 1e-20);
}

// Translation and rotation residuals decouple: the translation is the arithmetic mean
// (to Ceres' stopping tolerance, 1e-14 relative on the cost: below 1 nm here); the rotation minimises sum |2 vec(q_k^-1
// q)|^2, which differs from the geodesic mean (pose_ops mean) only at third order in the spread: 1e-3 rad of spread
// gives about 1e-9 rad; 1e-8 is the bound.
TEST(HandEyeCombination, IsTheMeanOnSe3) {
  std::mt19937_64 rng = sim::make_stream(7, "test.combination", 0);
  const SyntheticTruth truth;
  std::vector<Pose> poses;
  Eigen::Vector3d t_sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 20; ++k) {
    poses.push_back(perturb(truth.X_2, 0.002, 0.1, rng));
    t_sum += poses.back().translation();
  }
  const CombinedPose c = combine_poses(poses);
  EXPECT_LT((c.T.translation() - t_sum / 20.0).norm(), 1e-9);
  EXPECT_LT(pose_error(mean(poses), c.T).rotation_rad, 1e-8);
  EXPECT_EQ(c.count, 20);
}

TEST(HandEyeCombination, NeedsAPose) {
  try {
    combine_poses({});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("combine_poses: no poses"));
  }
}

// The paper's claim, as a statistical property: N disjoint sets with independent noise
// give N independent, unbiased singles, so the combined error is sqrt(N) times smaller
// than a single's in expectation. Over S seeds, the mean single error (S N values) is
// known to within a few percent, the mean combined error (S values) to within
// r / sqrt(S), where r = std / mean of an error norm: at most 0.76 (a 1-D half-normal;
// 0.42 for an isotropic 3-D error). With S = 40, 3 r / sqrt(S) = 0.36, so the ratio of
// the means must lie in sqrt(N) / (1 +- 0.36).
TEST(HandEyeCombination, ImprovesOnTheSinglesBySqrtN) {
  constexpr int kSeeds = 40, kSets = 10, kSize = 20;
  const SyntheticTruth truth;
  double single_t = 0, single_r = 0, combined_t = 0, combined_r = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    CalibrationOptions options;
    options.set_count = kSets;
    options.set_size = kSize;
    options.joint_refinement = false;
    const HandEyeCalibration c = calibrate(make_samples(paper_noise_spec(seed, kSets * kSize), truth), options);
    for (const Pose& X : c.controllers[0].singles) {
      single_t += pose_error(truth.X_1, X).translation_m / kSets;
      single_r += pose_error(truth.X_1, X).rotation_rad / kSets;
    }
    combined_t += pose_error(truth.X_1, c.controllers[0].combined.T).translation_m;
    combined_r += pose_error(truth.X_1, c.controllers[0].combined.T).rotation_rad;
  }
  const double expected = std::sqrt(static_cast<double>(kSets));
  const double margin = 3.0 * 0.76 / std::sqrt(static_cast<double>(kSeeds));
  EXPECT_GT(single_t / combined_t, expected / (1.0 + margin));
  EXPECT_LT(single_t / combined_t, expected / (1.0 - margin));
  EXPECT_GT(single_r / combined_r, expected / (1.0 + margin));
  EXPECT_LT(single_r / combined_r, expected / (1.0 - margin));
}

}  // namespace
}  // namespace camstick::handeye::testing
