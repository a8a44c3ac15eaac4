// One causal run answering several sets of query times gives each set exactly the
// answers of a run of that set alone (what E4 and E6 rely on to run the filter once);
// evaluate_run counts every invalid estimate under its status.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "core/fusion/offline_fusion.h"
#include "experiments/fusion_evaluation.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/support/scenario_text.h"

namespace camstick::experiments {
namespace {

TEST(MergedQueries, EachSetGetsTheAnswersOfItsOwnRunToTheBit) {
  std::string text = testing::scenario_text("paper_square.yaml");
  text = testing::replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [6]");
  text = testing::replaced(text, "count: 5", "count: 1");
  const sim::Scenario scenario = sim::parse_scenario(text, "paper_square.yaml");
  const sim::SimulatedDataset d = sim::simulate(scenario, 1, sim::ImuStreams::kSkip);
  const fusion::FusionOptions options = scenario.fusion_options;
  std::vector<double> tracking, images, shifted;
  for (const StampedPose& s : d.truth_camera) tracking.push_back(s.t_s);
  for (const StampedPose& s : d.truth_camera_at_images) {
    images.push_back(s.t_s);
    shifted.push_back(s.t_s + 0.004);  // a third set, interleaved with the other two
  }
  // The image stamps twice (equal stamps across sets) and an empty set beside the others.
  const std::vector<std::vector<double>> sets = {tracking, images, shifted, images, {}};
  const MergedQueries merged = merge_queries(sets);
  ASSERT_EQ(merged.times_s.size(), tracking.size() + 3 * images.size());
  EXPECT_TRUE(std::is_sorted(merged.times_s.begin(), merged.times_s.end()));
  const std::vector<fusion::FusionRun> parts =
      merged.split(fusion::fuse(d.measured.pose_stream(), merged.times_s, d.T_H1_C, d.T_H2_C, options, "eskf"));
  ASSERT_EQ(parts.size(), sets.size());
  for (size_t k = 0; k < sets.size(); ++k) {
    const fusion::FusionRun alone =
        fusion::fuse(d.measured.pose_stream(), sets[k], d.T_H1_C, d.T_H2_C, options, "eskf");
    ASSERT_EQ(parts[k].estimates.size(), alone.estimates.size()) << k;
    EXPECT_EQ(parts[k].counters.received, alone.counters.received);
    EXPECT_EQ(parts[k].counters.accepted, alone.counters.accepted);
    EXPECT_EQ(parts[k].counters.rejected_by_reason(), alone.counters.rejected_by_reason());
    for (size_t i = 0; i < alone.estimates.size(); ++i) {
      EXPECT_EQ(parts[k].estimates[i].t_s, alone.estimates[i].t_s);
      EXPECT_EQ(parts[k].estimates[i].valid, alone.estimates[i].valid);
      EXPECT_EQ(parts[k].estimates[i].T_W_C.matrix(), alone.estimates[i].T_W_C.matrix()) << k << " " << i;
      EXPECT_EQ(parts[k].estimates[i].covariance, alone.estimates[i].covariance) << k << " " << i;
    }
  }
}

TEST(EvaluateRun, CountsEveryInvalidEstimateUnderItsStatusAndScoresOnlyTheValidOnes) {
  using Status = fusion::CameraEstimate::Status;
  const std::vector<Status> statuses = {Status::kValid,     Status::kUncertain, Status::kTimedOut,
                                        Status::kUncertain, Status::kValid,     Status::kNotInitialized};
  fusion::FusionRun run;
  Trajectory truth;
  for (size_t i = 0; i < statuses.size(); ++i) {
    fusion::CameraEstimate e;
    e.t_s = static_cast<double>(i);
    e.status = statuses[i];
    e.valid = statuses[i] == Status::kValid;
    e.T_W_C.translation() = Eigen::Vector3d(0.001 * static_cast<double>(i), 0.0, 0.0);  // i mm from the truth
    run.estimates.push_back(e);
    truth.push_back({e.t_s, Pose::Identity()});
  }
  const FusionErrors errors = evaluate_run(run, truth);
  EXPECT_EQ(errors.invalid, 4);
  const std::map<std::string, long> expected = {{"uncertain", 2}, {"timed_out", 1}, {"not_initialized", 1}};
  EXPECT_EQ(errors.invalid_by_status, expected);
  ASSERT_EQ(errors.t_s, (std::vector<double>{0.0, 4.0}));
  EXPECT_NEAR(errors.translation_mean_m, 0.002, 1e-15);  // (0 + 4 mm) / 2
}

}  // namespace
}  // namespace camstick::experiments
