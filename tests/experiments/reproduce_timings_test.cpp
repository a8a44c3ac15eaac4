// The reproduce run's times: the ETA weighs the experiments by the last run's times, the
// file round-trips, a run with --only keeps the times of the experiments it did not run.
#include "experiments/reproduce_timings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/atomic_file.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick::experiments {
namespace {

TEST(WeightedEta, WeighsByTheLastRunAndTheMeanOfItForAnUnknownExperiment) {
  ReproduceTimings previous;
  previous.experiments["A"] = {10.0, "c", "x"};
  previous.experiments["B"] = {30.0, "c", "x"};
  WeightedEta eta({"A", "B", "C"}, previous, 1);  // C unknown: the mean, 20 s
  EXPECT_TRUE(eta.weighted());
  eta.started("A", 0.0);
  // A took 5 s of its 10: this run goes at half the pace, so B and C take 15 + 10 s.
  EXPECT_DOUBLE_EQ(eta.finished("A", 5.0), 25.0);
  eta.started("B", 5.0);
  EXPECT_DOUBLE_EQ(eta.finished("B", 20.0), 10.0);  // 20 s for 40 expected: C's 20 at 0.5
  eta.started("C", 20.0);
  EXPECT_DOUBLE_EQ(eta.finished("C", 30.0), 0.0);
}

// Two threads: a long experiment runs beside the short ones from the start. The ETA is
// its rest, not the short ones' pace times what is left (which E2R made wrong by minutes).
TEST(WeightedEta, ALongExperimentBesideTheOthersSetsTheEta) {
  ReproduceTimings previous;
  previous.experiments["A"] = {10.0, "c", "x"};
  previous.experiments["L"] = {100.0, "c", "x"};
  previous.experiments["B"] = {10.0, "c", "x"};
  WeightedEta eta({"A", "L", "B"}, previous, 2);
  eta.started("A", 0.0);
  eta.started("L", 0.0);
  EXPECT_DOUBLE_EQ(eta.finished("A", 10.0), 90.0);  // B (10 s) fits on A's thread meanwhile
  eta.started("B", 10.0);
  EXPECT_DOUBLE_EQ(eta.finished("B", 20.0), 80.0);
}

TEST(WeightedEta, WithoutEarlierTimesEveryExperimentTakesAsLongAsTheFinishedOnes) {
  WeightedEta eta({"A", "B", "C", "D"}, ReproduceTimings{}, 1);
  EXPECT_FALSE(eta.weighted());
  eta.started("B", 0.0);
  EXPECT_DOUBLE_EQ(eta.finished("B", 8.0), 24.0);
}

TEST(ReproduceTimings, RoundTripsAndAFileThatDoesNotParseIsNamedAndIgnored) {
  const testing::TempDir dir;
  std::string problem;
  EXPECT_TRUE(ReproduceTimings::load(dir.path(), problem).experiments.empty());
  EXPECT_TRUE(problem.empty());
  ReproduceTimings t;
  t.command = "camstick reproduce --out results";
  t.commit = "abc";
  t.jobs = 2;
  t.wall_s = 12.5;
  t.experiments["E1"] = {5.26, t.command, t.commit};
  t.experiments["E2"] = {7.0, "camstick reproduce --only E2", "def"};
  io::write_file_atomically(dir.path() / "timings.json", t.json());
  const ReproduceTimings back = ReproduceTimings::load(dir.path(), problem);
  EXPECT_TRUE(problem.empty()) << problem;
  EXPECT_EQ(back.json(), t.json());
  EXPECT_THAT(t.markdown(), ::testing::HasSubstr("| E1 | 5.3 | this run |"));
  EXPECT_THAT(t.markdown(), ::testing::HasSubstr("| E2 | 7.0 | `camstick reproduce --only E2` at `def` |"));
  io::write_file_atomically(dir.path() / "timings.json", "{\"command\": 3}");
  EXPECT_TRUE(ReproduceTimings::load(dir.path(), problem).experiments.empty());
  EXPECT_THAT(problem, ::testing::HasSubstr("timings.json"));
}

TEST(ReproduceTimings, ARunWithOnlyKeepsTheTimesOfTheOthers) {
  const testing::TempDir dir;
  const std::string out = dir.path().string();
  const std::string common = " --max-duration 4 --max-datasets 1 --no-figures --quiet --out " + out;
  ASSERT_EQ(testing::run_camstick("reproduce --only E1,E3" + common).exit_code, 0);
  std::string problem;
  const ReproduceTimings first = ReproduceTimings::load(out, problem);
  ASSERT_EQ(first.experiments.size(), 2u);
  ASSERT_EQ(testing::run_camstick("reproduce --only E3" + common).exit_code, 0);
  const ReproduceTimings second = ReproduceTimings::load(out, problem);
  ASSERT_EQ(second.experiments.size(), 2u);
  // E1 is the first run's, to the bit; E3 was measured again by the second run.
  EXPECT_EQ(second.experiments.at("E1").seconds, first.experiments.at("E1").seconds);
  EXPECT_THAT(second.experiments.at("E1").command, ::testing::HasSubstr("--only E1,E3"));
  EXPECT_THAT(second.experiments.at("E3").command, ::testing::HasSubstr("--only E3 "));
  EXPECT_THAT(io::read_file(out + "/timings.md"), ::testing::HasSubstr("| E3 |"));
}

}  // namespace
}  // namespace camstick::experiments
