#include "sim/noise.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/geometry/se3.h"

namespace camstick::sim {
namespace {

std::unique_ptr<TrackerNoiseModel> make(const std::string& yaml) {
  io::YamlMap params = io::YamlMap::parse(yaml, "noise.yaml");
  const std::string profile = params.string("profile");
  return NoiseRegistry::builtin().create(profile, params);
}

/// Measures a resting controller at 250 Hz for `duration_s`; nullopt entries are dropouts.
std::vector<std::optional<PoseSample>> run(TrackerNoiseModel& model, double duration_s, std::uint64_t seed = 7) {
  NoiseStreams streams(seed, 1);
  std::vector<std::optional<PoseSample>> out;
  for (long k = 0; k <= static_cast<long>(duration_s * 250); ++k) {
    out.push_back(model.measure(PoseSample{k / 250.0, 1, Pose::Identity(), std::nullopt, true}, streams));
  }
  return out;
}

TEST(NoiseProfiles, UnknownProfileAndUnknownKeyAreRejected) {
  EXPECT_THAT([] { make("profile: lighthouse_v3"); }, ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                                                          "'profile' is 'lighthouse_v3' (expected one of: drift, "
                                                          "dropouts, lighthouse, none, outliers, paper, vive-real)")));
  EXPECT_THAT([] { make("profile: paper\ntranslation_sigma: 0.001"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("unknown key 'translation_sigma'")));
  EXPECT_THROW(make("profile: dropouts\nmean_time_between_s: 5"), InputError);  // missing duration
}

TEST(NoiseProfiles, DropoutsWithholdTheExpectedFraction) {
  auto model = make("profile: dropouts\nmean_time_between_s: 5.0\nmean_duration_s: 1.0");
  const auto samples = run(*model, 2000.0);
  long dropped = 0;
  for (const auto& s : samples) dropped += s ? 0 : 1;
  // Alternating renewal process: fraction d / (b + d) = 1/6. Over N = 2000 / 6 = 333
  // cycles the delta method gives std = sqrt(((1-f)^2 d^2 + f^2 b^2) / N) / (b + d) = 0.011;
  // allow 4 std.
  EXPECT_NEAR(static_cast<double>(dropped) / samples.size(), 1.0 / 6.0, 0.044);
}

TEST(NoiseProfiles, DropoutsKeepTheWhiteNoiseOfDeliveredSamples) {
  auto paper = make("profile: paper");
  auto dropouts = make("profile: dropouts\nmean_time_between_s: 2.0\nmean_duration_s: 0.5");
  const auto a = run(*paper, 20.0), b = run(*dropouts, 20.0);
  long compared = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    if (!b[k]) continue;
    EXPECT_EQ(a[k]->T_W_H.matrix(), b[k]->T_W_H.matrix());
    ++compared;
  }
  EXPECT_GT(compared, 1000);
}

TEST(NoiseProfiles, OutliersOccurAtTheirRateWithTheirSize) {
  auto model = make("profile: outliers\nprobability: 0.01\njump_translation_m: 0.05\njump_rotation_deg: 2.0");
  const auto samples = run(*model, 400.0);  // 100001 samples
  long jumps = 0;
  for (const auto& s : samples) {
    // White noise is 1 mm per axis: |t| > 20 mm happens only for a 50 mm jump.
    if (s->T_W_H.translation().norm() > 0.02) {
      ++jumps;
      EXPECT_NEAR(s->T_W_H.translation().norm(), 0.05, 0.006);
    }
  }
  const double expected = 0.01 * samples.size();
  EXPECT_NEAR(jumps, expected, 4.0 * std::sqrt(expected));  // binomial, 4 sigma
}

TEST(NoiseProfiles, DriftIsARandomWalkOfTheStatedRate) {
  auto model = make(
      "profile: drift\ntranslation_sigma_m: 0\nrotation_sigma_deg: 0\n"
      "translation_walk_m_per_sqrt_s: 0.0002\nrotation_walk_deg_per_sqrt_s: 0.01");
  const auto samples = run(*model, 2000.0);
  // Increments over 2 s windows: variance walk^2 x 2 s per axis. 1000 windows give a
  // relative standard error of sqrt(2/1000) = 4.5 % on a variance estimate (3 axes
  // pooled: 2.6 %); allow 4 standard errors.
  double sum_squares = 0.0;
  long count = 0;
  for (size_t k = 500; k < samples.size(); k += 500) {
    const Eigen::Vector3d step = samples[k]->T_W_H.translation() - samples[k - 500]->T_W_H.translation();
    sum_squares += step.squaredNorm();
    count += 3;
  }
  const double expected = 0.0002 * 0.0002 * 2.0;
  EXPECT_NEAR(sum_squares / count, expected, 4.0 * 0.026 * expected);
}

// vive-real: a stationary Gauss-Markov error per axis of H with the stated sigmas and
// the lag-dt autocorrelation exp(-dt / tau). Over 4000 s at 250 Hz with tau = 0.5 s there
// are about 4000 / (2 tau) = 4000 independent stretches: the variance estimate has a
// relative standard error of about sqrt(2 / 4000) = 2.2 %; allow 4 of them (9 %, 4.5 %
// on a sigma). The autocorrelation estimate at lag 0.1 s has a standard error below
// 0.02 by the same count; allow 0.05.
TEST(NoiseProfiles, ViveRealIsAGaussMarkovErrorWithItsSigmasAndCorrelationTime) {
  auto model = make(
      "profile: vive-real\ntranslation_sigma_m: 0.001\ntilt_sigma_deg: 0.2\nyaw_sigma_deg: 0.05\n"
      "correlation_time_s: 0.5");
  EXPECT_FALSE(model->gaussian().has_value());
  const auto samples = run(*model, 4000.0);
  std::vector<Vector6d> xi;
  for (const auto& s : samples) xi.push_back(se3::log(s->T_W_H));
  const double expected[6] = {0.001, 0.001, 0.001, 0.2 * M_PI / 180, 0.2 * M_PI / 180, 0.05 * M_PI / 180};
  const size_t lag = 25;  // 0.1 s
  for (int axis = 0; axis < 6; ++axis) {
    double sum2 = 0.0, sum_lag = 0.0;
    for (size_t k = 0; k < xi.size(); ++k) {
      sum2 += xi[k][axis] * xi[k][axis];
      if (k + lag < xi.size()) sum_lag += xi[k][axis] * xi[k + lag][axis];
    }
    const double variance = sum2 / xi.size();
    EXPECT_NEAR(std::sqrt(variance), expected[axis], 0.045 * expected[axis]) << axis;
    EXPECT_NEAR(sum_lag / (xi.size() - lag) / variance, std::exp(-0.1 / 0.5), 0.05) << axis;
  }
}

}  // namespace
}  // namespace camstick::sim
