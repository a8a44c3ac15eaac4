// E9: the vive-real tracker noise fitted to the paper's real Tables 2 and 4, and the
// fusion on it beside the paper's real Table 5 (experiments/vive_real_fit.h).
#include "experiments/vive_real_fit.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "core/errors.h"
#include "core/eval/rigidity.h"
#include "core/fusion/offline_fusion.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/so3.h"
#include "core/io/yaml_map.h"
#include "core/system/interrupt.h"
#include "core/units.h"
#include "experiments/common.h"
#include "experiments/estimators.h"
#include "experiments/fusion_evaluation.h"
#include "experiments/paper_values.h"
#include "experiments/parallel.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

// NEES: the first seconds are the filters' start-up, not their steady state.
constexpr double kNeesBurnInS = 5.0;

/// The true controller trajectories of every dataset of the square, simulated once.
struct SquareTruth {
  std::vector<Trajectory> controller_1, controller_2;
  std::vector<std::uint64_t> seeds;
  Pose T_H1_C, T_H2_C;
  double tracking_hz = 0;
};

SquareTruth square_truth(const std::vector<std::shared_ptr<const sim::SimulatedDataset>>& datasets,
                         double tracking_hz) {
  SquareTruth t;
  for (const auto& d : datasets) {
    t.controller_1.push_back(d->truth_controller_1);
    t.controller_2.push_back(d->truth_controller_2);
    t.seeds.push_back(d->seed);
    t.T_H1_C = d->T_H1_C;
    t.T_H2_C = d->T_H2_C;
  }
  t.tracking_hz = tracking_hz;
  return t;
}

/// The truth through the model, drawn from the streams the simulator gives the profile
/// (NoiseStreams of the dataset seed and device), so a scenario with these parameters
/// and seeds simulates the very same samples.
Trajectory measured(const Trajectory& truth, const sim::CorrelatedPoseNoise& noise, std::uint64_t seed, int device) {
  const auto model = sim::make_correlated_noise(noise);
  sim::NoiseStreams streams(seed, device);
  Trajectory out;
  out.reserve(truth.size());
  for (const StampedPose& s : truth) {
    out.push_back({s.t_s, model->measure({s.t_s, device, s.pose, std::nullopt, true}, streams)->T_W_H});
  }
  return out;
}

/// The five statistics, each the mean over the datasets; the datasets on `jobs` threads,
/// summed in dataset order (the same bytes for any job count).
ViveRealStatistics statistics_on(const SquareTruth& truth, const sim::CorrelatedPoseNoise& noise, int jobs) {
  std::vector<std::array<double, 5>> per_dataset(truth.seeds.size());
  parallel_for(per_dataset.size(), jobs, [&](size_t k) {
    const Trajectory c1 = measured(truth.controller_1[k], noise, truth.seeds[k], 1);
    const Trajectory c2 = measured(truth.controller_2[k], noise, truth.seeds[k], 2);
    const RigidityStatistics r = rigidity_statistics(rigidity_series(c1, c2, 1.5 / truth.tracking_hz));
    double sum_mm = 0, sum_deg = 0;
    for (size_t i = 0; i < c1.size(); ++i) {
      const Pose T_C1_C2 = (c1[i].pose * truth.T_H1_C).inverse() * (c2[i].pose * truth.T_H2_C);
      sum_mm += T_C1_C2.translation().norm() * units::kMmPerM;
      sum_deg += so3::angle(T_C1_C2.linear()) * units::kDegPerRad;
    }
    per_dataset[k] = {r.distance_m.std * units::kMmPerM, r.distance_m.max_deviation * units::kMmPerM,
                      r.angle_rad.std * units::kDegPerRad, sum_mm / static_cast<double>(c1.size()),
                      sum_deg / static_cast<double>(c1.size())};
  });
  ViveRealStatistics s;
  const double n = static_cast<double>(truth.seeds.size());
  for (const auto& v : per_dataset) {
    for (int i = 0; i < 5; ++i) s.values[i] += v[i] / n;
  }
  return s;
}

sim::CorrelatedPoseNoise from_log(const double* x) {
  return {std::exp(x[0]), std::exp(x[1]), std::exp(x[2]), std::exp(x[3])};
}

/// Relative residuals of the five statistics against the paper's real means.
struct FitCost {
  const SquareTruth* truth;
  ViveRealStatistics target;
  int jobs = 1;
  bool operator()(const double* x, double* residual) const {
    system::throw_if_interrupted();
    const ViveRealStatistics s = statistics_on(*truth, from_log(x), jobs);
    for (int i = 0; i < 5; ++i) residual[i] = s.values[i] / target.values[i] - 1.0;
    return true;
  }
};

void paper_targets(ViveRealFitResult& r) {
  const auto range = [&](int i, double v) {
    r.target_min.values[i] = std::min(r.target_min.values[i], v);
    r.target_max.values[i] = std::max(r.target_max.values[i], v);
  };
  for (int i = 0; i < 5; ++i) {
    r.target_min.values[i] = 1e300;
    r.target_max.values[i] = -1e300;
  }
  for (int k = 0; k < 5; ++k) {
    range(0, paper::kRealTracking[k].std_mm);
    range(1, paper::kRealTracking[k].max_dev_mm);
    range(2, paper::kRealTracking[k].std_deg);
    range(3, paper::kRealCamerasMm[k].mean);
    range(4, paper::kRealCamerasDeg[k].mean);
  }
  r.target.values = {paper::mean_of(paper::kRealTracking, &paper::TrackingRow::std_mm),
                     paper::mean_of(paper::kRealTracking, &paper::TrackingRow::max_dev_mm),
                     paper::mean_of(paper::kRealTracking, &paper::TrackingRow::std_deg), paper::kRealCamerasMeanMm,
                     paper::kRealCamerasMeanDeg};
}

sim::CorrelatedPoseNoise scenario_profile(const sim::Scenario& s) {
  io::YamlMap m(s.tracker_noise.params, s.tracker_noise.file, s.tracker_noise.prefix);
  return sim::read_correlated_noise(m);
}

}  // namespace

ViveRealStatistics vive_real_statistics(const sim::Scenario& square, const sim::CorrelatedPoseNoise& noise) {
  std::vector<std::shared_ptr<const sim::SimulatedDataset>> datasets;
  for (int index = 1; index <= square.dataset_count; ++index) {
    datasets.push_back(
        std::make_shared<const sim::SimulatedDataset>(sim::simulate(square, index, sim::ImuStreams::kSkip)));
  }
  return statistics_on(square_truth(datasets, square.rates.tracking_hz), noise, 1);
}

ViveRealFitResult run_vive_real_fit(const ReproduceOptions& options) {
  ViveRealFitResult r;
  const sim::Scenario square = load_scenario_for(options, "paper_square.yaml");
  const sim::Scenario fitted = load_scenario_for(options, "vive_real_square.yaml");
  if (fitted.tracker_noise.kind != "vive-real") {
    throw InputError(fitted.file + ": tracker_noise.profile '" + fitted.tracker_noise.kind +
                     "' (expected 'vive-real')");
  }
  r.square_file = square.file;
  r.fitted_file = fitted.file;
  r.datasets = square.dataset_count;
  paper_targets(r);
  progress(options, "E9", fmt::format("truth of {} datasets", square.dataset_count));
  std::vector<std::shared_ptr<const sim::SimulatedDataset>> square_datasets(static_cast<size_t>(square.dataset_count));
  parallel_for(square_datasets.size(), options.jobs, [&](size_t k) {
    square_datasets[k] = default_dataset(options, "paper_square.yaml", static_cast<int>(k) + 1);
  });
  const SquareTruth truth = square_truth(square_datasets, square.rates.tracking_hz);
  square_datasets.clear();  // the truth is copied out; the shared datasets stay in the run's cache

  // Start: the paper's stated noise sizes, with a correlation time of one tenth of a second.
  r.start = {paper::kNoiseMm / units::kMmPerM, paper::kNoiseDeg * units::kRadPerDeg,
             paper::kNoiseDeg * units::kRadPerDeg, 0.1};
  double x[4] = {std::log(r.start.translation_sigma_m), std::log(r.start.tilt_sigma_rad),
                 std::log(r.start.yaw_sigma_rad), std::log(r.start.correlation_time_s)};
  progress(options, "E9", "least-squares fit of the four parameters");
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::NumericDiffCostFunction<FitCost, ceres::CENTRAL, 5, 4>(new FitCost{&truth, r.target, options.jobs}),
      nullptr, x);
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = 40;
  solver.function_tolerance = 1e-8;
  solver.num_threads = 1;  // the cost is a simulation; one thread keeps the run's bytes fixed
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  r.fitted = from_log(x);
  r.iterations = static_cast<int>(summary.iterations.size());
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.in_scenario = scenario_profile(fitted);
  r.at_start = statistics_on(truth, r.start, options.jobs);
  r.at_fit = statistics_on(truth, r.fitted, options.jobs);
  r.at_scenario = statistics_on(truth, r.in_scenario, options.jobs);

  // The fusion on the fitted scenario, at the image stamps, as the paper's Table 5 is.
  const fusion::FusionOptions fo = fitted.fusion_options;
  r.max_position_sigma_m = fo.max_position_sigma_m;
  r.max_rotation_sigma_rad = fo.max_rotation_sigma_rad;
  const auto& q = fo.paper_ukf.process_noise_per_s;
  r.paper_ukf_position_q_m2_s = std::min({q[0], q[1], q[2]});
  r.tracking_interval_s = 1.0 / fitted.rates.tracking_hz;
  r.nees_burn_in_s = kNeesBurnInS;
  r.fusion_correlation_time_s = fo.controller_noise.correlation_time_s;
  r.nees_spacing_s = std::max(1.0, 5.0 * r.in_scenario.correlation_time_s);
  std::map<std::string, ViveRealFusionRow> rows;
  // The causal filters, then the RTS smoother over each smoothable one.
  const std::vector<std::string> filters = vive_real_estimators();
  // Every (dataset, filter) run on the pool, then summed in dataset order as one pass would.
  const size_t n_filters = filters.size();
  std::vector<FusionErrors> errors(static_cast<size_t>(fitted.dataset_count) * n_filters);
  std::vector<std::shared_ptr<const sim::SimulatedDataset>> fitted_datasets(static_cast<size_t>(fitted.dataset_count));
  parallel_for(fitted_datasets.size(), options.jobs, [&](size_t k) {
    progress(options, "E9", fmt::format("simulate {} dataset {}/{}", fitted.name, k + 1, fitted.dataset_count));
    // Only E9 reads these: simulated here, not kept in the run's cache. A scenario of its
    // own per task (yaml-cpp nodes are not safe to read from two threads).
    fitted_datasets[k] = std::make_shared<const sim::SimulatedDataset>(
        sim::simulate(load_scenario_for(options, "vive_real_square.yaml"), static_cast<int>(k) + 1));
  });
  parallel_for(errors.size(), options.jobs, [&](size_t task) {
    const sim::SimulatedDataset& d = *fitted_datasets[task / n_filters];
    const std::string& filter = filters[task % n_filters];
    progress(
        options, "E9",
        fmt::format("fusion on {} dataset {}/{}: {}", fitted.name, task / n_filters + 1, fitted.dataset_count, filter));
    std::vector<double> stamps;
    for (const StampedPose& s : d.truth_camera_at_images) stamps.push_back(s.t_s);
    errors[task] = evaluate_run(fusion::run_estimator(fusion::Estimator::parse(filter), d.measured.pose_stream(),
                                                      d.measured.imu_stream(), stamps, d.T_H1_C, d.T_H2_C, fo),
                                d.truth_camera_at_images);
  });
  std::map<std::string, double> nees_sum;
  for (size_t task = 0; task < errors.size(); ++task) {
    const FusionErrors& e = errors[task];
    ViveRealFusionRow& row = rows[filters[task % n_filters]];
    const fusion::NeesSummary n = fusion::summarize_nees(e.t_s, e.nees, r.nees_burn_in_s, r.nees_spacing_s);
    row.nees_samples += n.samples;
    nees_sum[filters[task % n_filters]] += n.mean * static_cast<double>(n.samples);
    row.filter = filters[task % n_filters];
    row.images += static_cast<long>(fitted_datasets[task / n_filters]->truth_camera_at_images.size());
    row.invalid += e.invalid;
    for (const auto& [status, n] : e.invalid_by_status) row.invalid_by_status[status] += n;
    for (size_t k = 0; k < e.t_s.size(); ++k) {
      row.mean_mm += e.translation_m[k] * units::kMmPerM;
      row.mean_deg += e.rotation_rad[k] * units::kDegPerRad;
    }
  }
  for (const std::string& filter : filters) {
    ViveRealFusionRow row = rows[filter];
    const double valid = static_cast<double>(row.images - row.invalid);
    row.mean_mm = valid > 0 ? row.mean_mm / valid : std::nan("");
    row.mean_deg = valid > 0 ? row.mean_deg / valid : std::nan("");
    if (row.nees_samples > 0) {
      row.nees_mean = nees_sum[filter] / static_cast<double>(row.nees_samples);
      row.nees_bounds = fusion::chi_square_mean_bounds(6.0, row.nees_samples, 0.95);
    }
    r.fusion.push_back(row);
  }
  return r;
}

CAMSTICK_REGISTER_RUN_AND_REPORT("E9",
                                 "The vive-real tracker noise fitted to the paper's real tables, and the fusion on it",
                                 run_vive_real_fit, report_vive_real_fit);

}  // namespace camstick::experiments
