#include "core/eval/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/stream/trajectory_lookup.h"
#include "core/geometry/se3.h"

namespace camstick {
namespace {

TEST(Statistics, KnownValues) {
  const Statistics s = compute_statistics({1.0, 2.0, 3.0, 4.0, 10.0});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(50.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.max_deviation, 6.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(130.0 / 5.0));
  EXPECT_EQ(compute_statistics({}).count, 0);
  EXPECT_THROW(compute_statistics({1.0, std::nan("")}), std::invalid_argument);
}

TEST(Statistics, ExpectedMaximumMatchesSimulation) {
  // Monte Carlo over 400 runs of n draws: the mean of the maxima has a standard error
  // of about 0.4 sigma / sqrt(400) = 0.02 sigma; allow 4 standard errors.
  std::mt19937_64 rng(51);
  std::normal_distribution<double> n01;
  for (long n : {10L, 1000L}) {
    double sum = 0.0;
    for (int run = 0; run < 400; ++run) {
      double m = 0.0;
      for (long i = 0; i < n; ++i) m = std::max(m, std::abs(n01(rng)));
      sum += m;
    }
    EXPECT_NEAR(expected_max_abs_gaussian(n, 1.0), sum / 400.0, 0.08) << n;
  }
  EXPECT_NEAR(expected_max_abs_gaussian(1, 2.0), 2.0 * std::sqrt(2.0 / M_PI), 1e-6);
}

TEST(TrajectoryLookup, InterpolatesAndNamesWhyItCannot) {
  Vector6d xi;
  xi << 0.1, 0.2, 0.0, 0.0, 0.0, 0.2;
  Trajectory t = {{0.0, Pose::Identity()}, {0.004, se3::exp(xi)}, {1.0, Pose::Identity()}};
  const Lookup mid = pose_at(t, 0.001, 0.01);
  ASSERT_TRUE(mid.ok());
  EXPECT_NEAR(mid.T.translation().x(), 0.25 * se3::exp(xi).translation().x(), 1e-12);
  EXPECT_DOUBLE_EQ(mid.alpha, 0.25);
  EXPECT_EQ(pose_at(t, 0.5, 0.01).status, LookupStatus::kGap);
  EXPECT_EQ(pose_at(t, -1.0, 0.01).status, LookupStatus::kMissing);
  EXPECT_EQ(pose_at(t, 2.0, 0.01).status, LookupStatus::kMissing);
  EXPECT_TRUE(pose_at(t, 1.0, 0.01).ok());  // an exact stamp needs no neighbour
  t[1].pose.translation().x() = std::nan("");
  EXPECT_EQ(pose_at(t, 0.002, 0.01).status, LookupStatus::kNonFinite);
  EXPECT_EQ(to_string(LookupStatus::kGap), "tracking_gap");
}

}  // namespace
}  // namespace camstick
