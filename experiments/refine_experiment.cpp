// E10: the calibration refined from the recording itself, from the error the paper's real
// tables imply (experiments/refine_experiment.h).
#include "experiments/refine_experiment.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>

#include "core/fusion/chi_square.h"
#include "core/fusion/dataset_fusion.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/handeye/recording_refinement.h"
#include "core/handeye/refine_options.h"
#include "core/stream/trajectory_lookup.h"
#include "core/units.h"
#include "experiments/fusion_evaluation.h"
#include "experiments/paper_values.h"
#include "experiments/parallel.h"
#include "sim/random_streams.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

constexpr const char* kScenario = "vive_real_refine.yaml";
constexpr const char* kFilter = "eskf-gm";
constexpr double kMm = units::kMmPerM, kDeg = units::kDegPerRad;

/// b with mean_norm_3d(b, s) = mean (bisection; the mean grows with b from 2 s sqrt(2/pi)).
double solve_offset(double mean, double s) {
  double lo = 0.0, hi = mean;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mean_norm_3d(mid, s) < mean ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Two unit vectors at right angles, in directions drawn from `rng`.
std::pair<Eigen::Vector3d, Eigen::Vector3d> right_angled_pair(std::mt19937_64& rng) {
  Eigen::Vector3d u, v;
  for (int i = 0; i < 3; ++i) u[i] = sim::standard_normal(rng);
  for (int i = 0; i < 3; ++i) v[i] = sim::standard_normal(rng);
  u.normalize();
  v = (v - v.dot(u) * u).normalized();
  return {u, v};
}

/// The start's delta_1, delta_2 of dataset seed `seed` (the same for both cases).
std::pair<Vector6d, Vector6d> start_errors(const Table4Perturbation& p, std::uint64_t seed) {
  std::mt19937_64 rng = sim::make_stream(seed, "e10.start_calibration", 0);
  const auto [t1, t2] = right_angled_pair(rng);
  const auto [r1, r2] = right_angled_pair(rng);
  Vector6d d1, d2;
  d1 << t1 * p.per_controller_mm / kMm, r1 * p.per_controller_deg / kDeg;
  d2 << t2 * p.per_controller_mm / kMm, r2 * p.per_controller_deg / kDeg;
  return {d1, d2};
}

/// The prior a calibration with that error states: per axis |rho|^2 / 3 and |phi|^2 / 3.
Matrix6d stated_covariance(const Vector6d& delta) {
  Vector6d v;
  v << Eigen::Vector3d::Constant(delta.head<3>().squaredNorm() / 3.0),
      Eigen::Vector3d::Constant(delta.tail<3>().squaredNorm() / 3.0);
  return v.asDiagonal();
}

/// T_W_B through a calibration: the mean over the views of the controllers' mean camera
/// pose times T_C_B, the controllers at the image stamps (what refine starts from).
Pose target_through(const sim::SimulatedDataset& d, const Pose& X_1, const Pose& X_2) {
  std::vector<Pose> seen;
  for (const StampedPose& view : d.measured.target_in_camera) {
    std::vector<Pose> cameras;
    const Lookup h1 = pose_at(d.measured.controller_1, view.t_s, 0.02);
    const Lookup h2 = pose_at(d.measured.controller_2, view.t_s, 0.02);
    if (h1.ok()) cameras.push_back(h1.T * X_1);
    if (h2.ok()) cameras.push_back(h2.T * X_2);
    if (!cameras.empty()) seen.push_back(mean(cameras) * view.pose);
  }
  return mean(seen);
}

struct Fused {
  double mm = std::nan(""), deg = std::nan("");
  long valid = 0;
};

/// The fusion at the images' exposures t - d with X_1, X_2, against the truth there.
Fused fused_at_images(const sim::SimulatedDataset& d, const fusion::FusionOptions& options, const Pose& X_1,
                      const Pose& X_2, double time_offset_s) {
  std::vector<double> exposures;
  for (const ImageStamp& image : d.measured.images) exposures.push_back(image.t_s - time_offset_s);
  const fusion::DatasetFusion run = fusion::fuse_at_tracking_and_images(
      d.measured.pose_stream(), d.measured.imu_stream(), exposures, X_1, X_2, options, kFilter, false);
  Fused out;
  double sum_t = 0, sum_r = 0;
  for (size_t i = 0; i < run.at_images.size(); ++i) {
    if (!run.at_images[i].valid) continue;
    const PoseError e = pose_error(d.truth_camera_at_images[i].pose, run.at_images[i].T_W_C);
    sum_t += e.translation_m;
    sum_r += e.rotation_rad;
    ++out.valid;
  }
  if (out.valid > 0) {
    out.mm = sum_t / static_cast<double>(out.valid) * kMm;
    out.deg = sum_r / static_cast<double>(out.valid) * kDeg;
  }
  return out;
}

/// Errors e ~ N(0, C) of [X_1; X_2] (C the refined 12 x 12 covariance), kDraws of them from
/// a stream of the dataset's seed: the share with both translation errors at most half
/// the start's, and the share with both 6-vectors' NEES at most `two_sigma_nees`.
constexpr int kDraws = 20000;
std::pair<double, double> expected_shares(const Eigen::Matrix<double, 12, 12>& C, double half_1_m, double half_2_m,
                                          double two_sigma_nees, std::uint64_t seed) {
  const Eigen::LLT<Eigen::Matrix<double, 12, 12>> llt(C);
  const Matrix6d C1 = C.topLeftCorner<6, 6>(), C2 = C.bottomRightCorner<6, 6>();
  const Eigen::LLT<Matrix6d> llt_1(C1), llt_2(C2);
  std::mt19937_64 rng = sim::make_stream(seed, "e10.expectation", 0);
  long halved = 0, within = 0;
  for (int i = 0; i < kDraws; ++i) {
    Eigen::Matrix<double, 12, 1> z;
    for (int k = 0; k < 12; ++k) z[k] = sim::standard_normal(rng);
    const Eigen::Matrix<double, 12, 1> e = llt.matrixL() * z;
    halved += e.segment<3>(0).norm() <= half_1_m && e.segment<3>(6).norm() <= half_2_m;
    const Vector6d e1 = e.head<6>(), e2 = e.tail<6>();
    within += e1.dot(llt_1.solve(e1)) <= two_sigma_nees && e2.dot(llt_2.solve(e2)) <= two_sigma_nees;
  }
  return {static_cast<double>(halved) / kDraws, static_cast<double>(within) / kDraws};
}

Vector6d body_error(const Pose& truth, const Pose& estimate) { return se3::log(truth.inverse() * estimate); }

void set_error(const Pose& truth, const Pose& estimate, double& mm, double& deg) {
  const PoseError e = pose_error(truth, estimate);
  mm = e.translation_m * kMm;
  deg = e.rotation_rad * kDeg;
}

RefineRow refine_one(const ReproduceOptions& options, const RefineCase& c, const Table4Perturbation& p, int index,
                     double two_sigma_nees) {
  ReproduceOptions o = options;
  o.overrides.push_back(
      {"motion.rotation_amplitude_deg", fmt::format("[{}]", fmt::join(c.rotation_amplitude_deg, ", "))});
  // A scenario of its own per task (yaml-cpp nodes are not safe to read from two threads).
  const sim::Scenario scenario = load_scenario_for(o, kScenario);
  progress(options, "E10", fmt::format("{} dataset {}/{}", c.key, index, scenario.dataset_count));
  const sim::SimulatedDataset d = sim::simulate(scenario, index);
  const auto [delta_1, delta_2] = start_errors(p, d.seed);

  handeye::RefinementPrior prior;
  prior.T_H1_C = d.T_H1_C * se3::exp(delta_1);
  prior.T_H2_C = d.T_H2_C * se3::exp(delta_2);
  prior.covariance_H1_C = stated_covariance(delta_1);
  prior.covariance_H2_C = stated_covariance(delta_2);
  prior.time_offset_s = 0.0;
  const fusion::FusionOptions& fo = scenario.fusion_options;
  handeye::RecordingRefinementOptions ro = handeye::read_refine_options(scenario.calibration, scenario.file);
  handeye::apply_fusion_noise(fo, scenario.file, ro);
  handeye::RecordingObservations in;
  in.controller_1 = &d.measured.controller_1;
  in.controller_2 = &d.measured.controller_2;
  in.target_in_camera = &d.measured.target_in_camera;
  for (const ImageStamp& image : d.measured.images) in.image_stamps_s.push_back(image.t_s);
  for (const auto& [device, samples] : d.measured.imu) in.imu[device] = &samples;
  const handeye::RecordingRefinement r = handeye::refine_from_recording(in, prior, ro);

  RefineRow row;
  row.case_key = c.key;
  row.dataset = index;
  row.duration_s = d.duration_s;
  row.images = static_cast<long>(d.measured.images.size());
  row.target_views = static_cast<long>(d.measured.target_in_camera.size());
  set_error(d.T_H1_C, prior.T_H1_C, row.x1_start_mm, row.x1_start_deg);
  set_error(d.T_H1_C, r.T_H1_C, row.x1_refined_mm, row.x1_refined_deg);
  set_error(d.T_H2_C, prior.T_H2_C, row.x2_start_mm, row.x2_start_deg);
  set_error(d.T_H2_C, r.T_H2_C, row.x2_refined_mm, row.x2_refined_deg);
  const Vector6d e1_start = body_error(d.T_H1_C, prior.T_H1_C), e2_start = body_error(d.T_H2_C, prior.T_H2_C);
  const Vector6d e1 = body_error(d.T_H1_C, r.T_H1_C), e2 = body_error(d.T_H2_C, r.T_H2_C);
  const auto split = [](const Vector6d& a, const Vector6d& b, double& rel_mm, double& rel_deg, double& com_mm,
                        double& com_deg) {
    rel_mm = (b - a).head<3>().norm() * kMm;
    rel_deg = (b - a).tail<3>().norm() * kDeg;
    com_mm = (0.5 * (a + b)).head<3>().norm() * kMm;
    com_deg = (0.5 * (a + b)).tail<3>().norm() * kDeg;
  };
  split(e1_start, e2_start, row.relative_start_mm, row.relative_start_deg, row.common_start_mm, row.common_start_deg);
  split(e1, e2, row.relative_refined_mm, row.relative_refined_deg, row.common_refined_mm, row.common_refined_deg);
  set_error(d.T_W_B, target_through(d, prior.T_H1_C, prior.T_H2_C), row.target_start_mm, row.target_start_deg);
  set_error(d.T_W_B, r.T_W_B, row.target_refined_mm, row.target_refined_deg);
  row.offset_true_ms = scenario.rates.camera_time_offset_s * units::kMsPerS;
  row.offset_start_ms = prior.time_offset_s * units::kMsPerS;
  row.offset_refined_ms = r.time_offset_s * units::kMsPerS;
  row.offset_sigma_ms = std::sqrt(r.time_offset_variance_s2()) * units::kMsPerS;
  row.x1_nees = e1.dot(r.covariance_H1_C().ldlt().solve(e1));
  row.x2_nees = e2.dot(r.covariance_H2_C().ldlt().solve(e2));
  row.x1_predicted_mm = expected_gaussian_norm(r.covariance_H1_C().topLeftCorner<3, 3>()) * kMm;
  row.x2_predicted_mm = expected_gaussian_norm(r.covariance_H2_C().topLeftCorner<3, 3>()) * kMm;
  const auto [halved, within] = expected_shares(r.covariance.topLeftCorner<12, 12>(), 0.5 * delta_1.head<3>().norm(),
                                                0.5 * delta_2.head<3>().norm(), two_sigma_nees, d.seed);
  row.expected_halved = halved;
  row.expected_within_two_sigma = within;
  const Fused truth = fused_at_images(d, fo, d.T_H1_C, d.T_H2_C, scenario.rates.camera_time_offset_s);
  const Fused start = fused_at_images(d, fo, prior.T_H1_C, prior.T_H2_C, prior.time_offset_s);
  const Fused refined = fused_at_images(d, fo, r.T_H1_C, r.T_H2_C, r.time_offset_s);
  row.fused_true_mm = truth.mm;
  row.fused_true_deg = truth.deg;
  row.fused_true_valid = truth.valid;
  row.fused_start_mm = start.mm;
  row.fused_start_deg = start.deg;
  row.fused_start_valid = start.valid;
  row.fused_refined_mm = refined.mm;
  row.fused_refined_deg = refined.deg;
  row.fused_refined_valid = refined.valid;
  row.chi2_per_dof = r.dof > 0 ? r.chi2 / static_cast<double>(r.dof) : std::nan("");
  row.iterations = r.iterations;
  row.converged = r.converged;
  for (const auto& [reason, count] : r.rejected) {
    row.left_out += count;
    if (reason.size() >= 5 && reason.compare(reason.size() - 5, 5, "gated") == 0) row.gated += count;
  }
  return row;
}

}  // namespace

double mean_norm_3d(double b, double s) {
  const double l = b / s;
  if (l < 1e-8) return 2.0 * s * std::sqrt(2.0 / std::numbers::pi);
  return s *
         (std::sqrt(2.0 / std::numbers::pi) * std::exp(-0.5 * l * l) + (l + 1.0 / l) * std::erf(l / std::sqrt(2.0)));
}

Table4Perturbation table4_perturbation() {
  Table4Perturbation p;
  p.sim_mean_mm = paper::kSimCamerasMeanMm;
  p.real_mean_mm = paper::kRealCamerasMeanMm;
  p.sim_mean_deg = paper::kSimCamerasMeanDeg;
  p.real_mean_deg = paper::kRealCamerasMeanDeg;
  const double unit_mean = 2.0 * std::sqrt(2.0 / std::numbers::pi);  // E|n| of a standard normal in 3-D
  p.tracker_sigma_mm = p.sim_mean_mm / unit_mean;
  p.tracker_sigma_deg = p.sim_mean_deg / unit_mean;
  p.relative_mm = solve_offset(p.real_mean_mm, p.tracker_sigma_mm);
  p.relative_deg = solve_offset(p.real_mean_deg, p.tracker_sigma_deg);
  p.per_controller_mm = p.relative_mm / std::sqrt(2.0);
  p.per_controller_deg = p.relative_deg / std::sqrt(2.0);
  return p;
}

RefineExperimentResult run_refine_experiment(const ReproduceOptions& options) {
  RefineExperimentResult result;
  result.perturbation = table4_perturbation();
  result.filter = kFilter;
  result.two_sigma_nees = fusion::chi_square_quantile(std::erf(2.0 / std::sqrt(2.0)), 6.0);
  result.cases = {{"square", "the square's rotations", {5.0, 5.0, 10.0}},
                  {"rotating", "the calibration motion's rotations", {20.0, 20.0, 20.0}}};
  const sim::Scenario scenario = load_scenario_for(options, kScenario);
  result.scenario_files.push_back(scenario.file);
  result.time_offset_ms = scenario.rates.camera_time_offset_s * units::kMsPerS;
  const size_t datasets = static_cast<size_t>(scenario.dataset_count);
  result.rows.resize(result.cases.size() * datasets);
  parallel_for(result.rows.size(), options.jobs, [&](size_t task) {
    result.rows[task] = refine_one(options, result.cases[task / datasets], result.perturbation,
                                   static_cast<int>(task % datasets) + 1, result.two_sigma_nees);
  });
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT(
    "E10", "Calibration refined from the recording itself, from the error the paper's real tables imply",
    run_refine_experiment, report_refine_experiment);

}  // namespace camstick::experiments
