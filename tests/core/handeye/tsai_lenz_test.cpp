#include <gtest/gtest.h>

#include "core/handeye/solvers.h"
#include "tests/core/handeye/solver_test_support.h"

namespace camstick::handeye::testing {
namespace {

TEST(TsaiLenz, RecoversTruthWithoutNoise) { expect_recovers_truth("tsai", 20.0); }

// Pairs rotating past 90 deg put a negative scalar part into a quaternion from a
// rotation matrix; the modified Rodrigues vector must take the w >= 0 sign.
TEST(TsaiLenz, RecoversTruthForRotationsPastNinetyDegrees) { expect_recovers_truth("tsai", 100.0); }

TEST(TsaiLenz, AgreesWithOpenCvTsai) { expect_agrees_with_opencv("tsai", OpenCvMethod::kTsai); }

// Repeated poses give zero-rotation pairs; 2 sin(theta/2) n needs no division, so they
// are harmless even when kept, and the default filter drops and counts them.
TEST(TsaiLenz, ZeroRotationPairsAreHarmlessAndCounted) {
  const SyntheticTruth truth;
  SyntheticSpec spec;
  spec.samples = 10;
  auto samples = make_samples(spec, truth);
  const auto repeated = samples;
  samples.insert(samples.end(), repeated.begin(), repeated.end());
  const SolveResult kept = solve_handeye(controller_poses(samples, 1), target_poses(samples), "tsai", all_pairs());
  EXPECT_LT(pose_error(truth.X_1, kept.X).translation_m, 1e-9);
  EXPECT_LT(pose_error(truth.X_1, kept.X).rotation_rad, 1e-9);
  const SolveResult filtered =
      solve_handeye(controller_poses(samples, 1), target_poses(samples), "tsai", MotionCheckOptions{});
  // Each of the 10 poses appears twice: exactly 10 pairs have zero rotation; of the
  // other 180, none rotates less than 1 deg with +-20 deg uniform draws per axis
  // except by chance, so the dropped count is at least 10.
  EXPECT_GE(filtered.pairs_small_rotation, 10);
  EXPECT_EQ(filtered.pairs_used + filtered.pairs_small_rotation, 20 * 19 / 2);
  EXPECT_LT(pose_error(truth.X_1, filtered.X).rotation_rad, 1e-9);
}

}  // namespace
}  // namespace camstick::handeye::testing
