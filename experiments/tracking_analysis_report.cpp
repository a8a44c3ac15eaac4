// E1's report step: the tables of the controller-to-controller transform beside the
// paper's values and the closed form, and why ours and the paper's differ.
#include <fmt/format.h>

#include <cmath>

#include "core/eval/statistics.h"
#include "core/units.h"
#include "experiments/json_rows.h"
#include "experiments/paper_values.h"
#include "experiments/tracking_analysis.h"

namespace camstick::experiments {

CAMSTICK_JSON_ROW(TrackingAnalysisRow, id, samples, duration_s, distance_mean_mm, distance_max_dev_mm, distance_std_mm,
                  angle_mean_deg, angle_max_dev_deg, angle_std_deg, angle_unfolded_std_deg, angle_folded_samples,
                  predicted_distance_std_mm, predicted_angle_std_deg, predicted_distance_max_dev_mm,
                  predicted_angle_max_dev_deg, rejected)

namespace {

using paper::kSimTrackingMaxDevDeg;
using paper::kSimTrackingMaxDevMm;
using paper::kSimTrackingStdDeg;
using paper::kSimTrackingStdMm;

/// Number of samples n for which the expected maximum |deviation| of n Gaussian draws of
/// std sigma equals max_dev: what the paper's max deviation says about its sample count.
double samples_for_expected_max(double max_dev, double sigma) {
  double lo = 0.0, hi = 8.0;  // log10(n)
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (expected_max_abs_gaussian(static_cast<long>(std::pow(10.0, mid)), sigma) < max_dev) lo = mid;
    else hi = mid;
  }
  return std::pow(10.0, 0.5 * (lo + hi));
}

/// A dataset's row, with the true transform of the run beside it.
nlohmann::json row_json(const TrackingAnalysisRow& r, const TrackingAnalysisResult& result) {
  nlohmann::json row = r;
  row["true_distance_mm"] = result.true_distance_mm;
  row["true_angle_deg"] = result.true_angle_deg;
  return row;
}

/// "**Why ours and the paper's differ.**": the closed forms against ours and the paper's,
/// the maximum deviation's sample count, the fold near 180 deg, the mean distance.
/// mean_std_mm, mean_std_deg: the means over the datasets; total_folded: folded samples.
std::string why_ours_differ(const TrackingAnalysisResult& r, double mean_std_mm, double mean_std_deg, long total_folded,
                            Cited& cite) {
  const ScenarioFacts& scenario = r.scenario;
  const std::optional<double>& sigma_m = scenario.tracker_noise_sigma_m;
  const std::optional<double>& sigma_rad = scenario.tracker_noise_sigma_rad;
  const bool noise = sigma_m && sigma_rad;
  const double true_distance_mm = r.true_distance_mm, true_angle_deg = r.true_angle_deg;
  const long n1 = r.datasets.at(0).samples;
  std::string md;
  md += "**Why ours and the paper's differ.**\n\n";
  if (noise) {
    const double sigma_mm = *sigma_m * units::kMmPerM;
    const double sigma_deg = *sigma_rad * units::kDegPerRad;
    const double pred_std_mm = std::sqrt(2.0) * sigma_mm, pred_std_deg = std::sqrt(2.0) * sigma_deg;
    const double std_vs_closed_percent = 100.0 * (mean_std_mm / pred_std_mm - 1.0);
    cite("std_vs_closed_form_percent", std_vs_closed_percent, 1);
    md += fmt::format(
        "- *Standard deviation.* To first order the distance error is u.(R rho_2 - rho_1) (u the unit vector "
        "between the controllers; H1's rotation noise moves H2 perpendicular to u and drops out), so its std is "
        "sqrt(2) x {:g} mm = {} mm; ours is {} mm ({:+.1f} %). The angle error is the component of phi_2 - R^T phi_1 "
        "along the rotation axis: sqrt(2) x {:g} deg = {} deg; ours {} deg.",
        sigma_mm, cite("closed_form_std_mm", pred_std_mm, 3), fixed(mean_std_mm, 3), std_vs_closed_percent, sigma_deg,
        cite("closed_form_std_deg", pred_std_deg, 3), fixed(mean_std_deg, 3));
    // The paper's simulated std against the closed form of the noise it states.
    const double paper_pred_mm = std::sqrt(2.0) * paper::kNoiseMm, paper_pred_deg = std::sqrt(2.0) * paper::kNoiseDeg;
    const double below_mm = 100.0 * (1.0 - kSimTrackingStdMm / paper_pred_mm);
    const double below_deg = 100.0 * (1.0 - kSimTrackingStdDeg / paper_pred_deg);
    const bool paper_below = kSimTrackingStdMm < paper_pred_mm && kSimTrackingStdDeg < paper_pred_deg;
    md += fmt::format(
        " The paper's simulated {} mm / {} deg are {} % / {} % {} the closed forms of the noise it states "
        "({:g} mm, {:g} deg per axis: {} mm / {} deg){}\n",
        fixed(kSimTrackingStdMm), fixed(kSimTrackingStdDeg),
        cite("paper_std_below_closed_form_percent_mm", std::abs(below_mm), 0),
        cite("paper_std_below_closed_form_percent_deg", std::abs(below_deg), 0), paper_below ? "below" : "off",
        paper::kNoiseMm, paper::kNoiseDeg, cite("paper_closed_form_std_mm", paper_pred_mm, 3),
        cite("paper_closed_form_std_deg", paper_pred_deg, 3),
        paper_below ? "; a simulation that added that noise to both controllers cannot give less than sqrt(2) times "
                      "it in expectation, so the paper's simulated noise was probably smaller or not applied to both "
                      "controllers on all axes (it does not say)."
                    : ".");
  }
  const double paper_sigmas = kSimTrackingMaxDevMm / kSimTrackingStdMm;
  const double paper_n = samples_for_expected_max(kSimTrackingMaxDevMm, kSimTrackingStdMm);
  md += fmt::format(
      "- *Maximum deviation.* It grows with the number of samples: E[max] of n Gaussian draws is {} sigma for our "
      "n = {} (dataset 1). The paper's {} mm at its {} mm sigma is {} sigma, which a Gaussian reaches in expectation "
      "after about {} samples{}.\n",
      cite("expected_max_sigmas_dataset1", expected_max_abs_gaussian(n1, 1.0)), n1, fixed(kSimTrackingMaxDevMm),
      fixed(kSimTrackingStdMm), cite("paper_max_dev_sigmas", paper_sigmas),
      cite("paper_equivalent_samples", paper_n, 0),
      paper_n < static_cast<double>(n1)
          ? fmt::format(": fewer than our {}, so its simulation ran at a lower rate than our {:g} Hz or over fewer "
                        "samples (the rate is not stated); hence our larger maxima at a similar sigma",
                        n1, scenario.tracking_hz)
          : fmt::format(", not fewer than our {}", n1));
  if (noise) {
    const double sigma_angle_deg = std::sqrt(2.0) * *sigma_rad * units::kDegPerRad;
    double paper_lo = 180.0, paper_hi = 0.0;
    for (const paper::TrackingRow& row : paper::kRealTracking) {
      paper_lo = std::min(paper_lo, row.mean_deg);
      paper_hi = std::max(paper_hi, row.mean_deg);
    }
    md += fmt::format(
        "- *The fold near 180 deg.* The controllers are turned {:.2f} deg to each other, {} deg from 180 deg, i.e. "
        "{} sigma of the angle noise. An angle is reported in [0, 180], so errors that would carry it past 180 deg "
        "are reflected: {} of all samples here. Reflection pulls those samples back toward the mean, so the folded "
        "std cannot exceed the unfolded one; had the controllers been turned exactly 180 deg to each other, the angle "
        "would be |N(0, sigma)| folded at 180 and its std would drop to sqrt(1 - 2/pi) = {} sigma. The paper's real "
        "mean angles lie between {} and {} deg ({}).\n",
        true_angle_deg, cite("angle_from_180_deg", 180.0 - true_angle_deg),
        cite("angle_from_180_sigmas", (180.0 - true_angle_deg) / sigma_angle_deg, 1), total_folded,
        cite("folded_normal_std_factor", std::sqrt(1.0 - 2.0 / M_PI)), fixed(paper_lo), fixed(paper_hi),
        paper::ref(paper::Table::kRealTracking));
    md += fmt::format(
        "- *Mean distance.* Ours is the geometry we chose, {:.2f} mm, the mean of the paper's real table being {} mm; "
        "rotation noise adds a second-order bias of sigma_phi^2 x |t| = {} mm.\n",
        true_distance_mm, fixed(paper::mean_of(paper::kRealTracking, &paper::TrackingRow::mean_mm)),
        cite("rotation_noise_distance_bias_mm", *sigma_rad * *sigma_rad * r.true_distance_m * units::kMmPerM, 4));
  }
  return md;
}

}  // namespace

ExperimentResult report_tracking_analysis(const TrackingAnalysisResult& r) {
  const ScenarioFacts& scenario = r.scenario;
  const std::optional<double>& sigma_m = scenario.tracker_noise_sigma_m;
  const std::optional<double>& sigma_rad = scenario.tracker_noise_sigma_rad;
  const bool noise = sigma_m && sigma_rad;
  const double true_distance_mm = r.true_distance_mm, true_angle_deg = r.true_angle_deg;
  ExperimentResult result;
  result.scenarios = {scenario.file};
  result.figures = r.figures;

  nlohmann::json datasets = nlohmann::json::array();
  std::string distance_rows, angle_rows;
  double sum_std_mm = 0, sum_max_mm = 0, sum_std_deg = 0, sum_max_deg = 0, sum_pred_max_mm = 0;
  long total_folded = 0;
  for (const TrackingAnalysisRow& row : r.datasets) {
    datasets.push_back(row_json(row, r));
    total_folded += row.angle_folded_samples;
    if (noise) sum_pred_max_mm += *row.predicted_distance_max_dev_mm;
    sum_std_mm += row.distance_std_mm;
    sum_max_mm += row.distance_max_dev_mm;
    sum_std_deg += row.angle_std_deg;
    sum_max_deg += row.angle_max_dev_deg;

    const int index = row.id;
    const paper::TrackingRow* paper = index <= 5 ? &paper::kRealTracking[index - 1] : nullptr;
    const auto paper_cell = [&](double v) { return paper ? fixed(v) : std::string("—"); };
    distance_rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", index, row.samples,
                                 fixed(row.distance_mean_mm), fixed(row.distance_max_dev_mm),
                                 fixed(row.distance_std_mm), noise ? fixed(*row.predicted_distance_max_dev_mm) : "—",
                                 noise ? fixed(*row.predicted_distance_std_mm) : "—",
                                 paper_cell(paper ? paper->max_dev_mm : 0), paper_cell(paper ? paper->std_mm : 0));
    angle_rows +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", index, fixed(row.angle_mean_deg),
                    fixed(row.angle_max_dev_deg, 3), fixed(row.angle_std_deg, 3), fixed(row.angle_unfolded_std_deg, 3),
                    row.angle_folded_samples, noise ? fixed(*row.predicted_angle_std_deg, 3) : "—",
                    paper_cell(paper ? paper->max_dev_deg : 0), paper_cell(paper ? paper->std_deg : 0));
  }
  const double count = scenario.dataset_count;
  nlohmann::json paper;
  paper["distance_max_dev_mm"] = kSimTrackingMaxDevMm;
  paper["distance_std_mm"] = kSimTrackingStdMm;
  paper["angle_max_dev_deg"] = kSimTrackingMaxDevDeg;
  paper["angle_std_deg"] = kSimTrackingStdDeg;
  nlohmann::json paper_real = paper::values_json()["real_tracking"]["rows"];
  result.json["datasets"] = datasets;
  result.json["paper"] = paper;
  result.json["paper_real"] = paper_real;
  const double mean_std_mm = sum_std_mm / count, mean_max_mm = sum_max_mm / count;
  const double mean_std_deg = sum_std_deg / count, mean_max_deg = sum_max_deg / count;
  result.json["mean"] = {{"distance_std_mm", mean_std_mm},
                         {"distance_max_dev_mm", mean_max_mm},
                         {"angle_std_deg", mean_std_deg},
                         {"angle_max_dev_deg", mean_max_deg}};
  result.json["scenario"] = scenario_json(scenario);
  result.json["mean"]["angle_folded_samples"] = total_folded;
  result.json["true_distance_mm"] = true_distance_mm;
  result.json["true_angle_deg"] = true_angle_deg;
  Cited cite(result.json["cited"]);

  std::string md;
  md += fmt::format(
      "Scenario `{}`: {} datasets of {} s, tracking at {:g} Hz (a choice: the paper does not state its "
      "simulation rate), tracker noise `{}` ({} mm and {} deg per axis, a body-frame perturbation). "
      "True controller-to-controller transform: {:.2f} mm, {:.2f} deg.\n\n",
      scenario.name, scenario.dataset_count, fmt::join(scenario.durations_s, "/"), scenario.tracking_hz,
      scenario.tracker_noise_kind, noise ? fmt::format("{:g}", *sigma_m * units::kMmPerM) : "-",
      noise ? fmt::format("{:g}", *sigma_rad * units::kDegPerRad) : "-", true_distance_mm, true_angle_deg);
  md += fmt::format(
            "Distance between the controllers |t_H1_H2| (mm); closed form: sigma = sqrt(2) x per-axis noise, "
            "E[max] for n Gaussian samples; paper columns: the paper's real table ({}; its simulated table is "
            "not printed, only means, {}).\n\n",
            paper::ref(paper::Table::kRealTracking), paper::ref(paper::Section::kTrackingAnalysis)) +
        "| dataset | samples | mean | max dev | std | closed-form E[max dev] | closed-form std | paper real max dev | "
        "paper real std |\n"
        "|---|---|---|---|---|---|---|---|---|\n" +
        distance_rows;
  md += fmt::format("| **mean** | | | **{}** | **{}** | {} | | paper sim: **{}** | paper sim: **{}** |\n\n",
                    fixed(mean_max_mm), fixed(mean_std_mm), fixed(sum_pred_max_mm / count), fixed(kSimTrackingMaxDevMm),
                    fixed(kSimTrackingStdMm));
  md +=
      "Rotation angle of R_H1_H2 (deg), folded to [0, 180]; `unfolded std` is the std of the true angle "
      "plus the error along the true axis, `folded` the samples whose angle the fold reflected.\n\n"
      "| dataset | mean | max dev | std | unfolded std | folded | closed-form std | paper real max dev | paper real "
      "std |\n"
      "|---|---|---|---|---|---|---|---|---|\n" +
      angle_rows;
  md += fmt::format("| **mean** | | **{}** | **{}** | | {} | | paper sim: **{}** | paper sim: **{}** |\n\n",
                    fixed(mean_max_deg, 3), fixed(mean_std_deg, 3), total_folded, fixed(kSimTrackingMaxDevDeg),
                    fixed(kSimTrackingStdDeg));

  md += why_ours_differ(r, mean_std_mm, mean_std_deg, total_folded, cite);
  if (!result.figures.empty()) md += fmt::format("\n![E1 dataset 1]({})\n", result.figures.front());
  result.markdown = md;
  return result;
}

}  // namespace camstick::experiments
