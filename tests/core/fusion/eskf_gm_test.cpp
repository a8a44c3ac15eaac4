// eskf-gm (core/fusion/eskf_gm.h) against the truth and against eskf:
// - on the vive-real tracker (a Gauss-Markov error of 0.95 s, experiments E9), its NEES is
//   within the 95 % bounds of a consistent filter where eskf's, taking the error as
//   white, is far above them, and its error is not larger than eskf's;
// - with a correlation time far below the tracking interval the error is white again,
//   and eskf-gm gives eskf's answers, up to the Jacobians of the error states
//   (|r_theta| of a few milliradians: a relative 1e-3 of a correction);
// - the RTS smoother over it is, likewise, consistent where the smoother over eskf is not,
//   more accurate than the causal filter, and the smoother over eskf with a white error;
// - it refuses options without a correlation time;
// - imu-eskf-gm (imu_eskf.h), imu-eskf with the same error states, is likewise consistent
//   where imu-eskf is not, gives imu-eskf's answers on a white error, and needs a
//   correlation time too.
#include "core/fusion/eskf_gm.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/fusion/consistency.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/geometry/so3.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

struct NeesAndError {
  double nees_sum = 0.0;
  long nees_samples = 0;
  double error_sum_m = 0.0;
  long errors = 0;
};

bool uses_imu(const std::string& filter) { return filter.rfind("imu-", 0) == 0; }

/// Filter `filter` ("rts-" + a filter: the smoother over it) on dataset `d` at `queries`,
/// with the dataset's IMU streams for an IMU-aided filter.
FusionRun run_filter(const sim::SimulatedDataset& d, const std::vector<double>& queries,
                     const FusionOptions& options, const std::string& filter) {
  if (filter.rfind("rts-", 0) == 0) {
    return smooth(d.measured.pose_stream(), {}, queries, d.T_H1_C, d.T_H2_C, options, filter.substr(4));
  }
  return fuse(d.measured.pose_stream(), d.measured.imu_stream(), queries, d.T_H1_C, d.T_H2_C, options, filter);
}

sim::SimulatedDataset simulate_for(const sim::Scenario& scenario, int dataset, const std::string& filter) {
  return sim::simulate(scenario, dataset, uses_imu(filter) ? sim::ImuStreams::kSimulate : sim::ImuStreams::kSkip);
}

/// Pooled NEES (samples `spacing_s` apart after 5 s) and mean translation error of
/// `filter` ("rts-" + a filter: the smoother over it) over `datasets` runs of `scenario`.
NeesAndError run_on(const sim::Scenario& scenario, int datasets, const std::string& filter, double spacing_s) {
  NeesAndError out;
  const FusionOptions options = testing::fusion_options_of(scenario);
  for (int k = 1; k <= datasets; ++k) {
    const sim::SimulatedDataset d = simulate_for(scenario, k, filter);
    const std::vector<double> stamps = testing::stamps_of(d.truth_camera);
    const FusionRun run = run_filter(d, stamps, options, filter);
    std::vector<double> t, nees;
    for (size_t i = 0; i < run.estimates.size(); ++i) {
      const CameraEstimate& e = run.estimates[i];
      if (!e.valid) continue;
      t.push_back(e.t_s);
      nees.push_back(pose_nees(e, d.truth_camera[i].pose));
      out.error_sum_m += pose_error(d.truth_camera[i].pose, e.T_W_C).translation_m;
      ++out.errors;
    }
    const NeesSummary s = summarize_nees(t, nees, 5.0, spacing_s);
    out.nees_sum += s.mean * static_cast<double>(s.samples);
    out.nees_samples += s.samples;
  }
  return out;
}

sim::Scenario vive_real(double duration_s) {
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/vive_real_square.yaml");
  for (double& d : scenario.durations_s) d = std::min(d, duration_s);
  return scenario;
}

/// `modelled` (eskf-gm, or the smoother over it) within the 95 % NEES bounds on vive-real,
/// `white` (the same without the error states) far above them, and not more accurate.
/// Returns `modelled`'s run.
NeesAndError expect_consistent_where_white_is_not(const sim::Scenario& scenario, const std::string& modelled,
                                                  const std::string& white) {
  const double tau = testing::fusion_options_of(scenario).controller_noise.correlation_time_s;
  EXPECT_GT(tau, 0.5) << "vive_real_square.yaml carries the fitted correlation time";
  // Five correlation times apart: independent samples, whose mean a chi-square bounds.
  const double spacing = 5.0 * tau;
  const NeesAndError gm = run_on(scenario, 3, modelled, spacing);
  const NeesAndError w = run_on(scenario, 3, white, spacing);
  EXPECT_GE(gm.nees_samples, 30);
  const MeanBounds bounds = chi_square_mean_bounds(6.0, gm.nees_samples, 0.95);
  const double gm_nees = gm.nees_sum / gm.nees_samples, white_nees = w.nees_sum / w.nees_samples;
  std::printf("NEES over %ld samples: %s %.2f, %s %.2f, bounds [%.2f, %.2f]; mean error %.3f / %.3f mm\n",
              gm.nees_samples, modelled.c_str(), gm_nees, white.c_str(), white_nees, bounds.lower, bounds.upper,
              1e3 * gm.error_sum_m / gm.errors, 1e3 * w.error_sum_m / w.errors);
  EXPECT_GE(gm_nees, bounds.lower) << modelled;
  EXPECT_LE(gm_nees, bounds.upper) << modelled;
  EXPECT_GT(white_nees, 4.0 * bounds.upper) << white << " takes the correlated error as white";
  EXPECT_LE(gm.error_sum_m / gm.errors, w.error_sum_m / w.errors) << modelled;
  return gm;
}

TEST(EskfGm, IsConsistentOnACorrelatedTrackerErrorWhereEskfIsNot) {
  expect_consistent_where_white_is_not(vive_real(60.0), "eskf-gm", "eskf");
}

TEST(EskfGm, TheSmootherOverItIsConsistentWhereTheSmootherOverEskfIsNot) {
  const sim::Scenario scenario = vive_real(60.0);
  const NeesAndError smoothed = expect_consistent_where_white_is_not(scenario, "rts-eskf-gm", "rts-eskf");
  // Offline it uses the future too: below the causal filter's error on the same data.
  const NeesAndError causal = run_on(scenario, 3, "eskf-gm", 5.0);
  EXPECT_LT(smoothed.error_sum_m / smoothed.errors, causal.error_sum_m / causal.errors);
}

/// How far the answers of two runs at the same queries are apart: the largest
/// translation (m) and rotation (rad) between their poses and relative difference of
/// their covariances' diagonals; both must agree on which are valid and on the samples
/// they accepted.
struct AnswerDifference {
  double max_m = 0.0, max_rad = 0.0, max_relative_covariance = 0.0;
  long valid = 0;
};

AnswerDifference difference_of(const FusionRun& a, const FusionRun& b) {
  AnswerDifference d;
  EXPECT_EQ(a.counters.accepted, b.counters.accepted);
  EXPECT_EQ(a.estimates.size(), b.estimates.size());
  for (size_t i = 0; i < std::min(a.estimates.size(), b.estimates.size()); ++i) {
    EXPECT_EQ(a.estimates[i].valid, b.estimates[i].valid) << i;
    if (!a.estimates[i].valid || !b.estimates[i].valid) continue;
    ++d.valid;
    const PoseError e = pose_error(b.estimates[i].T_W_C, a.estimates[i].T_W_C);
    d.max_m = std::max(d.max_m, e.translation_m);
    d.max_rad = std::max(d.max_rad, e.rotation_rad);
    const Matrix6d& C = b.estimates[i].covariance;
    const Vector6d relative = (a.estimates[i].covariance - C).diagonal().array() / C.diagonal().array();
    d.max_relative_covariance = std::max(d.max_relative_covariance, relative.cwiseAbs().maxCoeff());
  }
  return d;
}

TEST(EskfGm, WithAWhiteErrorGivesEskfsAnswers) {
  const sim::Scenario scenario = testing::paper_square(6.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1, sim::ImuStreams::kSkip);
  FusionOptions options = testing::fusion_options_of(scenario);
  options.controller_noise.correlation_time_s = 1e-6;  // exp(-4 ms / tau) = 0: white
  const std::vector<double> queries = testing::stamps_of(d.truth_camera);
  const FusionRun gm = fuse(d.measured.pose_stream(), queries, d.T_H1_C, d.T_H2_C, options, "eskf-gm");
  const FusionRun white = fuse(d.measured.pose_stream(), queries, d.T_H1_C, d.T_H2_C, options, "eskf");
  const AnswerDifference diff = difference_of(gm, white);
  const double max_m = diff.max_m, max_rad = diff.max_rad, max_cov = diff.max_relative_covariance;
  const long valid = diff.valid;
  EXPECT_GT(valid, static_cast<long>(queries.size()) * 9 / 10);
  // A relative 1e-3 of a correction of about the noise (1 mm, 0.1 deg), with room for 10.
  EXPECT_LE(max_m, 1e-5);
  EXPECT_LE(max_rad, 1e-3 * 0.1 * M_PI / 180.0 * 10.0);
  EXPECT_LE(max_cov, 1e-2);
  // The smoother over it, likewise against the smoother over eskf.
  const FusionRun gm_smoothed = smooth(d.measured.pose_stream(), {}, queries, d.T_H1_C, d.T_H2_C, options, "eskf-gm");
  const FusionRun smoothed = smooth(d.measured.pose_stream(), queries, d.T_H1_C, d.T_H2_C, options);
  EXPECT_EQ(gm_smoothed.filter, "rts-eskf-gm");
  ASSERT_EQ(gm_smoothed.estimates.size(), smoothed.estimates.size());
  double smoothed_max_m = 0.0;
  for (size_t i = 0; i < smoothed.estimates.size(); ++i) {
    ASSERT_EQ(gm_smoothed.estimates[i].valid, smoothed.estimates[i].valid) << i;
    if (!smoothed.estimates[i].valid) continue;
    smoothed_max_m =
        std::max(smoothed_max_m, pose_error(smoothed.estimates[i].T_W_C, gm_smoothed.estimates[i].T_W_C).translation_m);
  }
  EXPECT_LE(smoothed_max_m, 1e-5);
}

// The covariance propagation's shortcuts (eskf's sparse F P F^T, the errors' scaling)
// against the dense product with F = diag(eskf's transition, a I), a = exp(-dt / tau).
TEST(EskfGm, PropagatesTheCovarianceAsTheDenseTransition) {
  FusionOptions o;
  o.controller_noise.correlation_time_s = 0.7;
  const EskfGm filter(o);
  EskfGm::State x;
  x.motion.R_W_C = so3::exp(Eigen::Vector3d(0.3, -0.2, 0.5));
  x.motion.v_W = Eigen::Vector3d(0.1, 0.05, -0.02);
  x.motion.omega_C = Eigen::Vector3d(0.4, -0.3, 0.2);
  x.motion.a_W = Eigen::Vector3d(0.2, 0.1, 0.3);
  const Eigen::Matrix<double, EskfGm::kN, EskfGm::kN> A = Eigen::Matrix<double, EskfGm::kN, EskfGm::kN>::Random();
  const EskfGm::MatrixN P = A * A.transpose() + EskfGm::MatrixN::Identity();
  const double dt = 0.004, a = std::exp(-dt / 0.7);
  EskfGm::MatrixN F = EskfGm::MatrixN::Zero();
  F.topLeftCorner<15, 15>() = Eskf::transition(x.motion, dt);
  F.bottomRightCorner<12, 12>() = a * Eigen::Matrix<double, 12, 12>::Identity();
  EskfGm::MatrixN FP;
  const EskfGm::MatrixN FPFt = filter.propagate_covariance(x, P, dt, &FP);
  EXPECT_LE((FP - F * P).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((FPFt - F * P * F.transpose()).cwiseAbs().maxCoeff(), 1e-12);
}

// The start: the pose begins at the first sample, so its error is minus that sample's;
// a wrong sign of that correlation shows in the first seconds, which the other tests
// skip. NEES at 0.5 s and 1.5 s of 20 short runs, of the filter and of the smoother.
/// NEES at 0.5 s and 1.5 s of 20 short runs of `filter` on vive-real, below the upper
/// 95 % bound.
void expect_not_overconfident_from_the_start(const std::string& filter) {
  sim::Scenario scenario = vive_real(2.0);
  const FusionOptions options = testing::fusion_options_of(scenario);
  double sum = 0.0;
  long n = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    scenario.seed = 1000 + static_cast<std::uint64_t>(seed);
    const sim::SimulatedDataset d = simulate_for(scenario, 1, filter);
    // The tracking stamps 0.5 s and 1.5 s after the first (250 Hz).
    const Trajectory truth = {d.truth_camera[125], d.truth_camera[375]};
    const FusionRun run = run_filter(d, testing::stamps_of(truth), options, filter);
    for (size_t i = 0; i < truth.size(); ++i) {
      ASSERT_TRUE(run.estimates[i].valid) << filter << " seed " << seed;
      sum += pose_nees(run.estimates[i], truth[i].pose);
      ++n;
    }
  }
  const MeanBounds bounds = chi_square_mean_bounds(6.0, n, 0.95);
  std::printf("%s: NEES at 0.5 s and 1.5 s of 20 runs %.2f, bounds [%.2f, %.2f]\n", filter.c_str(), sum / n,
              bounds.lower, bounds.upper);
  EXPECT_LE(sum / n, bounds.upper) << filter;
}

TEST(EskfGm, IsNotOverconfidentFromTheStart) {
  expect_not_overconfident_from_the_start("eskf-gm");
  expect_not_overconfident_from_the_start("rts-eskf-gm");
}

// With a white part in the model, a correlation time five times too long (the tracker's
// error changes faster than the filter expects) still lets the filter use the samples.
TEST(EskfGm, AWhitePartMakesItRobustToATooLongCorrelationTime) {
  const sim::Scenario scenario = vive_real(20.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1, sim::ImuStreams::kSkip);
  FusionOptions options = testing::fusion_options_of(scenario);
  options.controller_noise.correlation_time_s *= 5.0;
  const std::vector<double> queries = testing::stamps_of(d.truth_camera);
  for (const double f : {0.0, 0.1}) {
    options.controller_noise.white_fraction = f;
    const FusionRun run = fuse(d.measured.pose_stream(), queries, d.T_H1_C, d.T_H2_C, options, "eskf-gm");
    std::printf("white fraction %.1f: accepted %ld of %ld, re-initialisations %ld\n", f, run.counters.accepted,
                run.counters.received, run.counters.reinitializations);
    if (f == 0.0) continue;  // (printed for the contrast: it refuses most samples)
    EXPECT_GE(run.counters.accepted, run.counters.received * 999 / 1000);
    EXPECT_EQ(run.counters.reinitializations, 0);
  }
}

TEST(EskfGm, NeedsACorrelationTime) {
  try {
    make_filter("eskf-gm", FusionOptions{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("correlation_time_s"), std::string::npos) << e.what();
  }
  FusionOptions o;
  o.controller_noise.correlation_time_s = 0.5;
  EXPECT_EQ(make_filter("eskf-gm", o)->name(), "eskf-gm");
  EXPECT_THROW(smooth({}, {}, {}, Pose::Identity(), Pose::Identity(), FusionOptions{}, "eskf-gm"), InputError);
  EXPECT_THROW(smooth({}, {}, {}, Pose::Identity(), Pose::Identity(), o, "paper-ukf"), InputError);
}

TEST(ImuEskfGm, IsConsistentOnACorrelatedTrackerErrorWhereImuEskfIsNot) {
  expect_consistent_where_white_is_not(vive_real(60.0), "imu-eskf-gm", "imu-eskf");
}

TEST(ImuEskfGm, IsNotOverconfidentFromTheStart) { expect_not_overconfident_from_the_start("imu-eskf-gm"); }

// With a correlation time far below the IMU interval (1 ms), each error state is back at
// N(0, C) at every sample, uncorrelated with the rest: the innovation, its covariance and
// the correction of the motion states are imu-eskf's, term for term, so the answers are
// imu-eskf's to rounding.
TEST(ImuEskfGm, WithAWhiteErrorGivesImuEskfsAnswers) {
  const sim::Scenario scenario = testing::paper_square(6.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  FusionOptions options = testing::fusion_options_of(scenario);
  options.controller_noise.correlation_time_s = 1e-6;  // exp(-1 ms / tau) = 0: white
  const std::vector<double> queries = testing::stamps_of(d.truth_camera);
  const FusionRun gm = run_filter(d, queries, options, "imu-eskf-gm");
  const FusionRun white = run_filter(d, queries, options, "imu-eskf");
  const AnswerDifference diff = difference_of(gm, white);
  const double max_m = diff.max_m, max_rad = diff.max_rad, max_cov = diff.max_relative_covariance;
  const long valid = diff.valid;
  std::printf("imu-eskf-gm against imu-eskf over %ld estimates: %.3g m, %.3g rad, covariance %.3g relative\n", valid,
              max_m, max_rad, max_cov);
  EXPECT_GT(valid, static_cast<long>(queries.size()) * 9 / 10);
  // The same arithmetic up to the order of a few sums: rounding of the positions (about
  // 1 m, ulp 2e-16) carried by a stable filter, 1e-14 m here. A term of the error states
  // left in (a cross-covariance or a decay not to zero) moves the answers by a fraction of
  // the correction, about the 1 mm noise: 1e-12 m and a 1e-9 relative covariance lie far
  // between the two.
  EXPECT_LE(max_m, 1e-12);
  EXPECT_LE(max_rad, 1e-12);
  EXPECT_LE(max_cov, 1e-9);
}

// Controller 2 lost for 10 s (20 s to 30 s; its error state decays to its stationary
// prior meanwhile) and back, with a white part in the model: still consistent, and every
// sample used but the gate's false alarms.
TEST(ImuEskfGm, IsConsistentThroughAControllersGapWithAWhitePart) {
  const sim::Scenario scenario = vive_real(60.0);
  FusionOptions options = testing::fusion_options_of(scenario);
  options.controller_noise.white_fraction = 0.1;
  const double spacing = 5.0 * options.controller_noise.correlation_time_s;
  double nees_sum = 0.0;
  long nees_samples = 0;
  for (int k = 1; k <= 3; ++k) {
    const sim::SimulatedDataset d = simulate_for(scenario, k, "imu-eskf-gm");
    const double t0 = d.truth_camera.front().t_s;
    std::vector<PoseSample> stream;
    for (const PoseSample& p : d.measured.pose_stream()) {
      if (p.device == 2 && p.t_s >= t0 + 20.0 && p.t_s < t0 + 30.0) continue;
      stream.push_back(p);
    }
    const std::vector<double> stamps = testing::stamps_of(d.truth_camera);
    const FusionRun run = fuse(stream, d.measured.imu_stream(), stamps, d.T_H1_C, d.T_H2_C, options, "imu-eskf-gm");
    // The gate's false alarms: 1e-4 of the samples at gate_probability 0.9999, with room.
    EXPECT_GE(run.counters.accepted, static_cast<long>(stream.size()) * 999 / 1000) << k;
    std::vector<double> t, nees;
    for (size_t i = 0; i < run.estimates.size(); ++i) {
      ASSERT_TRUE(run.estimates[i].valid || run.estimates[i].t_s < t0 + 1.0) << k << " at " << run.estimates[i].t_s;
      if (!run.estimates[i].valid) continue;
      t.push_back(run.estimates[i].t_s);
      nees.push_back(pose_nees(run.estimates[i], d.truth_camera[i].pose));
    }
    const NeesSummary summary = summarize_nees(t, nees, 5.0, spacing);
    nees_sum += summary.mean * static_cast<double>(summary.samples);
    nees_samples += summary.samples;
  }
  const MeanBounds bounds = chi_square_mean_bounds(6.0, nees_samples, 0.95);
  std::printf("controller 2 lost 20-30 s, white fraction 0.1: NEES %.2f over %ld samples, bounds [%.2f, %.2f]\n",
              nees_sum / nees_samples, nees_samples, bounds.lower, bounds.upper);
  EXPECT_GE(nees_sum / nees_samples, bounds.lower);
  EXPECT_LE(nees_sum / nees_samples, bounds.upper);
}

TEST(ImuEskfGm, NeedsACorrelationTime) {
  try {
    make_filter("imu-eskf-gm", FusionOptions{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("correlation_time_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use imu-eskf"), std::string::npos) << e.what();
  }
  FusionOptions o;
  o.controller_noise.correlation_time_s = 0.5;
  EXPECT_EQ(make_filter("imu-eskf-gm", o)->name(), "imu-eskf-gm");
  o.controller_noise.sample_covariance_scale = 2.0;
  EXPECT_THROW(make_filter("imu-eskf-gm", o), InputError);
}

}  // namespace
}  // namespace camstick::fusion
