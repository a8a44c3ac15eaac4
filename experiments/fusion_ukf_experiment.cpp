// E4's run step, with a perfect hand-eye calibration (the true X_1, X_2): the camera pose
// of each controller alone, their per-sample average, the paper's 15-D UKF, our
// error-state filter on SO(3) and its RTS smoother, against the true camera pose; NEES of
// the filters; a process-noise sweep.
#include "experiments/fusion_ukf_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

#include "core/errors.h"
#include "core/fusion/camera_measurement.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/units.h"
#include "core/version.h"
#include "experiments/estimators.h"
#include "experiments/fusion_evaluation.h"
#include "experiments/parallel.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

// NEES: skip the initial transient, then one sample per second (several filter time
// constants of about 0.2 s apart, so the samples are independent).
constexpr double kNeesBurnIn = 5.0, kNeesSpacing = 1.0;

/// JSON key of a filter name ("paper-ukf" -> "paper_ukf").
std::string key_of(std::string name) {
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

/// The paper's UKF with the process noise of our error-state filter: white angular
/// acceleration on the angular velocity, white jerk on the acceleration, nothing on the
/// other states (the same motion model): the ablation that separates structure from tuning.
fusion::FusionOptions tuned_paper_ukf(fusion::FusionOptions options) {
  auto& q = options.paper_ukf.process_noise_per_s;
  for (int i = 0; i < 15; ++i) {
    q[i] = i < 9 ? 0.0 : i < 12 ? options.eskf.angular_acceleration_psd_rad2_s3 : options.eskf.jerk_psd_m2_s5;
  }
  return options;
}

struct Row {
  std::string key, label;
  FusionErrors errors;
  bool nees = false;  ///< a filter with a covariance: its NEES goes into the consistency table
};

FusionColumn column_of(const Row& r) {
  FusionColumn c{r.key,
                 r.label,
                 r.errors.translation_mean_m * units::kMmPerM,
                 r.errors.rotation_mean_rad * units::kDegPerRad,
                 r.errors.invalid,
                 r.nees,
                 {}};
  if (r.nees) c.nees = fusion::summarize_nees(r.errors.t_s, r.errors.nees, kNeesBurnIn, kNeesSpacing);
  return c;
}

TimeSeries decimated(const std::string& label, const FusionErrors& e, const std::vector<double>& values, double scale,
                     size_t step) {
  TimeSeries s{label, {}, {}};
  for (size_t i = 0; i < e.t_s.size(); i += step) {
    s.t_s.push_back(e.t_s[i]);
    s.values.push_back(values[i] * scale);
  }
  return s;
}

/// The closed forms of the raw measurements into `row`: the camera covariance of each
/// controller (lever-arm propagation), of the average, (C1 + C2) / 4, and of the
/// information-weighted combination, what a filter that follows every sample reaches:
/// (C1^-1 + C2^-1)^-1.
void set_closed_forms(const sim::SimulatedDataset& d, const fusion::FusionOptions& fo, FusionUkfRow& row) {
  const Matrix6d C1 = fusion::propagate_to_camera(d.T_H1_C, fusion::controller_covariance(fo.controller_noise));
  const Matrix6d C2 = fusion::propagate_to_camera(d.T_H2_C, fusion::controller_covariance(fo.controller_noise));
  const Matrix6d Ca = 0.25 * (C1 + C2);
  const Matrix6d Cw = (C1.inverse() + C2.inverse()).inverse();
  const auto closed_mm = [](const Matrix6d& C) {
    return expected_gaussian_norm(C.topLeftCorner<3, 3>()) * units::kMmPerM;
  };
  const auto closed_deg = [](const Matrix6d& C) {
    return expected_gaussian_norm(C.bottomRightCorner<3, 3>()) * units::kDegPerRad;
  };
  row.closed_form_controller1_mm = closed_mm(C1);
  row.closed_form_controller2_mm = closed_mm(C2);
  row.closed_form_average_mm = closed_mm(Ca);
  row.closed_form_weighted_average_mm = closed_mm(Cw);
  row.closed_form_controller1_deg = closed_deg(C1);
  row.closed_form_controller2_deg = closed_deg(C2);
  row.closed_form_average_deg = closed_deg(Ca);
  row.closed_form_weighted_average_deg = closed_deg(Cw);
}

/// E4's figure of dataset `index`: the paper's UKF, the best filter and the smoother
/// against the truth; the figure's path.
std::string plot_figure(const ReproduceOptions& options, const sim::Scenario& scenario, const std::string& best,
                        int index, const FusionErrors& ukf, const FusionErrors& eskf, const FusionErrors& rts) {
  const size_t step = std::max<size_t>(1, static_cast<size_t>(std::lround(scenario.rates.tracking_hz / 25.0)));
  return plot_deviation_over_time(
      options.out_dir, fmt::format("e4_fusion_dataset{}.png", index),
      fmt::format("E4: camera pose error vs truth, dataset {} ({}, commit {})", index, scenario.name, git_commit()),
      {decimated("paper UKF [mm]", ukf, ukf.translation_m, units::kMmPerM, step),
       decimated("paper UKF [deg]", ukf, ukf.rotation_rad, units::kDegPerRad, step),
       decimated(best + " [mm]", eskf, eskf.translation_m, units::kMmPerM, step),
       decimated(best + " [deg]", eskf, eskf.rotation_rad, units::kDegPerRad, step),
       decimated("RTS smoother [mm]", rts, rts.translation_m, units::kMmPerM, step),
       decimated("RTS smoother [deg]", rts, rts.rotation_rad, units::kDegPerRad, step)});
}

/// One point of the process-noise sweep: the best filter on dataset 1 with the spectral
/// densities of `fo` times fj (jerk) and fa (angular acceleration).
ProcessNoisePoint sweep_point(const ReproduceOptions& options, const fusion::FusionOptions& fo, const std::string& best,
                              double fj, double fa) {
  progress(options, "E4",
           fmt::format("process-noise sweep on dataset 1: jerk x{:g}, angular acceleration x{:g}", fj, fa));
  const std::shared_ptr<const sim::SimulatedDataset> d1 = default_dataset(options, "paper_square.yaml", 1);
  std::vector<double> stamps1;
  for (const StampedPose& s : d1->truth_camera) stamps1.push_back(s.t_s);
  fusion::FusionOptions o = fo;
  o.eskf.jerk_psd_m2_s5 *= fj;
  o.eskf.angular_acceleration_psd_rad2_s3 *= fa;
  const FusionErrors e = evaluate_run(
      fusion::fuse(d1->measured.pose_stream(), stamps1, d1->T_H1_C, d1->T_H2_C, o, best), d1->truth_camera);
  return {fj,
          fa,
          o.eskf.jerk_psd_m2_s5,
          o.eskf.angular_acceleration_psd_rad2_s3,
          e.translation_mean_m * units::kMmPerM,
          e.rotation_mean_rad * units::kDegPerRad,
          fusion::summarize_nees(e.t_s, e.nees, kNeesBurnIn, kNeesSpacing)};
}

}  // namespace

FusionUkfResult run_fusion_ukf(const ReproduceOptions& options) {
  const sim::Scenario scenario = load_scenario_for(options, "paper_square.yaml");
  const fusion::FusionOptions fo = scenario.fusion_options;
  const fusion::FusionOptions tuned = tuned_paper_ukf(fo);
  FusionUkfResult result;
  result.scenario = scenario_facts(scenario);
  result.options = fo;
  result.nees_burn_in_s = kNeesBurnIn;
  result.nees_spacing_s = kNeesSpacing;
  const std::string best = fusion::kBestFilter;
  result.best_filter = best;
  result.best_filter_key = key_of(best);
  const int figure_dataset = std::min(2, scenario.dataset_count);
  result.figure_dataset = figure_dataset;

  // One task per dataset and per process-noise point, on the pool (ReproduceOptions::jobs):
  // each fills its own slot.
  std::vector<std::function<void()>> tasks;
  result.datasets.resize(static_cast<size_t>(scenario.dataset_count));
  std::vector<std::string> figures(result.datasets.size());
  for (int index = 1; index <= scenario.dataset_count; ++index)
    tasks.push_back([&, index] {
      progress(options, "E4", fmt::format("dataset {}/{}", index, scenario.dataset_count));
      const std::shared_ptr<const sim::SimulatedDataset> dataset = default_dataset(options, "paper_square.yaml", index);
      const sim::SimulatedDataset& d = *dataset;
      // Single controllers: the lever through which the rotation noise swings the camera.
      if (index == 1) result.lever_m = d.T_H1_C.translation().norm();
      const std::vector<PoseSample> stream = d.measured.pose_stream();
      // The scenario's IMU streams, for imu-eskf (the other filters never see them).
      const std::vector<ImuSample> imu = d.measured.imu_stream();
      std::vector<double> stamps, image_stamps;
      for (const StampedPose& s : d.truth_camera) stamps.push_back(s.t_s);
      for (const StampedPose& s : d.truth_camera_at_images) image_stamps.push_back(s.t_s);
      // A dozen runs over the same stream: its filter-independent checks are made once.
      const fusion::PreparedStream prepared(stream, d.T_H1_C, d.T_H2_C, fo);
      const auto run = [&](const std::string& name, const fusion::FusionOptions& o, const std::vector<double>& q) {
        return fusion::fuse(prepared, imu, q, d.T_H1_C, d.T_H2_C, o, name);
      };
      // Columns: the single controllers and the average first (they carry the closed forms),
      // then every other registered filter in the registry's order, the paper's UKF with our
      // process noise beside it, and the smoother after the best filter.
      std::vector<Row> rows;
      for (const std::string& name : baseline_filters()) {
        rows.push_back({name, name, evaluate_run(run(name, fo, stamps), d.truth_camera), false});
      }
      // The best filter answers the tracking and the image stamps in one run.
      const MergedQueries tracking_and_images = merge_queries({stamps, image_stamps});
      fusion::FusionRun best_run, best_images_run, smoother_images_run;
      for (const std::string& name : compared_filters()) {
        fusion::FusionRun filter_run;
        try {
          if (name == best) {
            std::vector<fusion::FusionRun> parts =
                tracking_and_images.split(run(name, fo, tracking_and_images.times_s));
            filter_run = std::move(parts[0]);
            best_images_run = std::move(parts[1]);
          } else {
            filter_run = run(name, fo, stamps);
          }
        } catch (const InputError& e) {
          // A registered filter this dataset cannot drive (e.g. one that needs IMU samples):
          // named in the report, not dropped silently. Any other error is a failure.
          if (index == 1) result.unavailable_filters[name] = e.what();  // dataset 1's task alone writes it
          continue;
        }
        rows.push_back({key_of(name), name, evaluate_run(filter_run, d.truth_camera), true});
        if (name == "paper-ukf") {
          rows.push_back({"paper_ukf_tuned", "paper-ukf, our Q",
                          evaluate_run(run("paper-ukf", tuned, stamps), d.truth_camera), true});
        }
        if (name == best) {
          best_run = filter_run;
          // One smoother run answers the tracking and the image stamps: the image stamps are
          // prediction-only nodes of its chain, which change the tracking answers by
          // rounding only (in the 10th digit), at half the cost of two runs.
          std::vector<fusion::FusionRun> smoothed =
              tracking_and_images.split(fusion::smooth(prepared, tracking_and_images.times_s, d.T_H1_C, d.T_H2_C, fo));
          rows.push_back({"smoother", "RTS smoother over " + best, evaluate_run(smoothed[0], d.truth_camera), true});
          smoother_images_run = std::move(smoothed[1]);
        }
      }
      const auto row_of = [&](const std::string& key) -> const Row& {
        for (const Row& r : rows) {
          if (r.key == key) return r;
        }
        throw std::logic_error("E4: no column " + key);
      };
      const FusionErrors best_images = evaluate_run(best_images_run, d.truth_camera_at_images);
      const FusionErrors smoother_images = evaluate_run(smoother_images_run, d.truth_camera_at_images);

      FusionUkfRow& row = result.datasets[static_cast<size_t>(index - 1)];
      row.id = index;
      row.duration_s = d.duration_s;
      row.samples = static_cast<long>(stamps.size());
      row.images = static_cast<long>(image_stamps.size());
      for (const Row& r : rows) row.columns.push_back(column_of(r));
      set_closed_forms(d, fo, row);
      row.best_filter_at_images_mm = best_images.translation_mean_m * units::kMmPerM;
      row.best_filter_at_images_deg = best_images.rotation_mean_rad * units::kDegPerRad;
      row.smoother_at_images_mm = smoother_images.translation_mean_m * units::kMmPerM;
      row.smoother_at_images_deg = smoother_images.rotation_mean_rad * units::kDegPerRad;
      row.best_filter_outliers = best_run.counters[fusion::Rejection::kOutlier];
      row.best_filter_rejected = best_run.counters.rejected_by_reason();

      if (index == figure_dataset && options.figures) {
        figures[static_cast<size_t>(index - 1)] =
            plot_figure(options, scenario, best, index, row_of("paper_ukf").errors, row_of(key_of(best)).errors,
                        row_of("smoother").errors);
      }
    });

  // Process-noise sweep of the error-state filter on dataset 1: error and consistency.
  constexpr double kSweepFactor = 10.0;
  result.sweep_factor = kSweepFactor;
  const std::vector<double> factors = {1.0 / kSweepFactor, 1.0, kSweepFactor};
  result.process_noise_sweep.resize(factors.size() * factors.size());
  // The centre point (both factors 1) is dataset 1's column of the best filter (same
  // filter, options and samples; the column's run also carries the IMU stream and the
  // image stamps, which eskf does not use and whose queries do not change it): not run twice.
  const size_t one = static_cast<size_t>(std::find(factors.begin(), factors.end(), 1.0) - factors.begin());
  if (one == factors.size()) throw std::logic_error("E4: the process-noise sweep has no factor 1");
  const size_t centre = one * factors.size() + one;
  for (size_t k = 0; k < result.process_noise_sweep.size(); ++k)
    tasks.push_back([&, k] {
      if (k == centre) return;
      result.process_noise_sweep[k] =
          sweep_point(options, fo, best, factors[k / factors.size()], factors[k % factors.size()]);
    });
  parallel_for(tasks.size(), options.jobs, [&](size_t i) { tasks[i](); });
  const auto& columns = result.datasets[0].columns;
  const auto best_column = std::find_if(columns.begin(), columns.end(),
                                        [&](const FusionColumn& c) { return c.key == result.best_filter_key; });
  if (best_column == columns.end()) throw std::logic_error("E4: no column of the best filter " + best);
  result.process_noise_sweep[centre] = {1.0,
                                        1.0,
                                        fo.eskf.jerk_psd_m2_s5,
                                        fo.eskf.angular_acceleration_psd_rad2_s3,
                                        best_column->mean_mm,
                                        best_column->mean_deg,
                                        best_column->nees};
  for (const std::string& figure : figures) {
    if (!figure.empty()) result.figures.push_back(figure);
  }
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT(
    "E4", "Fusion: the paper's UKF, our error-state filter and smoother vs. truth (perfect hand-eye)", run_fusion_ukf,
    report_fusion_ukf);

}  // namespace camstick::experiments
