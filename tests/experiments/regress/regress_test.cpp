#include "experiments/regress/regress_baseline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick::experiments::regress {
namespace {

using ::testing::HasSubstr;

Baseline baseline_with(double mean, double std) {
  Baseline b;
  b.accuracy.seeds = 3;
  Quantity q;
  q.unit = "mm";
  q.mean = mean;
  q.std = std;
  q.values = {mean - std, mean, mean + std};
  b.accuracy.quantities["C.fusion_mm"] = q;
  return b;
}

AccuracyResult now_with(double mean) {
  AccuracyResult a;
  a.seeds = 3;
  Quantity q;
  q.unit = "mm";
  q.mean = mean;
  a.quantities["C.fusion_mm"] = q;
  return a;
}

TEST(RegressBaseline, VerdictFlipsAtThreeStandardErrorsOfTheSeedSpread) {
  // s = 0.3 mm over 3 seeds: tolerance 3 * 0.3 * sqrt(2/3) = 0.735 mm.
  const Baseline b = baseline_with(2.0, 0.3);
  const double tolerance = 3.0 * 0.3 * std::sqrt(2.0 / 3.0);
  EXPECT_EQ(compare(b, now_with(2.0 + 0.99 * tolerance), std::nullopt).rows[0].verdict, "ok");
  EXPECT_EQ(compare(b, now_with(2.0 + 1.01 * tolerance), std::nullopt).rows[0].verdict, "REGRESSION");
  EXPECT_EQ(compare(b, now_with(2.0 - 1.01 * tolerance), std::nullopt).rows[0].verdict, "improved");
  // A quantity that does not vary over the seeds still gets 1 % of its mean.
  EXPECT_EQ(compare(baseline_with(2.0, 0.0), now_with(2.019), std::nullopt).rows[0].verdict, "ok");
  EXPECT_EQ(compare(baseline_with(2.0, 0.0), now_with(2.021), std::nullopt).regressions, 1);
}

TEST(RegressBaseline, SpeedIsARatioToTheReference) {
  Baseline b = baseline_with(1.0, 0.1);
  SpeedResult base;
  base.reference = kReferenceBenchmark;
  base.ratio["BM_X"] = 10.0;
  b.speed = base;
  SpeedResult now = base;
  now.ratio["BM_X"] = 11.4;  // +14 %: within the 15 % tolerance
  EXPECT_EQ(compare(b, now_with(1.0), now).regressions, 0);
  now.ratio["BM_X"] = 11.6;
  EXPECT_EQ(compare(b, now_with(1.0), now).regressions, 1);
}

TEST(RegressSpeed, EachBenchmarksTimeIsItsFastestRepetitionAndAggregatesAreIgnored) {
  // Interleaved repetitions as Google Benchmark writes them: a slow phase hit the second
  // repetition of BM_ReferenceWorkload and the first of BM_X; the aggregates' mean would differ.
  const std::string json = R"({"benchmarks": [
    {"name": "BM_X", "run_name": "BM_X", "run_type": "iteration", "cpu_time": 3.0, "time_unit": "us"},
    {"name": "BM_ReferenceWorkload", "run_name": "BM_ReferenceWorkload", "run_type": "iteration",
     "cpu_time": 100.0, "time_unit": "ns"},
    {"name": "BM_ReferenceWorkload", "run_name": "BM_ReferenceWorkload", "run_type": "iteration",
     "cpu_time": 170.0, "time_unit": "ns"},
    {"name": "BM_X", "run_name": "BM_X", "run_type": "iteration", "cpu_time": 2.0, "time_unit": "us"},
    {"name": "BM_X_mean", "run_name": "BM_X", "run_type": "aggregate", "aggregate_name": "mean",
     "cpu_time": 2.5, "time_unit": "us"},
    {"name": "BM_X_stddev", "run_name": "BM_X", "run_type": "aggregate", "aggregate_name": "stddev",
     "cpu_time": 0.1, "time_unit": "us"}]})";
  const SpeedResult r = speed_from_benchmark_json(json, "test");
  EXPECT_DOUBLE_EQ(r.reference_ns, 100.0);
  EXPECT_DOUBLE_EQ(r.ns.at("BM_X"), 2000.0);
  EXPECT_DOUBLE_EQ(r.ratio.at("BM_X"), 20.0);
  EXPECT_EQ(r.ratio.size(), 1u);
  // Without repetitions (one entry per benchmark, no run_name) the same reading holds.
  const SpeedResult single = speed_from_benchmark_json(
      R"({"benchmarks": [{"name": "BM_ReferenceWorkload", "cpu_time": 2.0, "time_unit": "ms"},
                         {"name": "BM_X", "cpu_time": 1.0, "time_unit": "ms"}]})",
      "test");
  EXPECT_DOUBLE_EQ(single.ratio.at("BM_X"), 0.5);
  EXPECT_THROW(speed_from_benchmark_json(R"({"benchmarks": []})", "test"), std::runtime_error);
  // A failed repetition (time 0) is an error, not the fastest one.
  EXPECT_THROW(speed_from_benchmark_json(
                   R"({"benchmarks": [{"name": "BM_ReferenceWorkload", "cpu_time": 2.0, "time_unit": "ms"},
                                      {"name": "BM_X", "cpu_time": 0.0, "time_unit": "ms", "error_occurred": true,
                                       "error_message": "no data"}]})",
                   "test"),
               std::runtime_error);
}

TEST(RegressBaseline, RoundTripAndForeignSchema) {
  const testing::TempDir dir;
  const std::string path = (dir.path() / "b.json").string();
  write_baseline(path, baseline_with(2.0, 0.3));
  EXPECT_DOUBLE_EQ(read_baseline(path).accuracy.quantities.at("C.fusion_mm").std, 0.3);
  io::write_file_atomically(path, "{\"schema\": \"camstick-regress/0\", \"accuracy\": {}}\n");
  EXPECT_THROW(read_baseline(path), InputError);
}

TEST(RegressCommand, UnchangedTreePassesAndAnInjectedRegressionFails) {
  const auto unchanged = testing::run_camstick("regress --no-speed");
  EXPECT_EQ(unchanged.exit_code, 0) << unchanged.output;
  EXPECT_THAT(unchanged.output, HasSubstr("no regression"));
  // Ten times less ESKF process noise than paper_square's: E4 says the error rises by up to
  // 40 %, far beyond the seeds' spread.
  const auto injected = testing::run_camstick(
      "regress --no-speed --set fusion.eskf.jerk_psd_m2_s5=3e-6 --set "
      "fusion.eskf.angular_acceleration_psd_rad2_s3=1e-6");
  EXPECT_EQ(injected.exit_code, 1) << injected.output;
  EXPECT_THAT(injected.output, ::testing::ContainsRegex("E1_E3_E4.fusion_mm .* REGRESSION"));
}

TEST(RegressCommand, BadBaselineExitsTwoWithOneLine) {
  const testing::TempDir dir;
  const std::string path = (dir.path() / "b.json").string();
  io::write_file_atomically(path, "{\"schema\": \"another/2\"}\n");
  const auto r = testing::run_camstick("regress --no-speed --baseline " + path);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("key 'schema' is 'another/2'"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

}  // namespace
}  // namespace camstick::experiments::regress
