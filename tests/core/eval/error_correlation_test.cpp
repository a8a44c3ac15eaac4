// The tracker error's correlation time and white fraction (core/eval/error_correlation.h)
// against a process of known parameters, a white one, and the simulator's trackers seen
// through the rigidity series, as `camstick evaluate` sees a recording. Tolerances: 3.5
// standard errors; the estimate's relative standard error on tau, measured over 8 seeds
// at T = 600 s and 2400 s, is about sqrt(10 tau / T) for a series of length T (the lags'
// autocorrelations are themselves correlated: more than the sqrt(2 tau / T) of one), and
// 0.015 on f at T = 600 s.
#include "core/eval/error_correlation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/eval/rigidity.h"
#include "core/fusion/fusion_yaml.h"
#include "sim/simulator.h"

namespace camstick {
namespace {

/// A stationary Gauss-Markov process of `tau_s` plus white noise, `white_fraction` of the
/// unit variance, sampled every dt_s for duration_s (exact discretisation).
std::pair<std::vector<double>, std::vector<double>> gauss_markov_plus_white(double tau_s, double white_fraction,
                                                                            double dt_s, double duration_s,
                                                                            unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  const double a = tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 0.0;
  const double sigma_gm = std::sqrt(1.0 - white_fraction), sigma_w = std::sqrt(white_fraction);
  double gm = sigma_gm * n01(rng);
  std::vector<double> t, v;
  for (double time = 0.0; time < duration_s; time += dt_s) {
    t.push_back(time);
    v.push_back(gm + sigma_w * n01(rng));
    gm = a * gm + sigma_gm * std::sqrt(1.0 - a * a) * n01(rng);
  }
  return {t, v};
}

TEST(ErrorCorrelation, RecoversTheCorrelationTimeAndWhiteFractionOfAKnownProcess) {
  const double tau = 0.5, f = 0.2, T = 600.0;
  const auto [t, v] = gauss_markov_plus_white(tau, f, 0.004, T, 7);
  const ErrorCorrelation c = error_correlation(t, v);
  const double se = std::sqrt(10.0 * tau / T);  // relative
  EXPECT_NEAR(c.correlation_time_s, tau, 3.5 * se * tau);
  EXPECT_NEAR(c.white_fraction, f, 3.5 * 0.015);
  EXPECT_NEAR(c.sample_interval_s, 0.004, 1e-12);
  EXPECT_GE(c.lags_fitted, kMinLags);
}

TEST(ErrorCorrelation, CallsAWhiteErrorWhite) {
  const auto [t, v] = gauss_markov_plus_white(0.0, 1.0, 0.004, 60.0, 8);
  const ErrorCorrelation c = error_correlation(t, v);
  EXPECT_EQ(c.correlation_time_s, 0.0);
  EXPECT_EQ(c.white_fraction, 1.0);
  EXPECT_LT(std::abs(c.lag1_autocorrelation), kFitFloor);
  // Too short a series says nothing either.
  EXPECT_EQ(error_correlation({0.0, 1.0}, {1.0, 2.0}).correlation_time_s, 0.0);
}

/// The estimate from the rigidity distance of each dataset of `file` (their mean).
ErrorCorrelation from_rigidity(const std::string& file, int datasets) {
  const sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/" + file);
  ErrorCorrelation mean;
  mean.correlation_time_s = mean.white_fraction = 0.0;
  for (int k = 1; k <= datasets; ++k) {
    const sim::SimulatedDataset d = sim::simulate(scenario, k, sim::ImuStreams::kSkip);
    const RigiditySeries r = rigidity_series(d.measured.controller_1, d.measured.controller_2, 0.006);
    const ErrorCorrelation c = error_correlation(r.t_s, r.distance_m);
    mean.correlation_time_s += c.correlation_time_s / datasets;
    mean.white_fraction += c.white_fraction / datasets;
  }
  return mean;
}

TEST(ErrorCorrelation, FindsTheVivesCorrelationTimeInTheRigiditySeries) {
  const sim::Scenario scenario =
      sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/vive_real_square.yaml");
  // The fusion section carries the tracker's fitted value (E9 checks they agree).
  const double tau = scenario.fusion_options.controller_noise.correlation_time_s;
  const ErrorCorrelation c = from_rigidity("vive_real_square.yaml", 5);
  // Five datasets of 112-138 s: the mean's standard error is sqrt(10 tau / 112 s) / sqrt(5).
  const double se = std::sqrt(10.0 * tau / 112.0) / std::sqrt(5.0);
  EXPECT_NEAR(c.correlation_time_s, tau, 3.5 * se * tau);
  EXPECT_LT(c.white_fraction, 3.5 * 0.015 * std::sqrt(600.0 / 112.0 / 5.0));  // the simulated error has no white part
  EXPECT_EQ(from_rigidity("paper_square.yaml", 1).correlation_time_s, 0.0) << "the paper's noise is white";
}

}  // namespace
}  // namespace camstick
