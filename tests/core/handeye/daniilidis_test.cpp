#include <gtest/gtest.h>

#include "tests/core/handeye/solver_test_support.h"

namespace camstick::handeye::testing {
namespace {

TEST(Daniilidis, RecoversTruthWithoutNoise) { expect_recovers_truth("daniilidis", 20.0); }

// The case where OpenCV 4.6's DANIILIDIS loses the quaternion sign: ours keeps w >= 0
// for both A and B of a pair, which its linear equations assume.
TEST(Daniilidis, RecoversTruthForRotationsPastNinetyDegrees) { expect_recovers_truth("daniilidis", 100.0); }

// With noise, the dual-quaternion solution is another consistent least-squares estimate
// of the same X: over 10 seeds its mean error must be of the order of Tsai-Lenz's.
// A wrong root or sign would give errors of the order of the motion (0.1 m, 1 rad),
// a hundred times more; a factor 3 separates the two cases with wide margins both ways
// (seen: 0.99x in translation, 0.91x in rotation).
TEST(Daniilidis, NoisyErrorIsOfTheOrderOfTsaiLenz) {
  const SyntheticTruth truth;
  double daniilidis_t = 0.0, daniilidis_r = 0.0, tsai_t = 0.0, tsai_r = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto samples = make_samples(paper_noise_spec(seed), truth);
    const auto d = pose_error(truth.X_1, solve_handeye(controller_poses(samples, 1), target_poses(samples),
                                                       "daniilidis", MotionCheckOptions{}).X);
    const auto t = pose_error(truth.X_1, solve_handeye(controller_poses(samples, 1), target_poses(samples), "tsai",
                                                       MotionCheckOptions{}).X);
    daniilidis_t += d.translation_m;
    daniilidis_r += d.rotation_rad;
    tsai_t += t.translation_m;
    tsai_r += t.rotation_rad;
  }
  EXPECT_LT(daniilidis_t, 3.0 * tsai_t);
  EXPECT_LT(daniilidis_r, 3.0 * tsai_r);
}

}  // namespace
}  // namespace camstick::handeye::testing
