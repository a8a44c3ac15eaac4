// E8: IMU-aided fusion against the pose-only filter and the smoother, on the paper's
// noise and through an occlusion of the physical tracker (experiments/imu_fusion_experiment.h).
#include "experiments/imu_fusion_experiment.h"

#include <fmt/format.h>

#include <cmath>

#include "core/fusion/consistency.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/offline_fusion.h"
#include "core/geometry/pose_ops.h"
#include "core/units.h"
#include "core/version.h"
#include "experiments/figures.h"
#include "experiments/fusion_evaluation.h"
#include "sim/imu/imu_config.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

constexpr double kBurnIn_s = 5.0;             // the filters' start-up transient (as E4)
constexpr double kOcclusion_s = 2.0;          // the length of the cover over controller 1
constexpr double kNoiseReduction = 10.0;      // the better IMU of the second case
constexpr double kPredictionSpacing_s = 0.1;  // between two covariance predictions of the error

sim::Scenario load_dataset_1(const ReproduceOptions& options, const std::string& file,
                             const std::vector<config::Override>& extra) {
  ReproduceOptions o = options;
  o.max_datasets = 1;
  o.overrides.insert(o.overrides.end(), extra.begin(), extra.end());
  return load_scenario_for(o, file);
}

/// Scores one run against the truth at its query stamps (evaluate_run), after the burn-in.
ImuFusionRow score(const std::string& case_key, const std::string& filter, bool causal, const fusion::FusionRun& run,
                   const Trajectory& truth, double occluded_from_s, double occluded_to_s) {
  ImuFusionRow row;
  row.case_key = case_key;
  row.filter = filter;
  row.causal = causal;
  row.imu_not_used = run.imu_not_used;
  double sum_predicted_mm = 0;
  long used = 0;
  double next_prediction_s = kBurnIn_s;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (truth[k].t_s < kBurnIn_s) continue;
    ++row.stamps;
    const fusion::CameraEstimate& estimate = run.estimates[k];
    if (!estimate.valid) {
      ++row.invalid;
      continue;
    }
    // Every kPredictionSpacing_s: the covariance changes over the filter's time constant,
    // and each E|e| is a 4000-point quadrature.
    if (truth[k].t_s >= next_prediction_s) {
      sum_predicted_mm += expected_gaussian_norm(estimate.covariance.topLeftCorner<3, 3>()) * units::kMmPerM;
      ++used;
      next_prediction_s = truth[k].t_s + kPredictionSpacing_s;
    }
  }
  if (used > 0) row.predicted_translation_mean_mm = sum_predicted_mm / static_cast<double>(used);
  const FusionErrors e = evaluate_run(run, truth);
  double sum_t = 0, sum_r = 0, sum_occluded = 0;
  long valid = 0, occluded = 0;
  std::vector<double> t_s, nees;
  for (size_t k = 0; k < e.t_s.size(); ++k) {
    if (e.t_s[k] < kBurnIn_s) continue;
    const double mm = e.translation_m[k] * units::kMmPerM;
    sum_t += mm;
    sum_r += e.rotation_rad[k] * units::kDegPerRad;
    row.translation_max_mm = std::max(row.translation_max_mm, mm);
    ++valid;
    if (e.t_s[k] >= occluded_from_s && e.t_s[k] < occluded_to_s) {
      sum_occluded += mm;
      row.occluded_translation_max_mm = occluded == 0 ? mm : std::max(row.occluded_translation_max_mm, mm);
      ++occluded;
    }
    t_s.push_back(e.t_s[k]);
    nees.push_back(e.nees[k]);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  row.translation_mean_mm = valid ? sum_t / valid : nan;
  row.rotation_mean_deg = valid ? sum_r / valid : nan;
  if (occluded > 0) row.occluded_translation_mean_mm = sum_occluded / occluded;
  const fusion::NeesSummary n = fusion::summarize_nees(t_s, nees, kBurnIn_s, 1.0);
  row.nees_mean = n.mean;
  row.nees_lower = n.bounds.lower;
  row.nees_upper = n.bounds.upper;
  row.nees_samples = n.samples;
  return row;
}

/// Translation error over time (mm), every 0.1 s, for the figure.
TimeSeries error_series(const std::string& label, const fusion::FusionRun& run, const Trajectory& truth) {
  TimeSeries s{label, {}, {}};
  for (size_t k = 0; k < truth.size(); k += 25) {
    const fusion::CameraEstimate& e = run.estimates[k];
    if (!e.valid) continue;
    s.t_s.push_back(truth[k].t_s);
    s.values.push_back(pose_error(truth[k].pose, e.T_W_C).translation_m * units::kMmPerM);
  }
  return s;
}

std::vector<double> stamps_of(const Trajectory& truth) {
  std::vector<double> t;
  t.reserve(truth.size());
  for (const StampedPose& s : truth) t.push_back(s.t_s);
  return t;
}

ImuFusionCase case_of(const std::string& key, const std::string& label, const sim::Scenario& s) {
  ImuFusionCase c;
  c.key = key;
  c.label = label;
  c.scenario_file = s.file;
  c.duration_s = s.durations_s.front();
  const sim::imu::ImuParameters p = sim::imu::imu_config(s).parameters;
  c.gyro_noise_deg_s_sqrt_hz = p.noise.gyro_noise_density * units::kDegPerRad;
  c.accel_noise_m_s2_sqrt_hz = p.noise.accel_noise_density;
  return c;
}

/// `estimator` (a filter, or the smoother over one) on dataset `d` with the input the
/// fusion gives it (fusion_input: the optical fixes for an IMU-aided filter when the
/// tracker gave them), scored at every tracking stamp; the run in `*run` when given.
ImuFusionRow run_scored(const std::string& case_key, const std::string& estimator, const sim::SimulatedDataset& d,
                        const fusion::FusionOptions& options, double occluded_from_s, double occluded_to_s,
                        fusion::FusionRun* run = nullptr) {
  const fusion::Estimator e = fusion::Estimator::parse(estimator);
  const fusion::FusionInput input = fusion::fusion_input(d.measured, e.filter, options);
  fusion::FusionRun r = fusion::run_estimator(e, input.stream, d.measured.imu_stream(), stamps_of(d.truth_camera),
                                              d.T_H1_C, d.T_H2_C, input.options);
  ImuFusionRow row = score(case_key, estimator, !e.smoothed, r, d.truth_camera, occluded_from_s, occluded_to_s);
  row.poses = input.source();
  if (run) *run = std::move(r);
  return row;
}

/// imu-eskf on dataset 1 of `scenario`, scored at every tracking stamp (no occlusion).
ImuFusionRow imu_eskf_on_dataset_1(const std::string& case_key, const sim::Scenario& scenario) {
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return run_scored(case_key, "imu-eskf", d, scenario.fusion_options, nan, nan);
}

/// The estimators of the consumer-IMU and lighthouse cases: the causal filters without and
/// with IMU, then the smoother over each.
std::vector<std::string> compared_estimators() {
  return {"eskf", "imu-eskf", fusion::smoother_name("eskf"), fusion::smoother_name("imu-eskf")};
}

}  // namespace

ImuFusionResult run_imu_fusion(const ReproduceOptions& options) {
  ImuFusionResult result;
  result.burn_in_s = kBurnIn_s;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // 1. The paper's noise with a consumer IMU on each controller.
  progress(options, "E8", "paper_square with the controllers' IMUs");
  const sim::Scenario consumer = load_dataset_1(options, "paper_square.yaml", {});
  result.scenario_files.push_back(consumer.file);
  result.cases.push_back(case_of("consumer_imu", "paper noise, consumer IMUs", consumer));
  {
    const sim::SimulatedDataset d = sim::simulate(consumer, 1);
    for (const std::string& estimator : compared_estimators()) {
      result.rows.push_back(run_scored("consumer_imu", estimator, d, consumer.fusion_options, nan, nan));
    }
  }

  // 2. The same motion and tracker noise with an IMU ten times quieter (simulated and
  //    assumed by the filter alike).
  progress(options, "E8", "paper_square with ten times less IMU noise");
  const ImuFusionCase& c1 = result.cases.front();
  const std::string quiet_keys =
      fmt::format("gyro_noise_density_deg_s_sqrt_hz: {:.17g}, accel_noise_density_m_s2_sqrt_hz: {:.17g}",
                  c1.gyro_noise_deg_s_sqrt_hz / kNoiseReduction, c1.accel_noise_m_s2_sqrt_hz / kNoiseReduction);
  const sim::Scenario better =
      load_dataset_1(options, "paper_square.yaml",
                     {{"imu", "{devices: [1, 2], " + quiet_keys + "}"}, {"fusion.imu", "{" + quiet_keys + "}"}});
  result.cases.push_back(case_of("low_noise_imu", "paper noise, IMUs with 10x less noise", better));
  result.rows.push_back(imu_eskf_on_dataset_1("low_noise_imu", better));

  // 3. The same consumer IMUs with a third one beside the camera (device 0), the
  //    paper's camera housing carries IMUs: the same controller IMU samples as case 1.
  progress(options, "E8", "paper_square with the controllers' and the camera's IMUs");
  const sim::Scenario with_camera = load_dataset_1(options, "paper_square.yaml", {{"imu.devices", "[0, 1, 2]"}});
  result.cases.push_back(case_of("camera_imu", "paper noise, consumer IMUs and one beside the camera", with_camera));
  result.rows.push_back(imu_eskf_on_dataset_1("camera_imu", with_camera));

  // 4. The physical tracker with controller 1 covered for 2 s, 40 % into the run.
  progress(options, "E8", "lighthouse_square with controller 1 covered");
  const double duration = load_dataset_1(options, "lighthouse_square.yaml", {}).durations_s.front();
  const double from = std::round(0.4 * duration * 10.0) / 10.0, to = from + kOcclusion_s;
  const sim::Scenario lighthouse =
      load_dataset_1(options, "lighthouse_square.yaml",
                     {{"world.covers", fmt::format("[{{controller: 1, from_s: {:.1f}, to_s: {:.1f}}}]", from, to)}});
  result.scenario_files.push_back(lighthouse.file);
  ImuFusionCase c3 = case_of("lighthouse_occlusion", "lighthouse tracker, controller 1 covered", lighthouse);
  c3.occlusion_from_s = from;
  c3.occlusion_to_s = to;
  result.cases.push_back(c3);
  {
    const sim::SimulatedDataset d = sim::simulate(lighthouse, 1);
    std::vector<TimeSeries> curves;
    for (const std::string& estimator : compared_estimators()) {
      fusion::FusionRun run;
      result.rows.push_back(
          run_scored("lighthouse_occlusion", estimator, d, lighthouse.fusion_options, from, to, &run));
      const fusion::Estimator e = fusion::Estimator::parse(estimator);
      curves.push_back(error_series(e.smoothed ? "RTS smoother over " + e.filter : e.filter, run, d.truth_camera));
    }
    if (options.figures) {
      result.figures.push_back(plot_error_over_time(
          options.out_dir, "e8_imu_occlusion.png",
          fmt::format("E8: camera translation error, {} dataset 1, controller 1 covered (commit {})", lighthouse.name,
                      git_commit()),
          "translation error [mm]", curves, from, to));
    }
  }
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT("E8", "IMU-aided fusion: with and without the controllers' IMUs, through an occlusion",
                                 run_imu_fusion, report_imu_fusion);

}  // namespace camstick::experiments
