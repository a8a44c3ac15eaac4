// Why the RTS smoother's NEES sits below its 95 % bound on the paper_square datasets
// (results/paper_sim.json, E4): not its covariance on SO(3). With a truth drawn from the
// error-state model itself, turning at up to about 30 deg/s about all axes, the smoother's
// and the filter's NEES are chi-square(6) on average (the smoothed covariance is carried
// correctly through the rotation's tangent space: the reset and transport terms are of
// the order of the 1e-4 rad corrections, far below what the mean could show). On the
// paper's square the truth is no sample of the white-jerk / white-angular-acceleration
// model: a deterministic path whose changes of motion are concentrated in the corners.
// The causal filter's error there carries a lag that its budget for the process noise
// covers; the smoother, two-sided, cancels most of that lag, so its error is smaller than
// the same budget says and its NEES is below 6. No one process noise makes both
// consistent: a quarter of it lifts the smoother's NEES, but makes the filter's far
// too large (the second test measures both).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "core/fusion/consistency.h"
#include "core/fusion/eskf.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/rts_smoother.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

struct MonteCarloNees {
  double smoother = 0.0, filter = 0.0;
  long samples = 0;
};

// Truth drawn from the error-state filter's own motion model (white jerk, white angular
// acceleration) while the camera turns at up to about 30 deg/s about all three axes;
// samples of one controller at the camera (X = I) with the default noise.
MonteCarloNees model_consistent_nees(int runs, std::uint64_t seed, double jerk_psd, double angular_psd) {
  FusionOptions o;
  o.single_device = true;  // one controller only: nothing else can confirm the start
  o.eskf.jerk_psd_m2_s5 = jerk_psd;
  o.eskf.angular_acceleration_psd_rad2_s3 = angular_psd;
  o.eskf.gate_probability = 1.0;
  const Eskf model(o);
  constexpr double dt = 0.004;
  constexpr int kSteps = 1000;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::vector<double> queries = {1.0, 2.0, 3.0};
  MonteCarloNees result;
  const Eigen::Matrix<double, 15, 15> L = Eigen::LLT<Eigen::Matrix<double, 15, 15>>(model.process_noise(dt)).matrixL();
  for (int run = 0; run < runs; ++run) {
    Eskf::State x;
    x.R_W_C = so3::exp(Eigen::Vector3d(0.4 * n(rng), 0.4 * n(rng), 0.4 * n(rng)));
    x.p_W = Eigen::Vector3d(n(rng), n(rng), 1.0 + n(rng));
    x.v_W = 0.05 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    x.omega_C = 0.3 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    std::vector<PoseSample> stream;
    std::vector<Pose> truth_at_queries;
    for (int k = 0; k < kSteps; ++k) {
      const double t = dt * k;
      if (k > 0) {
        Eigen::Matrix<double, 15, 1> w;
        for (int i = 0; i < 15; ++i) w[i] = n(rng);
        x = Eskf::boxplus(Eskf::propagate(x, dt), L * w);
      }
      const Pose T = se3::from_rt(x.R_W_C, x.p_W);
      for (double q : queries) {
        if (std::abs(q - t) < 1e-9) truth_at_queries.push_back(T);
      }
      Vector6d xi;
      for (int i = 0; i < 3; ++i) xi[i] = o.controller_noise.translation_sigma_m * n(rng);
      for (int i = 3; i < 6; ++i) xi[i] = o.controller_noise.rotation_sigma_rad * n(rng);
      stream.push_back({t, 1, T * se3::exp(xi), std::nullopt, true});
    }
    const FusionRun smoothed = smooth(stream, queries, Pose::Identity(), Pose::Identity(), o);
    const FusionRun filtered = fuse(stream, queries, Pose::Identity(), Pose::Identity(), o, "eskf");
    for (size_t q = 0; q < queries.size(); ++q) {
      result.smoother += pose_nees(smoothed.estimates[q], truth_at_queries[q]);
      result.filter += pose_nees(filtered.estimates[q], truth_at_queries[q]);
      ++result.samples;
    }
  }
  result.smoother /= result.samples;
  result.filter /= result.samples;
  return result;
}

TEST(RtsSmootherConsistency, IsConsistentOnSO3WhenTheTruthFollowsItsModel) {
  const MonteCarloNees r = model_consistent_nees(100, 5, 1e-4, 1e-4);
  // 300 NEES values (3 per run, 1 s apart: far beyond the ~0.2 s correlation time of the
  // smoothing at this noise), so the mean's 95 % bounds are chi-square(1800) / 300.
  const MeanBounds b = chi_square_mean_bounds(6.0, r.samples, 0.95);
  EXPECT_GE(r.smoother, b.lower);
  EXPECT_LE(r.smoother, b.upper);
  EXPECT_GE(r.filter, b.lower);
  EXPECT_LE(r.filter, b.upper);
}

/// Mean NEES (one sample a second after a 5 s burn-in, as E4) of the smoother and the
/// filter over the first `datasets` paper_square datasets shortened to `duration_s`, with
/// the scenario's process noise scaled by `scale`.
std::pair<NeesSummary, NeesSummary> paper_square_nees(int datasets, double duration_s, double scale) {
  const sim::Scenario scenario = testing::paper_square(duration_s);
  std::vector<double> t, smoothed, filtered;
  for (int index = 1; index <= datasets; ++index) {
    const sim::SimulatedDataset d = sim::simulate(scenario, index);
    FusionOptions o = testing::fusion_options_of(scenario);
    o.eskf.jerk_psd_m2_s5 *= scale;
    o.eskf.angular_acceleration_psd_rad2_s3 *= scale;
    std::vector<double> q;
    for (double s = 5.0; s < duration_s; s += 1.0) q.push_back(s);
    std::vector<Pose> truth;
    size_t k = 0;
    for (double s : q) {
      while (k + 1 < d.truth_camera.size() && d.truth_camera[k].t_s < s - 1e-9) ++k;
      truth.push_back(d.truth_camera[k].pose);
      q[truth.size() - 1] = d.truth_camera[k].t_s;  // on a tracking stamp, where the truth is
    }
    const FusionRun sm = smooth(d.measured.pose_stream(), q, d.T_H1_C, d.T_H2_C, o);
    const FusionRun fi = fuse(d.measured.pose_stream(), q, d.T_H1_C, d.T_H2_C, o, "eskf");
    for (size_t i = 0; i < q.size(); ++i) {
      t.push_back(t.size());  // consecutive samples, independent: spacing 1
      smoothed.push_back(pose_nees(sm.estimates[i], truth[i]));
      filtered.push_back(pose_nees(fi.estimates[i], truth[i]));
    }
  }
  return {summarize_nees(t, smoothed, 0.0, 1.0), summarize_nees(t, filtered, 0.0, 1.0)};
}

TEST(RtsSmootherConsistency, OnThePaperSquareTheTruthIsNoSampleOfTheModel) {
  // 5 datasets x 35 samples: 175 values, 95 % bounds of the mean about 6 -+ 0.5.
  const auto [smoother, filter] = paper_square_nees(5, 40.0, 1.0);
  std::printf("paper_square, scenario process noise: smoother %.3f filter %.3f, bounds [%.3f, %.3f] over %ld\n",
              smoother.mean, filter.mean, smoother.bounds.lower, smoother.bounds.upper, smoother.samples);
  EXPECT_LT(smoother.mean, smoother.bounds.lower);
  EXPECT_GE(filter.mean, filter.bounds.lower);
  EXPECT_LE(filter.mean, filter.bounds.upper);
  const auto [smoother_q4, filter_q4] = paper_square_nees(5, 40.0, 0.25);
  std::printf("paper_square, process noise / 4: smoother %.3f filter %.3f\n", smoother_q4.mean, filter_q4.mean);
  EXPECT_GT(smoother_q4.mean, smoother.mean);
  EXPECT_GT(filter_q4.mean, filter_q4.bounds.upper);
}

}  // namespace
}  // namespace camstick::fusion
