#pragma once
/// E4, the paper's UKF analysis (Sec. 4.3) with a perfect hand-eye calibration, as a run
/// step and a report step. The run step fuses every square dataset with each controller
/// alone, their average, every registered filter (the paper's UKF also with our process
/// noise) and the RTS smoother, scores them against the true camera pose, and sweeps the
/// error-state filter's process noise on dataset 1; the report step tabulates the numbers
/// beside the paper's and explains them.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/fusion/consistency.h"
#include "core/fusion/options.h"
#include "experiments/common.h"
#include "experiments/experiment.h"

namespace camstick::experiments {

/// One estimator of one E4 dataset: its JSON key and table label, its mean errors over
/// the tracking stamps (mm, deg), the estimates flagged invalid and, for a filter with a
/// covariance, its NEES summary (dimensionless).
struct FusionColumn {
  std::string key, label;
  double mean_mm = 0, mean_deg = 0;
  long invalid = 0;
  bool has_nees = false;
  fusion::NeesSummary nees;  ///< when has_nees
};

/// One square dataset of E4: the columns in table order (controller1, controller2,
/// average, then the filters), the closed-form mean errors of the raw measurements (mm,
/// deg) of each controller, of their average and of their information-weighted
/// combination, the best filter and the smoother at the image stamps (mm, deg), and the
/// best filter's outlier and rejection counts.
struct FusionUkfRow {
  int id = 0;  ///< from 1
  double duration_s = 0;
  long samples = 0, images = 0;  ///< tracking stamps, image stamps
  std::vector<FusionColumn> columns;
  double closed_form_controller1_mm = 0, closed_form_controller2_mm = 0, closed_form_average_mm = 0;
  double closed_form_weighted_average_mm = 0;
  double closed_form_controller1_deg = 0, closed_form_controller2_deg = 0, closed_form_average_deg = 0;
  double closed_form_weighted_average_deg = 0;
  double best_filter_at_images_mm = 0, best_filter_at_images_deg = 0;
  double smoother_at_images_mm = 0, smoother_at_images_deg = 0;
  long best_filter_outliers = 0;
  std::map<std::string, long> best_filter_rejected;  ///< by reason
};

/// One point of the process-noise sweep on dataset 1: the factors applied to the
/// scenario's spectral densities, the densities (m^2/s^5, rad^2/s^3), the best filter's
/// mean errors (mm, deg) and NEES.
struct ProcessNoisePoint {
  double jerk_factor = 1, angular_acceleration_factor = 1;
  double jerk_psd_m2_s5 = 0, angular_acceleration_psd_rad2_s3 = 0;
  double mean_mm = 0, mean_deg = 0;
  fusion::NeesSummary nees;
};

/// What E4 measured: the scenario's facts and fusion settings, the best causal filter's
/// name, the registered filters that could not run (name -> why), the camera's lever below
/// controller 1 (m), the NEES method (burn-in and spacing, s), one row per dataset, the
/// sweep (its factor and points) and the figure written with the dataset it shows.
struct FusionUkfResult {
  ScenarioFacts scenario;
  fusion::FusionOptions options;  ///< the scenario's fusion options, which the prose and the JSON cite
  std::string best_filter;
  std::string best_filter_key;  ///< its JSON key ("paper-ukf" -> "paper_ukf")
  std::map<std::string, std::string> unavailable_filters;
  double lever_m = 0;
  double nees_burn_in_s = 0, nees_spacing_s = 0;
  std::vector<FusionUkfRow> datasets;
  double sweep_factor = 0;
  std::vector<ProcessNoisePoint> process_noise_sweep;
  int figure_dataset = 0;
  std::vector<std::string> figures;
};

FusionUkfResult run_fusion_ukf(const ReproduceOptions& options);

/// E4's JSON and Markdown from `result` alone.
ExperimentResult report_fusion_ukf(const FusionUkfResult& result);

}  // namespace camstick::experiments
