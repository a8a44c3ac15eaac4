#include "core/fusion/streaming_fusion.h"

#include <gtest/gtest.h>

#include "core/fusion/filter_registry.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

// An estimate asked for a past time (an image arriving late) equals the estimate of a
// filter that had received exactly the samples stamped up to that time: the history
// keeps the filter's states, and prediction from them is the same arithmetic.
TEST(StreamingFusion, PastQueriesEqualTheCausalEstimateAtThatTime) {
  const sim::Scenario scenario = testing::paper_square(6.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const std::vector<PoseSample> stream = d.measured.pose_stream();
  FusionOptions o = testing::fusion_options_of(scenario);
  o.history_size = 300;  // one state per stamp: 1.2 s at 250 Hz
  StreamingFusion live(make_filter("eskf", o), d.T_H1_C, d.T_H2_C, o);
  for (const PoseSample& s : stream) live.push(s);
  const double newest = stream.back().t_s;
  for (double back : {0.0011, 0.1, 0.2991, 1.1}) {
    const double t = newest - back;
    StreamingFusion reference(make_filter("eskf", o), d.T_H1_C, d.T_H2_C, o);
    for (const PoseSample& s : stream) {
      if (s.t_s <= t) reference.push(s);
    }
    const CameraEstimate a = live.estimate(t), b = reference.estimate(t);
    ASSERT_TRUE(a.valid) << back;
    EXPECT_EQ(a.T_W_C.matrix(), b.T_W_C.matrix()) << back;
    EXPECT_EQ(a.covariance, b.covariance) << back;
  }
  // Older than the 300 kept states (1.2 s): no answer, and it says why.
  const CameraEstimate old = live.estimate(newest - 1.5);
  EXPECT_FALSE(old.valid);
  EXPECT_EQ(old.status, CameraEstimate::Status::kBeyondHistory);
}

TEST(StreamingFusion, FlagsEstimatesBeforeTheFirstSampleAndAfterTheTimeout) {
  FusionOptions o;
  o.timeout_s = 0.1;
  StreamingFusion fusion(make_filter("eskf", o), Pose::Identity(), Pose::Identity(), o);
  EXPECT_EQ(fusion.estimate(1.0).status, CameraEstimate::Status::kNotInitialized);
  EXPECT_FALSE(fusion.estimate(1.0).valid);
  // A start needs both controllers to agree (issue 12): one sample of each, same pose.
  fusion.push({1.0, 1, Pose::Identity(), std::nullopt, true});
  fusion.push({1.0, 2, Pose::Identity(), std::nullopt, true});
  EXPECT_TRUE(fusion.estimate(1.0).valid) << to_string(fusion.estimate(1.0).status);
  // Just inside the timeout the pose may already be too uncertain (the covariance bound of
  // options.h: the velocity is unknown after one stamp), but it has not timed out.
  EXPECT_NE(fusion.estimate(1.0999).status, CameraEstimate::Status::kTimedOut);
  const CameraEstimate late = fusion.estimate(1.1001);
  EXPECT_FALSE(late.valid);
  EXPECT_EQ(late.status, CameraEstimate::Status::kTimedOut);
  EXPECT_STREQ(to_string(late.status), "timed_out");
}

}  // namespace
}  // namespace camstick::fusion
