// The calibration refined from a recording (core/handeye/recording_refinement.h) on short
// simulated recordings of the E10 scenario (scenarios/vive_real_refine.yaml: the vive-real
// tracker, the target in view part of the time, a 13 ms camera time offset): the truth
// without noise, consistency of the covariance with the scatter over seeds, a known
// perturbation, a holdout stick, outliers and every rejection counted by reason.
#include "core/handeye/recording_refinement.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <tuple>

#include "core/errors.h"
#include "core/fusion/chi_square.h"
#include "core/fusion/fusion_yaml.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/handeye/refine_options.h"
#include "core/units.h"
#include "sim/simulator.h"
#include "tests/support/scenario_text.h"

namespace camstick::handeye {
namespace {

using camstick::testing::replaced;
using ::testing::HasSubstr;

constexpr double kDeg = units::kRadPerDeg;

/// vive_real_refine.yaml shortened to `duration_s`, with the calibration motion's +-20 deg
/// rotations (so that the target views determine X whole), and `edits` applied (from, to).
std::string scenario_text(double duration_s, const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text = camstick::testing::scenario_text("vive_real_refine.yaml");
  text = replaced(text, "durations_s: [112, 124, 131, 138, 119]", fmt::format("durations_s: [{}]", duration_s));
  text = replaced(text, "rotation_amplitude_deg: [5.0, 5.0, 10.0]", "rotation_amplitude_deg: [20.0, 20.0, 20.0]");
  for (const auto& [from, to] : edits) text = replaced(text, from, to);
  return text;
}

/// The simulated tracker's yaw sigma set to its tilt sigma, so that the isotropic
/// rotation sigma the refinement assumes (the fusion's) is the simulated one.
const std::pair<std::string, std::string> kIsotropicTracker = {"yaw_sigma_deg: 0.0842", "yaw_sigma_deg: 0.172"};

struct Recording {
  sim::Scenario scenario;
  sim::SimulatedDataset data;
};

Recording simulate(const std::string& text, int dataset = 1) {
  Recording r{sim::parse_scenario(text, "test scenario"), {}};
  r.data = sim::simulate(r.scenario, dataset);
  return r;
}

RecordingRefinementOptions options_of(const sim::Scenario& scenario) {
  RecordingRefinementOptions o = read_refine_options(scenario.calibration, scenario.file);
  apply_fusion_noise(fusion::read_fusion_options(scenario.fusion, scenario.file), scenario.file, o);
  return o;
}

RecordingObservations observations_of(const sim::SimulatedDataset& d) {
  RecordingObservations in;
  in.controller_1 = &d.measured.controller_1;
  in.controller_2 = &d.measured.controller_2;
  in.target_in_camera = &d.measured.target_in_camera;
  for (const ImageStamp& image : d.measured.images) in.image_stamps_s.push_back(image.t_s);
  for (const auto& [device, samples] : d.measured.imu) in.imu[device] = &samples;
  return in;
}

/// The start: the truth moved by [rho_k; phi_k] (body frame of C), the prior covariance
/// per axis |rho_k|^2 / 3 and |phi_k|^2 / 3 (the perturbation a typical draw of it).
RefinementPrior perturbed(const sim::SimulatedDataset& d, const Vector6d& delta_1, const Vector6d& delta_2) {
  RefinementPrior p;
  p.T_H1_C = d.T_H1_C * se3::exp(delta_1);
  p.T_H2_C = d.T_H2_C * se3::exp(delta_2);
  const auto covariance = [](const Vector6d& delta) {
    Vector6d v;
    v << Eigen::Vector3d::Constant(delta.head<3>().squaredNorm() / 3.0),
        Eigen::Vector3d::Constant(delta.tail<3>().squaredNorm() / 3.0);
    return Matrix6d(v.asDiagonal());
  };
  p.covariance_H1_C = covariance(delta_1);
  p.covariance_H2_C = covariance(delta_2);
  return p;
}

/// E10's perturbation: 4.04 mm and 0.149 deg per controller, the two at right angles.
Vector6d delta(int controller) {
  Vector6d out;
  if (controller == 1) {
    out << Eigen::Vector3d(0.8, -0.6, 0.0) * 4.04e-3, Eigen::Vector3d(0.0, 0.6, 0.8) * 0.149 * kDeg;
  } else {
    out << Eigen::Vector3d(0.0, 0.0, 1.0) * 4.04e-3, Eigen::Vector3d(1.0, 0.0, 0.0) * 0.149 * kDeg;
  }
  return out;
}

Matrix6d per_axis(double translation_sigma_m, double rotation_sigma_rad) {
  Vector6d v;
  v << Eigen::Vector3d::Constant(translation_sigma_m * translation_sigma_m),
      Eigen::Vector3d::Constant(rotation_sigma_rad * rotation_sigma_rad);
  return v.asDiagonal();
}

Vector6d body_error(const Pose& truth, const Pose& estimate) { return se3::log(truth.inverse() * estimate); }

/// e^T C^-1 e of the 12-vector [X_1; X_2] against the truth.
double nees_of_X(const RecordingRefinement& r, const sim::SimulatedDataset& d) {
  Eigen::Matrix<double, 12, 1> e;
  e << body_error(d.T_H1_C, r.T_H1_C), body_error(d.T_H2_C, r.T_H2_C);
  const Eigen::Matrix<double, 12, 12> C = r.covariance.topLeftCorner<12, 12>();
  return e.dot(C.ldlt().solve(e));
}

// Without tracker, vision or IMU noise the truth is a zero of every residual; the prior
// (10 cm, 10 deg: a million times weaker than the data's stated noise in variance) pulls
// the estimate off it by about (sigma_post / sigma_prior)^2 |delta| < 1e-8 m. What is
// left is the time offset's first-order motion model: half the camera's acceleration
// (below 0.05 m/s^2: the square's corners, v^2 / r = 0.032 m/s^2, and the rotations about
// the 0.9 m lever) times d^2 (13 ms), 4e-6 m, which the poses and X share; 3e-5 m and
// 3e-5 rad leave a factor of 7. The time offset takes it over the camera's speed (at
// least 0.06 m/s): 7e-5 s, so 1e-4 s.
TEST(RecordingRefinement, RecoversTheTruthWithoutNoise) {
  const Recording run = simulate(scenario_text(20.0, {{"profile: vive-real", "profile: none"},
                                                      {"  translation_sigma_m: 0.00079\n", ""},
                                                      {"  tilt_sigma_deg: 0.172\n", ""},
                                                      {"  yaw_sigma_deg: 0.0842\n", ""},
                                                      {"  correlation_time_s: 0.954\n", ""},
                                                      {"translation_sigma_m: 0.001\n  rotation_sigma_deg: 0.1",
                                                       "translation_sigma_m: 0.0\n  rotation_sigma_deg: 0.0"}}));
  RecordingRefinementOptions o = options_of(run.scenario);
  o.use_imu = false;
  RefinementPrior prior = perturbed(run.data, delta(1), delta(2));
  prior.covariance_H1_C = prior.covariance_H2_C = per_axis(0.1, 10.0 * kDeg);
  const RecordingRefinement r = refine_from_recording(observations_of(run.data), prior, o);
  EXPECT_TRUE(r.converged);
  for (const auto& [truth, estimate] : {std::pair{run.data.T_H1_C, r.T_H1_C}, std::pair{run.data.T_H2_C, r.T_H2_C},
                                        std::pair{run.data.T_W_B, r.T_W_B}}) {
    EXPECT_LT(pose_error(truth, estimate).translation_m, 3e-5);
    EXPECT_LT(pose_error(truth, estimate).rotation_rad, 3e-5);
  }
  EXPECT_NEAR(r.time_offset_s, run.scenario.rates.camera_time_offset_s, 1e-4);
  EXPECT_EQ(r.rejected.count(refine_reason::kTargetGated), 0u);
}

// The covariance must describe the scatter. For the 12-vector e of X_1, X_2's body-frame
// errors, e^T C^-1 e is chi-square(12) when C is right (mean 12, variance 24); over S = 12
// seeds (independent recordings and perturbation directions) the mean lies within
// 12 +- 3 sqrt(24 / 12) = 12 +- 4.2 (3 sigma); a covariance off by 40 % in scale moves it
// by 4.8 or more. The same for the time offset (chi-square(1): 1 +- 3 sqrt(2 / 12) = 1 +- 1.2)
// and T_W_B (6: 6 +- 3 sqrt(12 / 12) = 6 +- 3). The simulated tracker's yaw sigma is its
// tilt sigma here (kIsotropicTracker), as the refinement assumes; the gyroscopes are used.
TEST(RecordingRefinement, CovarianceMatchesTheScatterOverSeeds) {
  constexpr int kSeeds = 12;
  double nees_X = 0.0, nees_d = 0.0, nees_W_B = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Recording run =
        simulate(scenario_text(20.0, {kIsotropicTracker, {"seed: 20230101", fmt::format("seed: {}", seed)}}));
    // The perturbation turned per seed: about z by 0.5 rad times the seed.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5 * seed, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Vector6d d1 = delta(1), d2 = delta(2);
    d1 << R * d1.head<3>(), R * d1.tail<3>();
    d2 << R * d2.head<3>(), R * d2.tail<3>();
    const RecordingRefinement r =
        refine_from_recording(observations_of(run.data), perturbed(run.data, d1, d2), options_of(run.scenario));
    ASSERT_TRUE(r.converged) << "seed " << seed;
    nees_X += nees_of_X(r, run.data);
    const double e_d = r.time_offset_s - run.scenario.rates.camera_time_offset_s;
    nees_d += e_d * e_d / r.time_offset_variance_s2();
    const Vector6d e_W_B = body_error(run.data.T_W_B, r.T_W_B);
    nees_W_B += e_W_B.dot(r.covariance_W_B().ldlt().solve(e_W_B));
  }
  EXPECT_NEAR(nees_X / kSeeds, 12.0, 3.0 * std::sqrt(24.0 / kSeeds));
  EXPECT_NEAR(nees_d / kSeeds, 1.0, 3.0 * std::sqrt(2.0 / kSeeds));
  EXPECT_NEAR(nees_W_B / kSeeds, 6.0, 3.0 * std::sqrt(12.0 / kSeeds));
}

/// chi-square(12) at 0.9999: a single run's [X_1; X_2] error lies inside with probability 0.9999.
double chi2_12_9999() { return fusion::chi_square_quantile(0.9999, 12.0); }

// A short recording (30 s) from a known perturbation, five times E10's (20 mm and 0.75 deg
// per controller): the refined X_1, X_2 lie inside the 99.99 % region of their covariance
// around the truth (chi-square(12)), and each translation error is at most half its start:
// that follows, with probability 0.9999, once the 99.99 % radius of the translation part
// (sqrt(chi2_3 lambda_max)) is below half the start, which is checked first.
TEST(RecordingRefinement, ConvergesFromAKnownPerturbation) {
  const Recording run = simulate(scenario_text(30.0, {kIsotropicTracker}));
  const Vector6d d1 = 5.0 * delta(1), d2 = 5.0 * delta(2);
  const RecordingRefinement r =
      refine_from_recording(observations_of(run.data), perturbed(run.data, d1, d2), options_of(run.scenario));
  ASSERT_TRUE(r.converged);
  const auto largest = [](const Matrix6d& C) {
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C.topLeftCorner<3, 3>()).eigenvalues().maxCoeff();
  };
  const double radius_m = std::sqrt(fusion::chi_square_quantile(0.9999, 3.0) *
                                    std::max(largest(r.covariance_H1_C()), largest(r.covariance_H2_C())));
  ASSERT_LT(radius_m, 0.5 * d1.head<3>().norm());
  EXPECT_LT(nees_of_X(r, run.data), chi2_12_9999());
  EXPECT_LT(pose_error(run.data.T_H1_C, r.T_H1_C).translation_m, 0.5 * d1.head<3>().norm());
  EXPECT_LT(pose_error(run.data.T_H2_C, r.T_H2_C).translation_m, 0.5 * d2.head<3>().norm());
  const double z_d =
      (r.time_offset_s - run.scenario.rates.camera_time_offset_s) / std::sqrt(r.time_offset_variance_s2());
  EXPECT_LT(std::abs(z_d), 3.89);  // |N(0, 1)| below its 0.9999 quantile
  EXPECT_EQ(r.target_used, static_cast<long>(run.data.measured.target_in_camera.size()));
}

// Holdout: a stick unlike the paper's (controllers 0.38 m apart and tilted, the camera 1.2 m
// below and turned), other rates (120 Hz tracking, 15 Hz images) and a negative time offset;
// refine converges from the same perturbation to inside its 99.99 % region.
TEST(RecordingRefinement, ConvergesOnAnotherStickAndRates) {
  const Recording run = simulate(scenario_text(30.0, {kIsotropicTracker,
                                                      {"T_S_H1: {t: [0.0, 0.263, 0.0], rpy_deg: [0.0, 0.0, 89.75]}",
                                                       "T_S_H1: {t: [0.05, 0.20, 0.02], rpy_deg: [3.0, -2.0, 80.0]}"},
                                                      {"T_S_H2: {t: [0.0, -0.263, 0.0], rpy_deg: [0.0, 0.0, -89.75]}",
                                                       "T_S_H2: {t: [-0.04, -0.18, 0.0], rpy_deg: [-2.0, 4.0, -95.0]}"},
                                                      {"T_S_C: {t: [0.0, 0.0, -0.9], rpy_deg: [-90.0, 0.0, -90.0]}",
                                                       "T_S_C: {t: [0.02, 0.01, -1.2], rpy_deg: [-85.0, 3.0, -90.0]}"},
                                                      {"tracking_hz: 250", "tracking_hz: 120"},
                                                      {"camera_hz: 7.7", "camera_hz: 15"},
                                                      {"camera_time_offset_s: 0.013", "camera_time_offset_s: -0.02"},
                                                      {"center_W: [0.0, 0.0, 1.35]", "center_W: [0.0, 0.0, 1.65]"}}));
  ASSERT_GT(run.data.measured.target_in_camera.size(), 100u);
  const RecordingRefinement r = refine_from_recording(
      observations_of(run.data), perturbed(run.data, delta(1), delta(2)), options_of(run.scenario));
  ASSERT_TRUE(r.converged);
  EXPECT_LT(nees_of_X(r, run.data), chi2_12_9999());
  const double z_d =
      (r.time_offset_s - run.scenario.rates.camera_time_offset_s) / std::sqrt(r.time_offset_variance_s2());
  EXPECT_LT(std::abs(z_d), 3.89);
  for (const auto& [truth, start, estimate] :
       {std::tuple{run.data.T_H1_C, run.data.T_H1_C * se3::exp(delta(1)), r.T_H1_C},
        std::tuple{run.data.T_H2_C, run.data.T_H2_C * se3::exp(delta(2)), r.T_H2_C}}) {
    EXPECT_LT(pose_error(truth, estimate).translation_m, pose_error(truth, start).translation_m);
  }
}

// Five target observations moved by 5 cm (50 of the 1 mm vision sigmas) are gated and
// counted; the rest of the 99.99 % gate lets through all but about N / 10^4 inliers.
TEST(RecordingRefinement, GatesOutliersAndCountsThem) {
  Recording run = simulate(scenario_text(30.0, {kIsotropicTracker}));
  Trajectory& views = run.data.measured.target_in_camera;
  ASSERT_GT(views.size(), 150u);
  for (size_t i = 20; i < 20 + 5 * 25; i += 25) views[i].pose.translation() += Eigen::Vector3d(0.05, 0.0, 0.0);
  const RecordingRefinement r = refine_from_recording(
      observations_of(run.data), perturbed(run.data, delta(1), delta(2)), options_of(run.scenario));
  ASSERT_TRUE(r.rejected.count(refine_reason::kTargetGated));
  EXPECT_GE(r.rejected.at(refine_reason::kTargetGated), 5);
  EXPECT_LE(r.rejected.at(refine_reason::kTargetGated), 6);
  EXPECT_EQ(r.target_used + r.rejected.at(refine_reason::kTargetGated), static_cast<long>(views.size()));
  EXPECT_LT(nees_of_X(r, run.data), chi2_12_9999());
}

// Every image without a target view, every image in a tracking gap of one controller and
// every IMU sample outside the images' span is counted under its reason.
TEST(RecordingRefinement, CountsWhatItLeavesOutByReason) {
  Recording run = simulate(scenario_text(30.0, {kIsotropicTracker}));
  Trajectory& c1 = run.data.measured.controller_1;
  std::erase_if(c1, [](const StampedPose& s) { return s.t_s > 10.0 && s.t_s < 11.0; });
  long images_in_gap = 0;
  for (const ImageStamp& image : run.data.measured.images) images_in_gap += image.t_s > 10.0 && image.t_s < 11.0;
  const RecordingRefinement r = refine_from_recording(
      observations_of(run.data), perturbed(run.data, delta(1), delta(2)), options_of(run.scenario));
  const long images = static_cast<long>(run.data.measured.images.size());
  const long views = static_cast<long>(run.data.measured.target_in_camera.size());
  EXPECT_EQ(r.rejected.at(refine_reason::kTargetNotDetected), images - views);
  EXPECT_EQ(r.rejected.at(refine_reason::controller(1, "tracking_gap")), images_in_gap);
  EXPECT_EQ(r.controller_used[0], images - images_in_gap);
  EXPECT_EQ(r.controller_used[1], images);
  EXPECT_EQ(r.exposures, images);
  for (const auto& [device, samples] : run.data.measured.imu) {
    EXPECT_EQ(r.rejected.at(refine_reason::imu(device, "outside_exposures")) + r.imu_samples_used / 2,
              static_cast<long>(samples.size()))
        << "device " << device;
  }
}

TEST(RecordingRefinement, RefusesARecordingWithoutTargetViews) {
  Recording run = simulate(scenario_text(10.0));
  run.data.measured.target_in_camera.clear();
  try {
    refine_from_recording(observations_of(run.data), perturbed(run.data, delta(1), delta(2)), options_of(run.scenario));
    FAIL() << "refined without a target view";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the target is seen in none of the images"));
    EXPECT_THAT(e.what(), HasSubstr("nothing to refine from"));
  }
}

TEST(RecordingRefinement, IsTheSameForTheSameInput) {
  const Recording run = simulate(scenario_text(10.0));
  const auto once = [&] {
    return refine_from_recording(observations_of(run.data), perturbed(run.data, delta(1), delta(2)),
                                 options_of(run.scenario));
  };
  const RecordingRefinement a = once(), b = once();
  EXPECT_EQ(a.T_H1_C.matrix(), b.T_H1_C.matrix());
  EXPECT_EQ(a.T_H2_C.matrix(), b.T_H2_C.matrix());
  EXPECT_EQ(a.time_offset_s, b.time_offset_s);
  EXPECT_EQ(a.covariance, b.covariance);
}

TEST(RecordingRefinement, RefusesBadOptionsAndPriorsByName) {
  const Recording run = simulate(scenario_text(10.0));
  RecordingRefinementOptions o = options_of(run.scenario);
  o.gate_probability = 1.0;
  EXPECT_THROW(
      {
        try {
          o.validate();
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("refine.gate_probability = 1"));
          throw;
        }
      },
      InputError);
  RefinementPrior prior = perturbed(run.data, delta(1), delta(2));
  prior.covariance_H2_C(3, 3) = 0.0;
  try {
    refine_from_recording(observations_of(run.data), prior, options_of(run.scenario));
    FAIL() << "a singular prior accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the covariance of X_2 (the prior) is not positive definite"));
  }
}

}  // namespace
}  // namespace camstick::handeye
