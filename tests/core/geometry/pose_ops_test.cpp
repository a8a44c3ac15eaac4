#include "core/geometry/pose_ops.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "tests/support/random_poses.h"

namespace camstick {
namespace {

constexpr int kTrials = 1000;

TEST(PoseOps, InterpolationHitsTheEndpointsAndHalvesTheDifference) {
  std::mt19937_64 rng(21);
  for (int i = 0; i < kTrials; ++i) {
    const Pose A = testing::random_pose(rng);
    const Pose B = A * se3::exp((Vector6d() << testing::random_rotation_vector(rng, 0, 0.5),
                                 testing::random_rotation_vector(rng, 0, 2.5)).finished());
    for (const auto& f : {interpolate, interpolate_decoupled}) {
      EXPECT_LT((f(A, B, 0.0).matrix() - A.matrix()).norm(), 1e-12);
      EXPECT_LT((f(A, B, 1.0).matrix() - B.matrix()).norm(), 1e-9);
      // The midpoint is equally far in rotation from both ends.
      const Pose M = f(A, B, 0.5);
      EXPECT_NEAR(so3::angle(A.linear().transpose() * M.linear()),
                  so3::angle(M.linear().transpose() * B.linear()), 1e-9);
    }
    const Pose M = interpolate_decoupled(A, B, 0.25);
    EXPECT_LT((M.translation() - (0.75 * A.translation() + 0.25 * B.translation())).norm(), 1e-12);
  }
}

TEST(PoseOps, MeanOfSymmetricPerturbationsIsTheCentre) {
  std::mt19937_64 rng(22);
  for (int i = 0; i < kTrials; ++i) {
    const Pose centre = testing::random_pose(rng);
    Vector6d xi;
    xi << testing::random_rotation_vector(rng, 0, 0.05), testing::random_rotation_vector(rng, 0, 0.2);
    // exp(xi) and exp(-xi) are symmetric about the identity on the group.
    const Pose mean_pose = mean({centre * se3::exp(xi), centre * se3::exp(-xi)});
    EXPECT_LT(se3::log(centre.inverse() * mean_pose).norm(), 1e-10);
  }
}

TEST(PoseOps, WeightedMeanFollowsTheWeights) {
  const Pose A = Pose::Identity();
  Vector6d xi;
  xi << 0.3, 0, 0, 0, 0, 0.4;
  const Pose B = se3::exp(xi);
  const Pose mean_pose = weighted_mean({A, B}, {3.0, 1.0});
  // On a one-parameter subgroup the weighted mean is exp(0.25 xi).
  EXPECT_LT(se3::log(mean_pose.inverse() * se3::exp(0.25 * xi)).norm(), 1e-12);
}

TEST(PoseOps, WeightedMeanRejectsBadWeights) {
  const std::vector<Pose> poses(2, Pose::Identity());
  EXPECT_THROW(weighted_mean(poses, {1.0}), InputError);
  EXPECT_THROW(weighted_mean(poses, {-1.0, 2.0}), InputError);
  EXPECT_THROW(weighted_mean(poses, {0.0, 0.0}), InputError);
  EXPECT_THROW(weighted_mean({}, {}), InputError);
}

TEST(PoseOps, PoseErrorIsTranslationNormAndAngle) {
  std::mt19937_64 rng(23);
  for (int i = 0; i < kTrials; ++i) {
    const Pose A = testing::random_pose(rng);
    const Eigen::Vector3d phi = testing::random_rotation_vector(rng, 0.0, M_PI);
    Pose B = A;
    B.linear() = A.linear() * so3::exp(phi);
    B.translation() += Eigen::Vector3d(0.003, -0.004, 0.0);
    const PoseError e = pose_error(A, B);
    EXPECT_NEAR(e.translation_m, 0.005, 1e-12);
    EXPECT_NEAR(e.rotation_rad, phi.norm(), 1e-9);
  }
}

}  // namespace
}  // namespace camstick
