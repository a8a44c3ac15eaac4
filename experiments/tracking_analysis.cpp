// E1: the paper's tracking analysis (Sec. 4.1) on the simulated square datasets: the
// rigid transform between the two controllers, its distance and angle statistics,
// beside the paper's values and the closed-form prediction of the noise model.
#include <fmt/format.h>

#include <cmath>

#include "core/eval/rigidity.h"
#include "core/geometry/so3.h"
#include "core/version.h"
#include "experiments/common.h"
#include "sim/noise.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

constexpr double kMm = 1000.0;
constexpr double kDeg = 180.0 / M_PI;

// The paper's simulated means (Sec. 4.1) and its real tracking table (Table 2).
constexpr double kPaperSimMaxDevMm = 4.99, kPaperSimStdMm = 1.29;
constexpr double kPaperSimMaxDevDeg = 0.5, kPaperSimStdDeg = 0.13;
struct PaperRealRow {
  double mean_mm, max_dev_mm, std_mm, mean_deg, max_dev_deg, std_deg;
};
constexpr PaperRealRow kPaperReal[5] = {{526.08, 2.51, 0.60, 179.47, 0.49, 0.11},
                                        {525.88, 3.76, 1.33, 179.48, 0.43, 0.11},
                                        {525.89, 4.12, 1.37, 179.47, 0.61, 0.14},
                                        {525.91, 3.86, 0.83, 179.50, 0.45, 0.12},
                                        {525.37, 4.42, 1.49, 179.44, 0.53, 0.14}};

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

ExperimentResult run_tracking_analysis(const ReproduceOptions& options) {
  const sim::Scenario scenario = load_scenario_for(options, "paper_square.yaml");
  ExperimentResult result;
  result.scenarios = {scenario.file};
  const auto noise = sim::make_tracker_noise(scenario)->gaussian();
  const Pose T_H1_H2 = scenario.stick.T_S_H1.inverse() * scenario.stick.T_S_H2;
  const double true_distance_mm = T_H1_H2.translation().norm() * kMm;
  const double true_angle_deg = so3::angle(T_H1_H2.linear()) * kDeg;
  const Eigen::Vector3d true_axis = so3::log(T_H1_H2.linear()).normalized();

  nlohmann::json datasets = nlohmann::json::array();
  std::string distance_rows, angle_rows;
  double sum_std_mm = 0, sum_max_mm = 0, sum_std_deg = 0, sum_max_deg = 0, sum_pred_max_mm = 0,
         sum_pred_max_deg = 0;
  long total_folded = 0;
  for (int index = 1; index <= scenario.dataset_count; ++index) {
    progress(options, "E1", fmt::format("dataset {}/{}", index, scenario.dataset_count));
    const sim::SimulatedDataset d = sim::simulate(scenario, index);
    const RigiditySeries series = rigidity_series(d.measured.controller_1, d.measured.controller_2,
                                                  1.5 / scenario.rates.tracking_hz);
    const RigidityStatistics stats = rigidity_statistics(series);
    const long n = stats.distance_m.count;

    // The unfolded angle: the true angle plus the error's component along the true axis
    // (first order). Samples where it passes 180 deg are the ones the fold reflected.
    std::vector<double> unfolded_deg;
    long folded = 0;
    for (size_t k = 0, j = 0; k < d.measured.controller_1.size() && j < d.measured.controller_2.size(); ++k, ++j) {
      const Pose T_meas = d.measured.controller_1[k].pose.inverse() * d.measured.controller_2[j].pose;
      const double along_axis = true_axis.dot(so3::log(T_H1_H2.linear().transpose() * T_meas.linear()));
      const double unfolded = true_angle_deg + along_axis * kDeg;
      unfolded_deg.push_back(unfolded);
      if (unfolded > 180.0) ++folded;
    }
    total_folded += folded;
    const Statistics unfolded_stats = compute_statistics(unfolded_deg);

    nlohmann::json row;
    row["id"] = index;
    row["samples"] = n;
    row["duration_s"] = d.duration_s;
    row["distance_mean_mm"] = stats.distance_m.mean * kMm;
    row["distance_max_dev_mm"] = stats.distance_m.max_deviation * kMm;
    row["distance_std_mm"] = stats.distance_m.std * kMm;
    row["angle_mean_deg"] = stats.angle_rad.mean * kDeg;
    row["angle_max_dev_deg"] = stats.angle_rad.max_deviation * kDeg;
    row["angle_std_deg"] = stats.angle_rad.std * kDeg;
    row["angle_unfolded_std_deg"] = unfolded_stats.std;
    row["angle_folded_samples"] = folded;
    row["true_distance_mm"] = true_distance_mm;
    row["true_angle_deg"] = true_angle_deg;
    if (noise) {
      const double pred_std_mm = std::sqrt(2.0) * noise->translation_sigma_m * kMm;
      const double pred_std_deg = std::sqrt(2.0) * noise->rotation_sigma_rad * kDeg;
      row["predicted_distance_std_mm"] = pred_std_mm;
      row["predicted_angle_std_deg"] = pred_std_deg;
      row["predicted_distance_max_dev_mm"] = expected_max_abs_gaussian(n, pred_std_mm);
      row["predicted_angle_max_dev_deg"] = expected_max_abs_gaussian(n, pred_std_deg);
      sum_pred_max_mm += row["predicted_distance_max_dev_mm"].get<double>();
      sum_pred_max_deg += row["predicted_angle_max_dev_deg"].get<double>();
    }
    row["rejected"] = series.rejected;
    datasets.push_back(row);
    sum_std_mm += stats.distance_m.std * kMm;
    sum_max_mm += stats.distance_m.max_deviation * kMm;
    sum_std_deg += stats.angle_rad.std * kDeg;
    sum_max_deg += stats.angle_rad.max_deviation * kDeg;

    const PaperRealRow* paper = index <= 5 ? &kPaperReal[index - 1] : nullptr;
    const auto paper_cell = [&](double v) { return paper ? fixed(v) : std::string("—"); };
    distance_rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", index, n,
                                 fixed(stats.distance_m.mean * kMm), fixed(stats.distance_m.max_deviation * kMm),
                                 fixed(stats.distance_m.std * kMm),
                                 noise ? fixed(row["predicted_distance_max_dev_mm"].get<double>()) : "—",
                                 noise ? fixed(row["predicted_distance_std_mm"].get<double>()) : "—",
                                 paper_cell(paper ? paper->max_dev_mm : 0), paper_cell(paper ? paper->std_mm : 0));
    angle_rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", index, fixed(stats.angle_rad.mean * kDeg),
                              fixed(stats.angle_rad.max_deviation * kDeg, 3), fixed(stats.angle_rad.std * kDeg, 3),
                              fixed(unfolded_stats.std, 3), folded,
                              noise ? fixed(row["predicted_angle_std_deg"].get<double>(), 3) : "—",
                              paper_cell(paper ? paper->max_dev_deg : 0), paper_cell(paper ? paper->std_deg : 0));

    if (index == 1 && options.figures) {
      const TimeSeries distance = deviation_series("distance deviation [mm]", series.t_s, series.distance_m, kMm);
      const TimeSeries angle = deviation_series("angle deviation [deg]", series.t_s, series.angle_rad, kDeg);
      result.figures.push_back(plot_deviation_over_time(
          options.out_dir, "e1_tracking_dataset1.png",
          fmt::format("E1: controller-to-controller transform, dataset 1 ({}, commit {})", scenario.name,
                      git_commit()),
          {distance, angle}));
    }
  }
  const double count = scenario.dataset_count;
  nlohmann::json paper;
  paper["distance_max_dev_mm"] = kPaperSimMaxDevMm;
  paper["distance_std_mm"] = kPaperSimStdMm;
  paper["angle_max_dev_deg"] = kPaperSimMaxDevDeg;
  paper["angle_std_deg"] = kPaperSimStdDeg;
  nlohmann::json paper_real = nlohmann::json::array();
  for (int i = 0; i < 5; ++i) {
    paper_real.push_back({{"id", i + 1}, {"distance_mean_mm", kPaperReal[i].mean_mm},
                          {"distance_max_dev_mm", kPaperReal[i].max_dev_mm}, {"distance_std_mm", kPaperReal[i].std_mm},
                          {"angle_mean_deg", kPaperReal[i].mean_deg}, {"angle_max_dev_deg", kPaperReal[i].max_dev_deg},
                          {"angle_std_deg", kPaperReal[i].std_deg}});
  }
  result.json["datasets"] = datasets;
  result.json["paper"] = paper;
  result.json["paper_real"] = paper_real;
  const double mean_std_mm = sum_std_mm / count, mean_max_mm = sum_max_mm / count;
  const double mean_std_deg = sum_std_deg / count, mean_max_deg = sum_max_deg / count;
  result.json["mean"] = {{"distance_std_mm", mean_std_mm}, {"distance_max_dev_mm", mean_max_mm},
                         {"angle_std_deg", mean_std_deg}, {"angle_max_dev_deg", mean_max_deg}};
  const long n1 = datasets[0]["samples"].get<long>();
  const double paper_n = samples_for_expected_max(kPaperSimMaxDevMm, kPaperSimStdMm);
  const double paper_n_ours_sigma =
      noise ? samples_for_expected_max(kPaperSimMaxDevMm, std::sqrt(2.0) * noise->translation_sigma_m * kMm) : 0.0;

  std::string md;
  md += fmt::format(
      "Scenario `{}`: {} datasets of {} s, tracking at {:g} Hz (a choice: the paper does not state its "
      "simulation rate), tracker noise `{}` ({:g} mm and {:g} deg per axis, a body-frame perturbation). "
      "True controller-to-controller transform: {:.2f} mm, {:.2f} deg.\n\n",
      scenario.name, scenario.dataset_count, fmt::join(scenario.durations_s, "/"), scenario.rates.tracking_hz,
      scenario.tracker_noise.kind, noise ? noise->translation_sigma_m * kMm : 0.0,
      noise ? noise->rotation_sigma_rad * kDeg : 0.0, true_distance_mm, true_angle_deg);
  md += "Distance between the controllers |t_H1_H2| (mm); closed form: sigma = sqrt(2) x per-axis noise, "
        "E[max] for n Gaussian samples; paper columns: the paper's real table (its simulated table is "
        "not printed, only means).\n\n"
        "| dataset | samples | mean | max dev | std | closed-form E[max dev] | closed-form std | paper real max dev | paper real std |\n"
        "|---|---|---|---|---|---|---|---|---|\n" + distance_rows;
  md += fmt::format("| **mean** | | | **{}** | **{}** | {} | | paper sim: **{}** | paper sim: **{}** |\n\n",
                    fixed(mean_max_mm), fixed(mean_std_mm), fixed(sum_pred_max_mm / count), fixed(kPaperSimMaxDevMm),
                    fixed(kPaperSimStdMm));
  md += "Rotation angle of R_H1_H2 (deg), folded to [0, 180]; `unfolded std` is the std of the true angle "
        "plus the error along the true axis, `folded` the samples whose angle the fold reflected.\n\n"
        "| dataset | mean | max dev | std | unfolded std | folded | closed-form std | paper real max dev | paper real std |\n"
        "|---|---|---|---|---|---|---|---|---|\n" + angle_rows;
  md += fmt::format("| **mean** | | **{}** | **{}** | | {} | | paper sim: **{}** | paper sim: **{}** |\n\n",
                    fixed(mean_max_deg, 3), fixed(mean_std_deg, 3), total_folded, fixed(kPaperSimMaxDevDeg),
                    fixed(kPaperSimStdDeg));
  md += fmt::format(
      "**Why ours and the paper's differ.**\n\n"
      "- *Standard deviation.* To first order the distance error is u.(R rho_2 - rho_1) (u the unit "
      "vector between the controllers; H1's rotation noise moves H2 perpendicular to u and drops out), so "
      "its std is sqrt(2) x {:g} mm = {:.3f} mm; ours is {:.3f} mm ({:+.1f} %). The angle error is the "
      "component of phi_2 - R^T phi_1 along the rotation axis: sqrt(2) x {:g} deg = {:.3f} deg; ours "
      "{:.3f} deg. The paper's simulated 1.29 mm / 0.13 deg are 9 % below these closed forms for the noise "
      "it states (1 mm, 0.1 deg per axis); a simulation that really added that noise to both controllers "
      "cannot give less than sqrt(2) in expectation, so the paper's simulated noise was probably smaller "
      "or not applied to both controllers on all axes (it does not say).\n"
      "- *Maximum deviation.* It grows with the number of samples: E[max] of n Gaussian draws is "
      "{:.2f} sigma for our n = {} (dataset 1). The paper's 4.99 mm at its 1.29 mm sigma is {:.2f} sigma, "
      "which a Gaussian reaches in expectation after about {:.0f} samples (about {:.0f} at our sigma): its "
      "simulation ran at a much lower rate than our {:g} Hz, or over fewer samples (the rate is not stated). "
      "Hence our larger maxima at an equal sigma.\n"
      "- *The fold near 180 deg.* The controllers are turned {:.2f} deg to each other, {:.2f} deg from "
      "180 deg, i.e. {:.1f} sigma of the angle noise. An angle is reported in [0, 180], so errors that would "
      "carry it past 180 deg are reflected: {} of all samples here. Reflection pulls those samples back "
      "toward the mean, so the folded std is slightly smaller than the unfolded one and the mean is biased "
      "low by a negligible amount; had the controllers been turned exactly 180 deg to each other, the "
      "angle would be |N(0, sigma)| folded at 180 and its std would drop to about 0.6 sigma. The paper's "
      "mean angles of 179.44-179.50 deg show the same effect on real data.\n"
      "- *Mean distance.* Ours is the geometry we chose, 526 mm (the paper's measured mean, to match its "
      "table); rotation noise adds a second-order bias of sigma_phi^2 x |t| = {:.4f} mm.\n",
      noise ? noise->translation_sigma_m * kMm : 0.0, noise ? std::sqrt(2.0) * noise->translation_sigma_m * kMm : 0.0,
      mean_std_mm, noise ? 100.0 * (mean_std_mm / (std::sqrt(2.0) * noise->translation_sigma_m * kMm) - 1.0) : 0.0,
      noise ? noise->rotation_sigma_rad * kDeg : 0.0, noise ? std::sqrt(2.0) * noise->rotation_sigma_rad * kDeg : 0.0,
      mean_std_deg, noise ? expected_max_abs_gaussian(n1, 1.0) : 0.0, n1, kPaperSimMaxDevMm / kPaperSimStdMm,
      paper_n, paper_n_ours_sigma, scenario.rates.tracking_hz, true_angle_deg, 180.0 - true_angle_deg,
      noise && noise->rotation_sigma_rad > 0 ? (180.0 - true_angle_deg) / (std::sqrt(2.0) * noise->rotation_sigma_rad * kDeg) : 0.0,
      total_folded, noise ? noise->rotation_sigma_rad * noise->rotation_sigma_rad * T_H1_H2.translation().norm() * kMm : 0.0);
  if (!result.figures.empty()) md += fmt::format("\n![E1 dataset 1]({})\n", result.figures.front());
  result.markdown = md;
  return result;
}

}  // namespace

CAMSTICK_REGISTER_EXPERIMENT("E1", "Tracking analysis: rigid transform between the two controllers",
                             run_tracking_analysis);

}  // namespace camstick::experiments
