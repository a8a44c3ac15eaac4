// E1's run step: the rigid transform between the two controllers on the simulated square
// datasets, its distance and angle statistics and the closed-form prediction of the noise.
#include "experiments/tracking_analysis.h"

#include <fmt/format.h>

#include <cmath>

#include "core/eval/rigidity.h"
#include "core/geometry/so3.h"
#include "core/units.h"
#include "core/version.h"
#include "experiments/parallel.h"
#include "sim/noise.h"
#include "sim/simulator.h"

namespace camstick::experiments {

TrackingAnalysisResult run_tracking_analysis(const ReproduceOptions& options) {
  const sim::Scenario scenario = load_scenario_for(options, "paper_square.yaml");
  TrackingAnalysisResult result;
  result.scenario = scenario_facts(scenario);
  const auto noise = sim::make_tracker_noise(scenario)->gaussian();
  const Pose T_H1_H2 = scenario.stick.T_S_H1.inverse() * scenario.stick.T_S_H2;
  result.true_distance_m = T_H1_H2.translation().norm();
  result.true_distance_mm = T_H1_H2.translation().norm() * units::kMmPerM;
  result.true_angle_deg = so3::angle(T_H1_H2.linear()) * units::kDegPerRad;
  const Eigen::Vector3d true_axis = so3::log(T_H1_H2.linear()).normalized();

  // The datasets on the pool (ReproduceOptions::jobs), each filling its own row.
  result.datasets.resize(static_cast<size_t>(scenario.dataset_count));
  parallel_for(result.datasets.size(), options.jobs, [&](size_t slot) {
    const int index = static_cast<int>(slot) + 1;
    progress(options, "E1", fmt::format("dataset {}/{}", index, scenario.dataset_count));
    const std::shared_ptr<const sim::SimulatedDataset> dataset = default_dataset(options, "paper_square.yaml", index);
    const sim::SimulatedDataset& d = *dataset;
    const RigiditySeries series =
        rigidity_series(d.measured.controller_1, d.measured.controller_2, 1.5 / scenario.rates.tracking_hz);
    const RigidityStatistics stats = rigidity_statistics(series);
    const long n = stats.distance_m.count;

    // The unfolded angle: the true angle plus the error's component along the true axis
    // (first order). Samples where it passes 180 deg are the ones the fold reflected.
    std::vector<double> unfolded_deg;
    long folded = 0;
    for (size_t k = 0, j = 0; k < d.measured.controller_1.size() && j < d.measured.controller_2.size(); ++k, ++j) {
      const Pose T_meas = d.measured.controller_1[k].pose.inverse() * d.measured.controller_2[j].pose;
      const double along_axis = true_axis.dot(so3::log(T_H1_H2.linear().transpose() * T_meas.linear()));
      const double unfolded = result.true_angle_deg + along_axis * units::kDegPerRad;
      unfolded_deg.push_back(unfolded);
      if (unfolded > 180.0) ++folded;
    }

    TrackingAnalysisRow& row = result.datasets[slot];
    row.id = index;
    row.samples = n;
    row.duration_s = d.duration_s;
    row.distance_mean_mm = stats.distance_m.mean * units::kMmPerM;
    row.distance_max_dev_mm = stats.distance_m.max_deviation * units::kMmPerM;
    row.distance_std_mm = stats.distance_m.std * units::kMmPerM;
    row.angle_mean_deg = stats.angle_rad.mean * units::kDegPerRad;
    row.angle_max_dev_deg = stats.angle_rad.max_deviation * units::kDegPerRad;
    row.angle_std_deg = stats.angle_rad.std * units::kDegPerRad;
    row.angle_unfolded_std_deg = compute_statistics(unfolded_deg).std;
    row.angle_folded_samples = folded;
    if (noise) {
      row.predicted_distance_std_mm = std::sqrt(2.0) * noise->translation_sigma_m * units::kMmPerM;
      row.predicted_angle_std_deg = std::sqrt(2.0) * noise->rotation_sigma_rad * units::kDegPerRad;
      row.predicted_distance_max_dev_mm = expected_max_abs_gaussian(n, *row.predicted_distance_std_mm);
      row.predicted_angle_max_dev_deg = expected_max_abs_gaussian(n, *row.predicted_angle_std_deg);
    }
    row.rejected = series.rejected;

    if (index == 1 && options.figures) {
      const TimeSeries distance =
          deviation_series("distance deviation [mm]", series.t_s, series.distance_m, units::kMmPerM);
      const TimeSeries angle =
          deviation_series("angle deviation [deg]", series.t_s, series.angle_rad, units::kDegPerRad);
      result.figures.push_back(plot_deviation_over_time(
          options.out_dir, "e1_tracking_dataset1.png",
          fmt::format("E1: controller-to-controller transform, dataset 1 ({}, commit {})", scenario.name, git_commit()),
          {distance, angle}));
    }
  });
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT("E1", "Tracking analysis: rigid transform between the two controllers",
                                 run_tracking_analysis, report_tracking_analysis);

}  // namespace camstick::experiments
