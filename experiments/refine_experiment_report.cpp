// E10's report step: the table and the sentences from RefineExperimentResult alone.
#include <fmt/format.h>

#include <cmath>

#include "core/fusion/chi_square.h"
#include "experiments/paper_values.h"
#include "experiments/refine_experiment.h"

namespace camstick::experiments {
namespace {

std::string arrow(double from, double to, int decimals) { return fixed(from, decimals) + " → " + fixed(to, decimals); }

nlohmann::json row_json(const RefineRow& r) {
  return {{"id", r.dataset},
          {"case", r.case_key},
          {"duration_s", r.duration_s},
          {"images", r.images},
          {"target_views", r.target_views},
          {"x1_start_mm", r.x1_start_mm},
          {"x1_start_deg", r.x1_start_deg},
          {"x1_refined_mm", r.x1_refined_mm},
          {"x1_refined_deg", r.x1_refined_deg},
          {"x2_start_mm", r.x2_start_mm},
          {"x2_start_deg", r.x2_start_deg},
          {"x2_refined_mm", r.x2_refined_mm},
          {"x2_refined_deg", r.x2_refined_deg},
          {"relative_start_mm", r.relative_start_mm},
          {"relative_refined_mm", r.relative_refined_mm},
          {"relative_start_deg", r.relative_start_deg},
          {"relative_refined_deg", r.relative_refined_deg},
          {"common_start_mm", r.common_start_mm},
          {"common_refined_mm", r.common_refined_mm},
          {"common_start_deg", r.common_start_deg},
          {"common_refined_deg", r.common_refined_deg},
          {"target_start_mm", r.target_start_mm},
          {"target_start_deg", r.target_start_deg},
          {"target_refined_mm", r.target_refined_mm},
          {"target_refined_deg", r.target_refined_deg},
          {"offset_true_ms", r.offset_true_ms},
          {"offset_start_ms", r.offset_start_ms},
          {"offset_refined_ms", r.offset_refined_ms},
          {"offset_sigma_ms", r.offset_sigma_ms},
          {"x1_nees", r.x1_nees},
          {"x2_nees", r.x2_nees},
          {"x1_predicted_mm", r.x1_predicted_mm},
          {"x2_predicted_mm", r.x2_predicted_mm},
          {"expected_halved", r.expected_halved},
          {"expected_within_two_sigma", r.expected_within_two_sigma},
          {"fused_true_mm", r.fused_true_mm},
          {"fused_start_mm", r.fused_start_mm},
          {"fused_refined_mm", r.fused_refined_mm},
          {"fused_true_deg", r.fused_true_deg},
          {"fused_start_deg", r.fused_start_deg},
          {"fused_refined_deg", r.fused_refined_deg},
          {"fused_true_valid", r.fused_true_valid},
          {"fused_start_valid", r.fused_start_valid},
          {"fused_refined_valid", r.fused_refined_valid},
          {"chi2_per_dof", r.chi2_per_dof},
          {"iterations", r.iterations},
          {"converged", r.converged},
          {"left_out", r.left_out},
          {"gated", r.gated}};
}

/// Means over a case's rows.
struct CaseSummary {
  long datasets = 0, within_two_sigma = 0, halved = 0, fused_lower = 0, converged = 0;
  long views = 0, images = 0;
  double x1_start_mm = 0, x1_refined_mm = 0, x2_start_mm = 0, x2_refined_mm = 0;
  double x1_start_deg = 0, x1_refined_deg = 0, x2_start_deg = 0, x2_refined_deg = 0;
  double relative_start_mm = 0, relative_refined_mm = 0, common_start_mm = 0, common_refined_mm = 0;
  double predicted_mm = 0, measured_mm = 0;
  double fused_true_mm = 0, fused_start_mm = 0, fused_refined_mm = 0;
  double offset_abs_z = 0, offset_sigma_ms = 0, nees_mean = 0;
  double expected_halved = 0, expected_within = 0;  ///< sums over the datasets (expected counts)
};

CaseSummary summarize(const RefineExperimentResult& r, const std::string& key) {
  CaseSummary s;
  for (const RefineRow& row : r.rows) {
    if (row.case_key != key) continue;
    ++s.datasets;
    s.within_two_sigma += row.x1_nees <= r.two_sigma_nees && row.x2_nees <= r.two_sigma_nees;
    s.halved += row.x1_refined_mm <= 0.5 * row.x1_start_mm && row.x2_refined_mm <= 0.5 * row.x2_start_mm;
    s.fused_lower += row.fused_refined_mm < row.fused_start_mm;
    s.converged += row.converged;
    s.views += row.target_views;
    s.images += row.images;
    s.x1_start_mm += row.x1_start_mm;
    s.x1_refined_mm += row.x1_refined_mm;
    s.x2_start_mm += row.x2_start_mm;
    s.x2_refined_mm += row.x2_refined_mm;
    s.x1_start_deg += row.x1_start_deg;
    s.x1_refined_deg += row.x1_refined_deg;
    s.x2_start_deg += row.x2_start_deg;
    s.x2_refined_deg += row.x2_refined_deg;
    s.relative_start_mm += row.relative_start_mm;
    s.relative_refined_mm += row.relative_refined_mm;
    s.common_start_mm += row.common_start_mm;
    s.common_refined_mm += row.common_refined_mm;
    s.predicted_mm += 0.5 * (row.x1_predicted_mm + row.x2_predicted_mm);
    s.measured_mm += 0.5 * (row.x1_refined_mm + row.x2_refined_mm);
    s.fused_true_mm += row.fused_true_mm;
    s.fused_start_mm += row.fused_start_mm;
    s.fused_refined_mm += row.fused_refined_mm;
    s.offset_abs_z += std::abs(row.offset_refined_ms - row.offset_true_ms) / row.offset_sigma_ms;
    s.offset_sigma_ms += row.offset_sigma_ms;
    s.nees_mean += 0.5 * (row.x1_nees + row.x2_nees);
    s.expected_halved += row.expected_halved;
    s.expected_within += row.expected_within_two_sigma;
  }
  const double n = s.datasets > 0 ? static_cast<double>(s.datasets) : std::nan("");
  for (double* v :
       {&s.x1_start_mm,     &s.x1_refined_mm,     &s.x2_start_mm,    &s.x2_refined_mm,     &s.x1_start_deg,
        &s.x1_refined_deg,  &s.x2_start_deg,      &s.x2_refined_deg, &s.relative_start_mm, &s.relative_refined_mm,
        &s.common_start_mm, &s.common_refined_mm, &s.predicted_mm,   &s.measured_mm,       &s.fused_true_mm,
        &s.fused_start_mm,  &s.fused_refined_mm,  &s.offset_abs_z,   &s.offset_sigma_ms,   &s.nees_mean}) {
    *v /= n;
  }
  return s;
}

/// P(at most k of the case's datasets halve both errors) when dataset i does so with its
/// expected_halved p_i, independently (the Poisson-binomial distribution).
double probability_at_most_halved(const RefineExperimentResult& r, const std::string& key, long k) {
  std::vector<double> distribution = {1.0};  // distribution[j] = P(j halved so far)
  for (const RefineRow& row : r.rows) {
    if (row.case_key != key) continue;
    std::vector<double> next(distribution.size() + 1, 0.0);
    for (size_t j = 0; j < distribution.size(); ++j) {
      next[j] += distribution[j] * (1.0 - row.expected_halved);
      next[j + 1] += distribution[j] * row.expected_halved;
    }
    distribution = next;
  }
  double sum = 0.0;
  for (size_t j = 0; j < distribution.size() && static_cast<long>(j) <= k; ++j) sum += distribution[j];
  return sum;
}

}  // namespace

ExperimentResult report_refine_experiment(const RefineExperimentResult& r) {
  ExperimentResult out;
  out.id = "E10";
  out.scenarios = r.scenario_files;
  const Table4Perturbation& p = r.perturbation;
  nlohmann::json datasets = nlohmann::json::array();
  std::string table;
  for (const RefineRow& row : r.rows) {
    datasets.push_back(row_json(row));
    table += fmt::format(
        "| {} | {} | {} / {} | {} ({}) | {} ({}) | {}, {} | {} | {} | {} | {} ± {} | {} / {} / {} |\n", row.case_key,
        row.dataset, row.target_views, row.images, arrow(row.x1_start_mm, row.x1_refined_mm, 2),
        arrow(row.x1_start_deg, row.x1_refined_deg, 3), arrow(row.x2_start_mm, row.x2_refined_mm, 2),
        arrow(row.x2_start_deg, row.x2_refined_deg, 3), fixed(row.x1_nees, 1), fixed(row.x2_nees, 1),
        arrow(row.relative_start_mm, row.relative_refined_mm, 2), arrow(row.common_start_mm, row.common_refined_mm, 2),
        arrow(row.target_start_mm, row.target_refined_mm, 2), fixed(row.offset_refined_ms, 1),
        fixed(row.offset_sigma_ms, 1), fixed(row.fused_true_mm, 2), fixed(row.fused_start_mm, 2),
        fixed(row.fused_refined_mm, 2));
  }
  nlohmann::json cases = nlohmann::json::array();
  for (const RefineCase& c : r.cases) {
    cases.push_back({{"key", c.key}, {"label", c.label}, {"rotation_amplitude_deg", c.rotation_amplitude_deg}});
  }
  out.json["datasets"] = datasets;
  out.json["cases"] = cases;
  out.json["filter"] = r.filter;
  out.json["two_sigma_nees"] = r.two_sigma_nees;
  out.json["time_offset_ms"] = r.time_offset_ms;
  out.json["perturbation"] = {{"tracker_sigma_mm", p.tracker_sigma_mm},
                              {"tracker_sigma_deg", p.tracker_sigma_deg},
                              {"relative_mm", p.relative_mm},
                              {"relative_deg", p.relative_deg},
                              {"per_controller_mm", p.per_controller_mm},
                              {"per_controller_deg", p.per_controller_deg}};
  out.json["paper"] = {{"sim_cameras_mean_mm", p.sim_mean_mm},
                       {"real_cameras_mean_mm", p.real_mean_mm},
                       {"sim_cameras_mean_deg", p.sim_mean_deg},
                       {"real_cameras_mean_deg", p.real_mean_deg}};
  Cited cite(out.json["cited"]);

  const std::string table4 = paper::ref(paper::Table::kRealCameras);
  std::string md = fmt::format(
      "Every dataset of `{}` (the `vive-real` tracker of E9 on the paper's square, the camera facing the target: seen "
      "in {} of the {} images of the first case; images stamped {} ms after their exposure) starts from its true "
      "X_1, X_2 moved by the error the paper's real tables imply, with a time offset of 0, and `camstick refine` "
      "(core/handeye/recording_refinement.h) estimates X_1, X_2, T_W_B and the time offset from the recording, "
      "with the start as its prior. The fusion (`{}`, the scenario's options) gives the camera at the images' "
      "exposures with the true, the start and the refined calibration; errors against the truth.\n\n",
      source_relative_path(r.scenario_files.front()), cite.count("square_views", summarize(r, "square").views),
      cite.count("square_images", summarize(r, "square").images), cite("time_offset_ms", r.time_offset_ms, 0),
      r.filter);
  md += fmt::format(
      "*The start.* {}'s camera-to-camera deviation, X_1^-1 T_H1_H2 X_2, is the tracker's error alone in the paper's "
      "simulation ({} mm, {} deg) and the tracker's and the calibration's in its real system ({} mm, {} deg). With "
      "X_k moved by delta_k, the transform is exp(delta_2 - delta_1) times the tracker's deviation; taking that as "
      "isotropic Gaussian with the simulated mean ({} mm, {} deg per axis), the real mean is E|b + n| for "
      "|delta_2 - delta_1| = b, which gives b = {} mm and {} deg. Each controller's error has b / sqrt(2) = {} mm and "
      "{} deg, the two at right angles (equal independent errors at their expected angle), in directions drawn per "
      "dataset; the start's covariance states per axis a third of their squares. {} does not see the part common to "
      "both controllers, |(delta_1 + delta_2) / 2| = b / 2: that part moves the camera of every ground-truth pose.\n\n",
      table4, fixed(p.sim_mean_mm, 2), fixed(p.sim_mean_deg, 2), fixed(p.real_mean_mm, 2), fixed(p.real_mean_deg, 2),
      cite("tracker_sigma_mm", p.tracker_sigma_mm, 2), cite("tracker_sigma_deg", p.tracker_sigma_deg, 3),
      cite("relative_mm", p.relative_mm, 2), cite("relative_deg", p.relative_deg, 3),
      cite("per_controller_mm", p.per_controller_mm, 2), cite("per_controller_deg", p.per_controller_deg, 3), table4);
  md +=
      "| case | dataset | views / images | X_1 mm (deg) | X_2 mm (deg) | NEES X_1, X_2 | X_2 - X_1 mm | common mm | "
      "T_W_B mm | offset ms | fused mm: true / start / refined |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n" +
      table + "\n";

  for (const RefineCase& c : r.cases) {
    const CaseSummary s = summarize(r, c.key);
    const std::string k = c.key + "_";
    md += fmt::format(
        "- *{}* (±{} deg): X_1 and X_2 both within their 2-sigma region (NEES of each 6-vector at most {}, the "
        "chi-square(6) quantile of 2 sigma's probability) on {} of {} datasets (their covariance expects {}), mean "
        "NEES {}; both translation errors at least halved on {} of {} (expected {}): X_1 {} mm to {} mm ({} deg to "
        "{} deg), X_2 {} mm to {} mm ({} deg to {} deg). What the "
        "camera-to-camera deviation sees, X_2 - X_1, falls from {} mm to {} mm; the common part from {} mm to {} mm. "
        "The refined covariance predicts a mean translation error of {} mm, measured {} mm. The fused camera at the "
        "images: {} mm with the start, {} mm refined, {} mm with the true calibration (lower than the start's on {} "
        "of {} datasets): the refinement removes {} % of the start's excess over the true calibration's. The time "
        "offset lies {} of its sigmas ({} ms) from the truth on average.\n",
        c.label, fmt::join(c.rotation_amplitude_deg, "/"), fixed(r.two_sigma_nees, 2),
        cite.count(k + "within_two_sigma", s.within_two_sigma), cite.count(k + "datasets", s.datasets),
        cite(k + "expected_within", s.expected_within, 1), cite(k + "nees_mean", s.nees_mean, 2),
        cite.count(k + "halved", s.halved), s.datasets, cite(k + "expected_halved", s.expected_halved, 1),
        cite(k + "x1_start_mm", s.x1_start_mm, 2), cite(k + "x1_refined_mm", s.x1_refined_mm, 2),
        cite(k + "x1_start_deg", s.x1_start_deg, 3), cite(k + "x1_refined_deg", s.x1_refined_deg, 3),
        cite(k + "x2_start_mm", s.x2_start_mm, 2), cite(k + "x2_refined_mm", s.x2_refined_mm, 2),
        cite(k + "x2_start_deg", s.x2_start_deg, 3), cite(k + "x2_refined_deg", s.x2_refined_deg, 3),
        cite(k + "relative_start_mm", s.relative_start_mm, 2),
        cite(k + "relative_refined_mm", s.relative_refined_mm, 2), cite(k + "common_start_mm", s.common_start_mm, 2),
        cite(k + "common_refined_mm", s.common_refined_mm, 2), cite(k + "predicted_mm", s.predicted_mm, 2),
        cite(k + "measured_mm", s.measured_mm, 2), cite(k + "fused_start_mm", s.fused_start_mm, 2),
        cite(k + "fused_refined_mm", s.fused_refined_mm, 2), cite(k + "fused_true_mm", s.fused_true_mm, 2),
        cite.count(k + "fused_lower", s.fused_lower), s.datasets,
        cite(k + "fused_excess_removed_percent",
             100.0 * (s.fused_start_mm - s.fused_refined_mm) / (s.fused_start_mm - s.fused_true_mm), 0),
        cite(k + "offset_abs_z", s.offset_abs_z, 2), cite(k + "offset_sigma_ms", s.offset_sigma_ms, 1));
  }
  // Is each case's X consistent with its covariance? The mean of its 2 n NEES values
  // against the 95 % bounds of the mean of as many chi-square(6) draws.
  const CaseSummary square = summarize(r, "square"), rotating = summarize(r, "rotating");
  const long n_square = 2 * square.datasets;
  const fusion::MeanBounds bounds = fusion::chi_square_mean_bounds(6.0, n_square > 0 ? n_square : 1, 0.95);
  out.json["nees_bounds"] = {
      {"lower", bounds.lower}, {"upper", bounds.upper}, {"dof", 6}, {"values", n_square}, {"probability", 0.95}};
  const bool consistent = square.nees_mean >= bounds.lower && square.nees_mean <= bounds.upper;
  const double chance = probability_at_most_halved(r, "square", square.halved);
  md += fmt::format(
      "- *What limits it.* The rigid stick gives X_1 X_2^-1 at every image, target or not, so the relative part "
      "falls on both motions. Where the camera sits in the stick, the common part, only the target views give, and "
      "only through the stick's rotation while the target is seen. With the square's rotations the refined "
      "covariance predicts a mean error of {} mm per controller, close to half the start's {} mm, so it expects the "
      "halving on {} of {} datasets only, and on at most the {} measured with probability {}; the mean NEES, {} over "
      "{} values, is {} the 95 % bounds [{}, {}] of a consistent estimate{}. With the calibration motion's rotations "
      "the same recordings predict {} mm and reach {} mm.\n",
      fixed(square.predicted_mm, 2), fixed(square.x1_start_mm, 2), fixed(square.expected_halved, 1), square.datasets,
      square.halved, cite("square_chance_of_at_most_halved", chance, 2), fixed(square.nees_mean, 2), n_square,
      consistent ? "within" : "outside", cite("nees_lower", bounds.lower, 2), cite("nees_upper", bounds.upper, 2),
      consistent ? ": what is left is what the motion leaves undetermined (an information limit), not a model error"
                 : ": the covariance does not describe the error (a model error)",
      fixed(rotating.predicted_mm, 2), fixed(rotating.measured_mm, 2));
  out.markdown = md;
  return out;
}

}  // namespace camstick::experiments
