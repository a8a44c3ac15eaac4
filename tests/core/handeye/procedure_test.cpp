#include "core/handeye/procedure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/geometry/pose_ops.h"
#include "tests/core/handeye/solver_test_support.h"

namespace camstick::handeye::testing {
namespace {

CalibrationOptions sets_of(int count, int size, SetSelection selection) {
  CalibrationOptions o;
  o.set_count = count;
  o.set_size = size;
  o.set_selection = selection;
  return o;
}

void expect_disjoint_sets(const std::vector<std::vector<int>>& sets, int count, int size, long n) {
  ASSERT_EQ(static_cast<int>(sets.size()), count);
  std::set<int> seen;
  for (const auto& set : sets) {
    EXPECT_EQ(static_cast<int>(set.size()), size);
    EXPECT_TRUE(std::is_sorted(set.begin(), set.end()));
    for (int i : set) {
      EXPECT_GE(i, 0);
      EXPECT_LT(i, n);
      EXPECT_TRUE(seen.insert(i).second) << "sample " << i << " in two sets";
    }
  }
}

TEST(HandEyeProcedure, InterleavedSetsSpanTheRecording) {
  const auto sets = select_sets(1077, sets_of(20, 50, SetSelection::kInterleaved));
  expect_disjoint_sets(sets, 20, 50, 1077);
  // Every set reaches from the first 3 % of the recording to its last 3 %.
  for (const auto& set : sets) {
    EXPECT_LT(set.front(), 0.03 * 1077);
    EXPECT_GT(set.back(), 0.97 * 1077);
  }
}

TEST(HandEyeProcedure, ContiguousSetsAreBlocks) {
  const auto sets = select_sets(1000, sets_of(20, 50, SetSelection::kContiguous));
  expect_disjoint_sets(sets, 20, 50, 1000);
  for (size_t k = 0; k < sets.size(); ++k) {
    EXPECT_EQ(sets[k].front(), static_cast<int>(50 * k));
    EXPECT_EQ(sets[k].back(), static_cast<int>(50 * k + 49));
  }
}

TEST(HandEyeProcedure, RandomSetsFollowTheirSeed) {
  CalibrationOptions o = sets_of(10, 30, SetSelection::kRandom);
  const auto a = select_sets(400, o);
  expect_disjoint_sets(a, 10, 30, 400);
  EXPECT_EQ(a, select_sets(400, o));
  o.selection_seed = 2;
  EXPECT_NE(a, select_sets(400, o));
}

// Fewer samples than N x M: N sets of M distinct samples each, overlapping, reproducible
// from the seed; the calibration says so instead of refusing.
TEST(HandEyeProcedure, TooFewSamplesGiveOverlappingRandomSets) {
  CalibrationOptions o = sets_of(20, 50, SetSelection::kInterleaved);
  EXPECT_TRUE(sets_overlap(231, o));
  EXPECT_FALSE(sets_overlap(1000, o));
  const auto a = select_sets(231, o);
  ASSERT_EQ(a.size(), 20u);
  std::set<int> used;
  for (const auto& set : a) {
    ASSERT_EQ(set.size(), 50u);
    EXPECT_TRUE(std::adjacent_find(set.begin(), set.end()) == set.end()) << "a sample twice in one set";
    EXPECT_GE(set.front(), 0);
    EXPECT_LT(set.back(), 231);
    used.insert(set.begin(), set.end());
  }
  // 20 x 50 draws from 231: the chance that a given sample is never drawn is
  // (1 - 50/231)^20 = 0.8 %, so nearly all samples are used and the sets differ.
  EXPECT_GT(used.size(), 220u);
  EXPECT_NE(a[0], a[1]);
  EXPECT_EQ(a, select_sets(231, o));
  o.selection_seed = 7;
  EXPECT_NE(a, select_sets(231, o));
}

TEST(HandEyeProcedure, RecoversTheTruthWithoutNoise) {
  const SyntheticTruth truth;
  const HandEyeCalibration c =
      calibrate(make_samples(SyntheticSpec{.samples = 100}, truth), sets_of(4, 25, SetSelection::kInterleaved));
  ASSERT_TRUE(c.joint);
  for (int k = 1; k <= 2; ++k) {
    const Pose& X = k == 1 ? truth.X_1 : truth.X_2;
    EXPECT_LT(pose_error(X, c.controllers[static_cast<size_t>(k - 1)].combined.T).translation_m, 1e-9);
    EXPECT_LT(pose_error(X, c.X(k)).translation_m, 1e-9);
    EXPECT_LT(pose_error(X, c.X(k)).rotation_rad, 1e-9);
  }
  EXPECT_LT(pose_error(truth.T_W_B, c.joint->T_W_B).translation_m, 1e-9);
}

TEST(HandEyeProcedure, WithoutJointTheCombinationIsTheResult) {
  CalibrationOptions o = sets_of(4, 25, SetSelection::kInterleaved);
  o.joint_refinement = false;
  const HandEyeCalibration c = calibrate(make_samples(paper_noise_spec(3, 100)), o);
  EXPECT_FALSE(c.joint);
  EXPECT_TRUE(c.X(1).isApprox(c.controllers[0].combined.T));
  EXPECT_TRUE(c.X(2).isApprox(c.controllers[1].combined.T));
}

// A run is a function of its input: the same samples give bit-identical results.
TEST(HandEyeProcedure, IsDeterministic) {
  const auto samples = make_samples(paper_noise_spec(9, 100));
  const CalibrationOptions o = sets_of(4, 25, SetSelection::kRandom);
  const HandEyeCalibration a = calibrate(samples, o), b = calibrate(samples, o);
  EXPECT_EQ(a.X(1).matrix(), b.X(1).matrix());
  EXPECT_EQ(a.X(2).matrix(), b.X(2).matrix());
  EXPECT_EQ(a.joint->covariance, b.joint->covariance);
}

}  // namespace
}  // namespace camstick::handeye::testing
