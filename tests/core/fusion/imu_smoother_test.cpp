// The RTS smoother over the IMU-aided filters (rts_smoother.h, imu_smoother.cpp) on
// short paper_square runs with both controllers' IMUs: at the last stamp it is the
// forward filter; elsewhere its error is below the causal filter's and its NEES is
// chi-square over seeds.
#include <gtest/gtest.h>

#include <cmath>

#include "core/fusion/consistency.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/rts_smoother.h"
#include "core/geometry/se3.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

using testing::paper_square;
using testing::stamps_of;

/// vive_real_square.yaml shortened: a tracker error correlated in time, as imu-eskf-gm needs.
sim::Scenario vive_real(double duration_s) {
  sim::Scenario s = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/vive_real_square.yaml");
  for (double& d : s.durations_s) d = std::min(d, duration_s);
  return s;
}

void expect_equal_at_the_last_stamp(const sim::Scenario& scenario, const std::string& filter) {
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const std::vector<double> stamps = stamps_of(d.truth_camera);
  const auto stream = d.measured.pose_stream();
  const auto imu = d.measured.imu_stream();
  const FusionRun causal = fuse(stream, imu, stamps, d.T_H1_C, d.T_H2_C, scenario.fusion_options, filter);
  const FusionRun smoothed = smooth(stream, imu, stamps, d.T_H1_C, d.T_H2_C, scenario.fusion_options, filter);
  EXPECT_EQ(smoothed.filter, smoother_name(filter));
  EXPECT_EQ(smoothed.imu_received, static_cast<long>(imu.size()));
  EXPECT_EQ(smoothed.imu_not_used, causal.imu_not_used);
  EXPECT_EQ(smoothed.counters.accepted, causal.counters.accepted);
  const CameraEstimate& f = causal.estimates.back();
  const CameraEstimate& s = smoothed.estimates.back();
  ASSERT_TRUE(f.valid && s.valid);
  // Nothing comes after the last stamp: the backward pass starts from the filter's own
  // state there (the same arithmetic, so only rounding may differ).
  EXPECT_LT(se3::log(f.T_W_C.inverse() * s.T_W_C).norm(), 1e-12) << filter;
  EXPECT_LT((f.covariance - s.covariance).norm(), 1e-12 * f.covariance.norm()) << filter;
  // A second before it, the future has reduced the covariance.
  const size_t earlier = causal.estimates.size() - 251;
  const double smoothed_trace = smoothed.estimates[earlier].covariance.topLeftCorner<3, 3>().trace();
  const double causal_trace = causal.estimates[earlier].covariance.topLeftCorner<3, 3>().trace();
  EXPECT_LT(smoothed_trace, causal_trace) << filter;
}

TEST(ImuSmoother, EqualsTheForwardFilterAtTheLastStamp) {
  expect_equal_at_the_last_stamp(paper_square(8.0), "imu-eskf");
  // imu-eskf-gm: with each controller's error states, restarted at its first sample.
  expect_equal_at_the_last_stamp(vive_real(8.0), "imu-eskf-gm");
}

TEST(ImuSmoother, IsOneOfTheSmoothableFilters) {
  const std::vector<std::string> names = smoothable_filters();
  for (const char* filter : {"imu-eskf", "imu-eskf-gm"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), filter), names.end()) << filter;
    EXPECT_EQ(Estimator::parse(smoother_name(filter)).filter, filter);
  }
}

struct SeedResult {
  double filter_mm = 0, smoother_mm = 0;
  std::vector<double> nees;  ///< the smoother's, every kSpacing_s after the burn-in
};

constexpr double kBurnIn_s = 5.0;
constexpr double kSpacing_s = 2.0;

SeedResult run_seed(const sim::Scenario& scenario, int index) {
  const sim::SimulatedDataset d = sim::simulate(scenario, index);
  const std::vector<double> stamps = stamps_of(d.truth_camera);
  const auto stream = d.measured.pose_stream();
  const auto imu = d.measured.imu_stream();
  const FusionOptions& o = scenario.fusion_options;
  const FusionRun causal = fuse(stream, imu, stamps, d.T_H1_C, d.T_H2_C, o, "imu-eskf");
  const FusionRun smoothed = smooth(stream, imu, stamps, d.T_H1_C, d.T_H2_C, o, "imu-eskf");
  SeedResult r;
  long n = 0;
  double next_nees_s = kBurnIn_s;
  for (size_t k = 0; k < stamps.size(); ++k) {
    if (stamps[k] < kBurnIn_s) continue;
    EXPECT_TRUE(causal.estimates[k].valid && smoothed.estimates[k].valid) << stamps[k];
    const Pose& truth = d.truth_camera[k].pose;
    r.filter_mm += 1e3 * pose_error(truth, causal.estimates[k].T_W_C).translation_m;
    r.smoother_mm += 1e3 * pose_error(truth, smoothed.estimates[k].T_W_C).translation_m;
    ++n;
    if (stamps[k] >= next_nees_s) {
      r.nees.push_back(pose_nees(smoothed.estimates[k], truth));
      next_nees_s = stamps[k] + kSpacing_s;
    }
  }
  r.filter_mm /= n;
  r.smoother_mm /= n;
  return r;
}

// Dataset 1 of paper_square under six seeds, 25 s each (its consumer IMUs, its fusion options untouched).
// Error: the paired differences filter - smoother per dataset, whose mean must exceed
// three standard errors of their spread (a one-sided test at about 99 %, from the runs
// themselves). NEES: 6 x 11 values 2 s apart (beyond the smoothing's correlation time
// of a few tenths of a second at these noises), their mean within the 99 % chi-square
// bounds of 66 independent chi-square(6) values.
TEST(ImuSmoother, BeatsTheCausalFilterAndIsConsistentOverSeeds) {
  constexpr int kSeeds = 6;
  std::vector<double> differences, nees;
  for (int index = 1; index <= kSeeds; ++index) {
    sim::Scenario scenario = paper_square(25.0);
    scenario.seed += static_cast<std::uint64_t>(index);  // dataset 1 of six scenario seeds
    const SeedResult r = run_seed(scenario, 1);
    differences.push_back(r.filter_mm - r.smoother_mm);
    nees.insert(nees.end(), r.nees.begin(), r.nees.end());
    std::printf("dataset %d: imu-eskf %.4f mm, rts-imu-eskf %.4f mm\n", index, r.filter_mm, r.smoother_mm);
  }
  const double mean = testing::mean_of(differences);
  double var = 0;
  for (double x : differences) var += (x - mean) * (x - mean);
  const double standard_error = std::sqrt(var / (kSeeds - 1) / kSeeds);
  EXPECT_GT(mean, 3.0 * standard_error) << "mean improvement " << mean << " mm, standard error " << standard_error;
  double nees_mean = testing::mean_of(nees);
  const MeanBounds b = chi_square_mean_bounds(6.0, static_cast<long>(nees.size()), 0.99);
  std::printf("rts-imu-eskf NEES %.3f over %zu values, 99 %% bounds [%.3f, %.3f]\n", nees_mean, nees.size(), b.lower,
              b.upper);
  EXPECT_GE(nees_mean, b.lower);
  EXPECT_LE(nees_mean, b.upper);
}

}  // namespace
}  // namespace camstick::fusion
