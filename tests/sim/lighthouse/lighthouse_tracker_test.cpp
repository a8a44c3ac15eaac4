// The lighthouse tracker profile end to end on short runs of lighthouse_square: its bad
// inputs (a base station that sees nothing, an unknown body) and dropouts from geometry
// (a hand over both controllers): the fusion is invalid after the timeout.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/fusion/consistency.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/fusion_yaml.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/streaming_fusion.h"
#include "core/geometry/se3.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/support/scenario_text.h"

namespace camstick::sim {
namespace {

using camstick::testing::replaced;
using camstick::testing::scenario_text;

Scenario short_run(double duration_s, const std::string& covers = "") {
  std::string text = scenario_text("lighthouse_square.yaml");
  text = replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [" + std::to_string(duration_s) + "]");
  text = replaced(text, "count: 5", "count: 1");
  if (!covers.empty()) text = replaced(text, "  base_stations:\n", "  covers: " + covers + "\n  base_stations:\n");
  return parse_scenario(text, "lighthouse_square.yaml");
}

struct FusedRun {
  std::vector<fusion::CameraEstimate> estimates;
  std::vector<Pose> truth;
};

FusedRun fuse(const SimulatedDataset& d, const Scenario& s, const std::string& filter) {
  const fusion::FusionOptions options = s.fusion_options;
  fusion::StreamingFusion f(fusion::make_filter(filter, options), d.T_H1_C, d.T_H2_C, options);
  FusedRun out;
  const std::vector<PoseSample> delivered = d.delivered_samples();
  size_t next = 0;
  const std::vector<ImuSample>& imu = d.measured.imu.at(1);
  size_t next_imu = 0;
  for (size_t k = 0; k < d.truth_camera.size(); ++k) {
    const double t = d.truth_camera[k].t_s;
    while (next_imu < imu.size() && imu[next_imu].t_s <= t) f.push(imu[next_imu++]);
    while (next < delivered.size() && delivered[next].t_s <= t) f.push(delivered[next++]);
    out.estimates.push_back(f.estimate(t));
    out.truth.push_back(d.truth_camera[k].pose);
  }
  return out;
}

TEST(LighthouseTracker, BaseStationThatSeesNothingIsAnInputErrorNamingIt) {
  std::string text = scenario_text("lighthouse_square.yaml");
  text = replaced(text, "count: 5", "count: 1");
  text = replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [2]");
  text = replaced(text, "{name: lighthouse_2, position_W: [2.1, -1.6, 2.3], look_at_W: [0.0, 0.0, 1.0]",
                  "{name: lighthouse_2, position_W: [2.1, -1.6, 2.3], look_at_W: [6.0, -4.0, 2.0]");
  const Scenario s = parse_scenario(text, "s.yaml");
  try {
    simulate(s, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("base station 'lighthouse_2' sees no diode"), std::string::npos) << e.what();
  }
}

TEST(LighthouseTracker, UnknownBodyInTheWorldIsAnInputErrorAtLoad) {
  std::string text = scenario_text("lighthouse_square.yaml");
  text = replaced(text, "  base_stations:\n", "  table: {size_m: [1, 1, 1]}\n  base_stations:\n");
  try {
    parse_scenario(text, "s.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown body 'world.table'"), std::string::npos) << e.what();
  }
}

TEST(LighthouseTracker, LossOfBothControllersIsInvalidAfterTheTimeout) {
  const Scenario s =
      short_run(6.0, "[{controller: 1, from_s: 3.0, to_s: 5.0}, {controller: 2, from_s: 3.0, to_s: 5.0}]");
  const SimulatedDataset d = simulate(s, 1);
  const fusion::FusionOptions options = s.fusion_options;
  const FusedRun run = fuse(d, s, "eskf");
  // The trackers keep delivering IMU poses for lost_after_s (0.5 s) after the last fix,
  // then stop; the fusion is invalid from timeout_s after the last accepted sample.
  for (const fusion::CameraEstimate& e : run.estimates) {
    if (e.t_s > 3.0 + 0.5 + options.timeout_s + 0.05 && e.t_s < 5.0) {  // braces: gtest macros are if-else
      EXPECT_FALSE(e.valid) << e.t_s;
      EXPECT_EQ(e.status, fusion::CameraEstimate::Status::kTimedOut) << e.t_s;
    }
    if (e.t_s > 1.0 && e.t_s < 3.0) {
      EXPECT_TRUE(e.valid) << e.t_s;
    }
  }
}

/// NEES of one controller's delivered poses against its truth (consistency.h: samples
/// 1 s apart after a 2 s burn-in, 95 % bounds of the mean).
fusion::NeesSummary controller_nees(const SimulatedDataset& d, int device) {
  const Trajectory& truth = device == 1 ? d.truth_controller_1 : d.truth_controller_2;
  std::vector<double> t, nees;
  size_t k = 0;
  for (const PoseSample& s : d.delivered_samples()) {
    if (s.device != device || !s.covariance) continue;
    while (k < truth.size() && truth[k].t_s < s.t_s) ++k;
    if (k == truth.size() || truth[k].t_s != s.t_s) continue;
    fusion::CameraEstimate e;
    e.t_s = s.t_s;
    e.T_W_C = s.T_W_H;
    e.covariance = *s.covariance;
    e.valid = true;
    t.push_back(s.t_s);
    nees.push_back(fusion::pose_nees(e, truth[k].pose));
  }
  return fusion::summarize_nees(t, nees, 2.0, 1.0);
}

// The tracker's covariance is what the fusion trusts: its NEES against the truth must be
// chi-square(6), both controllers, while both are in view (30 s of the square).
TEST(LighthouseTracker, CovarianceIsHonestAgainstTheTruth) {
  const Scenario s = short_run(30.0);
  const SimulatedDataset d = simulate(s, 1);
  for (int device = 1; device <= 2; ++device) {
    const fusion::NeesSummary n = controller_nees(d, device);
    ASSERT_GE(n.samples, 25) << device;
    EXPECT_TRUE(n.within) << "controller " << device << ": mean NEES " << n.mean << " outside [" << n.bounds.lower
                          << ", " << n.bounds.upper << "] over " << n.samples << " samples";
  }
}

/// The statistical inefficiency 1 + 2 sum_k rho_k of a series (lags until rho first
/// drops below 0.05, at most max_lag): how many samples carry one independent error.
double statistical_inefficiency(const std::vector<double>& x, int max_lag) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  const auto autocovariance = [&](int lag) {
    double sum = 0.0;
    for (size_t k = 0; k + lag < x.size(); ++k) sum += (x[k] - mean) * (x[k + lag] - mean);
    return sum / static_cast<double>(x.size());
  };
  const double variance = autocovariance(0);
  double g = 1.0;
  for (int lag = 1; lag <= max_lag; ++lag) {
    const double rho = autocovariance(lag) / variance;
    if (rho < 0.05) break;
    g += 2.0 * rho;
  }
  return g;
}

// The fusion's sample_covariance_scale of lighthouse_square.yaml stands for the
// correlation of the tracker's consecutive errors: measured here as the statistical
// inefficiency of each whitened error component (lags up to 1 s), averaged over both
// controllers' six components, it must be at least the scale the scenario states (a
// scale above it would count the tracker's samples for less than they carry).
TEST(LighthouseTracker, ErrorsAreCorrelatedAtLeastAsTheScaleAssumes) {
  const Scenario s = short_run(30.0);
  const SimulatedDataset d = simulate(s, 1);
  const double scale = s.fusion_options.controller_noise.sample_covariance_scale;
  double sum_g = 0.0;
  int components = 0;
  for (int device = 1; device <= 2; ++device) {
    const Trajectory& truth = device == 1 ? d.truth_controller_1 : d.truth_controller_2;
    std::vector<std::vector<double>> whitened(6);
    size_t k = 0;
    for (const PoseSample& sample : d.delivered_samples()) {
      if (sample.device != device || !sample.covariance || sample.t_s < 2.0) continue;
      while (k < truth.size() && truth[k].t_s < sample.t_s) ++k;
      if (k == truth.size() || truth[k].t_s != sample.t_s) continue;
      const Vector6d xi = se3::log(sample.T_W_H.inverse() * truth[k].pose);
      const Vector6d w = Eigen::LLT<Matrix6d>(*sample.covariance).matrixL().solve(xi);
      for (int c = 0; c < 6; ++c) whitened[c].push_back(w[c]);
    }
    ASSERT_GT(whitened[0].size(), 5000u);
    for (const auto& series : whitened) {
      sum_g += statistical_inefficiency(series, 250);
      ++components;
    }
  }
  const double g = sum_g / components;
  EXPECT_GT(scale, 1.0);
  EXPECT_GE(g, scale) << "measured statistical inefficiency " << g << ", scenario's scale " << scale;
}

// A hand over controller 1 for 2 s (12-14 s of a 30 s run): its tracker loses the optical
// fix and stops after lost_after_s; the fusion carries on with controller 2 alone. The
// camera pose stays valid through the occlusion and its covariance stays honest: the NEES
// over the whole run (1 s apart) and over the occlusion alone (every 0.1 s: 20 samples,
// correlated, so only the upper bound is asserted there) against the truth.
TEST(LighthouseTracker, FusionThroughATwoSecondOcclusionOfOneControllerStaysValidAndHonest) {
  const Scenario s = short_run(30.0, "[{controller: 1, from_s: 12.0, to_s: 14.0}]");
  const SimulatedDataset d = simulate(s, 1);
  ASSERT_GT(d.not_delivered.at("controller_1_invalid"), 0) << "the cover must take controller 1 out";
  const FusedRun run = fuse(d, s, "eskf");
  std::vector<double> t, nees, t_occluded, nees_occluded;
  for (size_t k = 0; k < run.estimates.size(); ++k) {
    const fusion::CameraEstimate& e = run.estimates[k];
    if (e.t_s > 2.0) {
      EXPECT_TRUE(e.valid) << e.t_s;
    }
    if (!e.valid) continue;
    t.push_back(e.t_s);
    nees.push_back(fusion::pose_nees(e, run.truth[k]));
    if (e.t_s >= 12.0 && e.t_s < 14.0) {
      t_occluded.push_back(e.t_s);
      nees_occluded.push_back(nees.back());
    }
  }
  const fusion::NeesSummary whole = fusion::summarize_nees(t, nees, 2.0, 1.0);
  EXPECT_TRUE(whole.within) << "mean NEES " << whole.mean << " outside [" << whole.bounds.lower << ", "
                            << whole.bounds.upper << "] over " << whole.samples;
  const fusion::NeesSummary occluded = fusion::summarize_nees(t_occluded, nees_occluded, 12.0, 0.1);
  ASSERT_GE(occluded.samples, 19);
  EXPECT_LE(occluded.mean, occluded.bounds.upper) << "overconfident through the occlusion";
}

// The optical fixes the tracker delivers beside its fused poses (tracking/optical_<d>.csv):
// each stamped at the time it refers to, with an honest covariance. Their NEES against
// the true controller pose at that time: chi-square(6), every fix counted (independent
// from fix to fix but for the IMU's small share in the motion within a cycle).
TEST(LighthouseTracker, OpticalFixesAreHonestAtTheirOwnStamps) {
  const Scenario s = short_run(20.0);
  const SimulatedDataset d = simulate(s, 1);
  const auto motion = make_motion(s, d.seed);
  for (int device = 1; device <= 2; ++device) {
    const std::vector<PoseSample>& fixes = d.measured.optical_fixes.at(device);
    // Two stations, four sweeps of 1/120 s a cycle: a fix every 1/30 s.
    ASSERT_GT(fixes.size(), static_cast<size_t>(0.9 * 30.0 * 20.0)) << device;
    const Pose T_S_H = device == 1 ? s.stick.T_S_H1 : s.stick.T_S_H2;
    std::vector<double> t, nees;
    for (const PoseSample& f : fixes) {
      ASSERT_EQ(f.device, device);
      ASSERT_TRUE(f.covariance);
      fusion::CameraEstimate e;
      e.t_s = f.t_s;
      e.T_W_C = f.T_W_H;
      e.covariance = *f.covariance;
      t.push_back(f.t_s);
      nees.push_back(fusion::pose_nees(e, motion->T_W_S(f.t_s) * T_S_H));
    }
    const fusion::NeesSummary n = fusion::summarize_nees(t, nees, 1.0, 0.0);
    EXPECT_TRUE(n.within) << "controller " << device << ": mean NEES " << n.mean << " outside [" << n.bounds.lower
                          << ", " << n.bounds.upper << "] over " << n.samples << " fixes";
  }
}

// The IMU-aided filter and its smoother fed what a real system gives them: the tracker's
// optical fixes (fusion_input), so the controllers' IMUs are counted once. Through a 2 s
// cover of controller 1 (12-14 s of 30 s), the camera pose stays valid and the NEES
// (1 s apart after 2 s) is within its 95 % bounds for both.
TEST(LighthouseTracker, ImuAidedFusionOfTheOpticalFixesIsConsistent) {
  const Scenario s = short_run(30.0, "[{controller: 1, from_s: 12.0, to_s: 14.0}]");
  const SimulatedDataset d = simulate(s, 1);
  std::vector<double> stamps;
  for (const StampedPose& p : d.truth_camera) stamps.push_back(p.t_s);
  const fusion::FusionInput input = fusion::fusion_input(d.measured, "imu-eskf", s.fusion_options);
  ASSERT_TRUE(input.optical_fixes);
  for (const bool smoothed : {false, true}) {
    const fusion::FusionRun run = fusion::run_estimator({"imu-eskf", smoothed}, input.stream, d.measured.imu_stream(),
                                                        stamps, d.T_H1_C, d.T_H2_C, input.options);
    EXPECT_EQ(run.imu_not_used, 0);
    std::vector<double> t, nees;
    for (size_t k = 0; k < run.estimates.size(); ++k) {
      const fusion::CameraEstimate& e = run.estimates[k];
      if (e.t_s <= 2.0) continue;
      EXPECT_TRUE(e.valid) << run.filter << " at " << e.t_s;
      if (!e.valid) continue;
      t.push_back(e.t_s);
      nees.push_back(fusion::pose_nees(e, d.truth_camera[k].pose));
    }
    const fusion::NeesSummary n = fusion::summarize_nees(t, nees, 2.0, 1.0);
    std::printf("%s on the optical fixes: NEES %.2f [%.2f, %.2f] over %ld\n", run.filter.c_str(), n.mean,
                n.bounds.lower, n.bounds.upper, n.samples);
    EXPECT_TRUE(n.within) << run.filter << ": mean NEES " << n.mean << " outside [" << n.bounds.lower << ", "
                          << n.bounds.upper << "] over " << n.samples;
  }
}

}  // namespace
}  // namespace camstick::sim
