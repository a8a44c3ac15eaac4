#pragma once
/// E1, the paper's tracking analysis (Sec. 4.1), as a run step and a report step. The
/// run step simulates the square datasets and measures the rigid transform between the
/// two controllers; the report step turns its numbers into E1's JSON and Markdown beside
/// the paper's values and the closed-form prediction of the noise model.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"

namespace camstick::experiments {

/// One square dataset of E1: the statistics of the distance |t_H1_H2| (mm) and of the
/// rotation angle of R_H1_H2 (deg, folded to [0, 180]) over its tracking samples, the
/// std of the unfolded angle and the samples the fold reflected, and, when the tracker
/// noise is Gaussian, the closed-form std and expected maximum deviation.
struct TrackingAnalysisRow {
  int id = 0;         ///< dataset number, from 1
  long samples = 0;   ///< matched tracking samples
  double duration_s = 0.0;
  double distance_mean_mm = 0.0, distance_max_dev_mm = 0.0, distance_std_mm = 0.0;
  double angle_mean_deg = 0.0, angle_max_dev_deg = 0.0, angle_std_deg = 0.0;
  double angle_unfolded_std_deg = 0.0;  ///< true angle plus the error along the true axis
  long angle_folded_samples = 0;        ///< samples whose unfolded angle passes 180 deg
  std::optional<double> predicted_distance_std_mm, predicted_angle_std_deg;          ///< sqrt(2) x sigma
  std::optional<double> predicted_distance_max_dev_mm, predicted_angle_max_dev_deg;  ///< E[max] of `samples` draws
  std::map<std::string, long> rejected;  ///< samples of controller 1 without a partner, by reason
};

/// What E1 measured: the scenario's facts, the true controller-to-controller transform
/// (its distance in m and mm, its angle in deg), one row per dataset and the figure it
/// wrote (relative to the output directory; none without figures).
struct TrackingAnalysisResult {
  ScenarioFacts scenario;
  double true_distance_m = 0.0, true_distance_mm = 0.0, true_angle_deg = 0.0;
  std::vector<TrackingAnalysisRow> datasets;
  std::vector<std::string> figures;
};

/// Simulates paper_square.yaml under `options` and measures every dataset.
TrackingAnalysisResult run_tracking_analysis(const ReproduceOptions& options);

/// E1's JSON and Markdown from `result` alone.
ExperimentResult report_tracking_analysis(const TrackingAnalysisResult& result);

}  // namespace camstick::experiments
