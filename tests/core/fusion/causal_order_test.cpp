// The causal ordering rule (core/fusion/causal_order.h) on hand-made inputs whose order is
// known: a query before the first later event and after every event at or before it; a
// sample the content check refuses is no event; an IMU sample before the pose sample of
// its stamp; the incremental form answers as the whole-input form; and offline `fuse`,
// which follows it, answers a query with the state after exactly the samples up to it.
#include "core/fusion/causal_order.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

PoseSample sample(double t_s, int device, bool valid = true) {
  PoseSample s;
  s.t_s = t_s;
  s.device = device;
  s.valid = valid;
  return s;
}

ImuSample imu_at(double t_s) {
  ImuSample s;
  s.t_s = t_s;
  s.device = 1;
  return s;
}

/// The order visit_in_causal_order gives, as "s<k>", "i<k>", "q<k>".
std::vector<std::string> order_of(const std::vector<PoseSample>& stream, const std::vector<ImuSample>& imu,
                                  const std::vector<double>& queries) {
  std::vector<std::string> order;
  visit_in_causal_order(
      stream, nullptr, imu, queries, [&](size_t k) { order.push_back("s" + std::to_string(k)); },
      [&](size_t i) { order.push_back("i" + std::to_string(i)); },
      [&](size_t q) { order.push_back("q" + std::to_string(q)); });
  return order;
}

TEST(CausalOrder, AQueryGoesBeforeTheFirstLaterSampleAndAfterOneAtItsStamp) {
  const std::vector<PoseSample> stream = {sample(1.0, 1), sample(2.0, 1), sample(3.0, 1)};
  EXPECT_EQ(order_of(stream, {}, {0.5, 2.0, 2.5, 9.0}),
            (std::vector<std::string>{"q0", "s0", "s1", "q1", "q2", "s2", "q3"}));
}

TEST(CausalOrder, ASampleTheContentCheckRefusesIsNoEvent) {
  // Sample 1 is flagged invalid: it carries no time, so the query at 1.5 waits for sample 2.
  const std::vector<PoseSample> stream = {sample(1.0, 1), sample(2.0, 1, false), sample(3.0, 1)};
  EXPECT_EQ(order_of(stream, {}, {1.5}), (std::vector<std::string>{"s0", "s1", "q0", "s2"}));
}

TEST(CausalOrder, AnImuSampleGoesBeforeThePoseSampleOfItsStampAndAQueryAfterIt) {
  const std::vector<PoseSample> stream = {sample(1.0, 1), sample(2.0, 1)};
  EXPECT_EQ(order_of(stream, {imu_at(1.0), imu_at(1.5), imu_at(5.0)}, {1.5}),
            (std::vector<std::string>{"i0", "s0", "i1", "q0", "s1", "i2"}));
}

TEST(CausalOrder, ArrivalOrderIsKeptWhateverTheStamps) {
  // A reordered sample (stamp 1.0 after 2.0) answers nothing it cannot: queries follow the
  // stamps of the events as they arrive.
  const std::vector<PoseSample> stream = {sample(2.0, 1), sample(1.0, 2), sample(3.0, 1)};
  EXPECT_EQ(order_of(stream, {}, {1.5, 2.5}), (std::vector<std::string>{"q0", "s0", "s1", "q1", "s2"}));
}

TEST(CausalOrder, TheIncrementalQueueAnswersAsTheWholeInput) {
  const std::vector<PoseSample> stream = {sample(1.0, 1), sample(2.0, 1, false), sample(3.0, 1), sample(4.0, 2)};
  const std::vector<double> queries = {0.0, 1.0, 2.5, 3.5, 10.0};
  std::vector<std::string> live;
  CausalQueries pending;
  for (const double t : queries) pending.add(t);
  for (size_t k = 0; k < stream.size(); ++k) {
    pending.before_sample(stream[k], nullptr, [&](size_t q) { live.push_back("q" + std::to_string(q)); });
    live.push_back("s" + std::to_string(k));
  }
  pending.finish([&](size_t q) { live.push_back("q" + std::to_string(q)); });
  EXPECT_EQ(live, order_of(stream, {}, queries));
  EXPECT_EQ(pending.waiting(), 0u);
}

// The smoother's checkpoints resume a walk from a position it reached (rts_smoother.h):
// from each, the rest of the order is the rest of the whole walk's.
TEST(CausalOrder, AWalkResumedFromAPositionItReachedVisitsTheRest) {
  const std::vector<PoseSample> stream = {sample(1.0, 1), sample(2.0, 1, false), sample(2.0, 2), sample(1.5, 1),
                                          sample(3.0, 2)};
  const std::vector<ImuSample> imu = {imu_at(0.5), imu_at(2.0), imu_at(2.5), imu_at(7.0)};
  const std::vector<double> queries = {0.0, 1.0, 2.0, 2.0, 2.5, 9.0};
  const auto name = [](const CausalWalk::Step& step) {
    const char* kind = step.event == CausalWalk::Event::kSample ? "s"
                       : step.event == CausalWalk::Event::kImu  ? "i"
                                                                : "q";
    return kind + std::to_string(step.index);
  };
  std::vector<std::string> whole;
  std::vector<CausalPosition> positions;
  CausalWalk walk(stream, nullptr, imu, queries);
  for (;;) {
    positions.push_back(walk.position());
    const CausalWalk::Step step = walk.next();
    if (step.event == CausalWalk::Event::kEnd) break;
    whole.push_back(name(step));
  }
  EXPECT_EQ(whole, order_of(stream, imu, queries));
  ASSERT_EQ(whole.size(), stream.size() + imu.size() + queries.size());
  for (size_t start = 0; start < positions.size(); ++start) {
    std::vector<std::string> rest;
    CausalWalk resumed(stream, nullptr, imu, queries, positions[start]);
    for (CausalWalk::Step step = resumed.next(); step.event != CausalWalk::Event::kEnd; step = resumed.next()) {
      rest.push_back(name(step));
    }
    EXPECT_EQ(rest, std::vector<std::string>(whole.begin() + static_cast<long>(start), whole.end())) << start;
  }
}

TEST(CausalOrder, QueriesAddedLaterKeepTheirNumbers) {
  CausalQueries pending;
  std::vector<size_t> answered;
  const auto answer = [&](size_t q) { answered.push_back(q); };
  pending.add(1.0);
  pending.before_imu(2.0, answer);  // answers query 0, and forgets what it answered
  pending.add(3.0);
  pending.add(4.0);
  pending.before_imu(3.5, answer);
  EXPECT_EQ(pending.waiting(), 1u);
  pending.finish(answer);
  EXPECT_EQ(answered, (std::vector<size_t>{0, 1, 2}));
}

// Offline fuse follows the rule: the answer at a query equals the estimate at that time
// of a run over only the samples stamped at or before it.
TEST(CausalOrder, FuseAnswersWithTheSamplesUpToTheQueryOnly) {
  const sim::Scenario scenario = testing::paper_square(3.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const std::vector<PoseSample> stream = d.measured.pose_stream();
  const FusionOptions options = scenario.fusion_options;
  const double t_query = 1.5 + 0.5 * (stream[1].t_s - stream[0].t_s);  // between two tracking stamps
  const FusionRun all = fuse(stream, {t_query}, d.T_H1_C, d.T_H2_C, options, kBestFilter);
  std::vector<PoseSample> up_to;
  for (const PoseSample& s : stream) {
    if (s.t_s <= t_query) up_to.push_back(s);
  }
  const FusionRun cut = fuse(up_to, {t_query}, d.T_H1_C, d.T_H2_C, options, kBestFilter);
  ASSERT_TRUE(all.estimates.at(0).valid);
  EXPECT_TRUE(all.estimates[0].T_W_C.isApprox(cut.estimates.at(0).T_W_C, 0.0));
  EXPECT_EQ(all.estimates[0].covariance, cut.estimates[0].covariance);
}

}  // namespace
}  // namespace camstick::fusion
