// E9's report step: the fit, its residuals, the scenario's values against it, and the
// fusion on the fitted tracker beside the paper's real Table 5.
#include <fmt/format.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/fusion/filter_registry.h"
#include "core/units.h"
#include "experiments/paper_values.h"
#include "experiments/vive_real_fit.h"

namespace camstick::experiments {
namespace {

constexpr double kTolerance = 0.2;  // the "within +-20 %" of the paper's real mean

nlohmann::json parameters_json(const sim::CorrelatedPoseNoise& n) {
  return {{"translation_sigma_mm", n.translation_sigma_m * units::kMmPerM},
          {"tilt_sigma_deg", n.tilt_sigma_rad * units::kDegPerRad},
          {"yaw_sigma_deg", n.yaw_sigma_rad * units::kDegPerRad},
          {"correlation_time_s", n.correlation_time_s}};
}

nlohmann::json statistics_json(const ViveRealStatistics& s) {
  nlohmann::json j;
  for (int i = 0; i < 5; ++i) j[ViveRealStatistics::kKeys[i]] = s.values[i];
  return j;
}

const char* const kLabels[5] = {"E1 distance std (mm)", "E1 distance max dev (mm)", "E1 angle std (deg)",
                                "E3 camera-to-camera mean (mm)", "E3 camera-to-camera mean (deg)"};

/// "- *Invalid poses, by status.* ...": each filter's invalid poses by their status, what
/// the statuses mean, and for `uncertain` poses of paper-ukf the growth of its covariance
/// between samples that puts them beyond the validity bound.
std::string invalid_by_status_bullet(const ViveRealFitResult& r, Cited& cite) {
  std::vector<std::string> parts;
  std::set<std::string> statuses;
  bool ukf_uncertain = false;
  for (const ViveRealFusionRow& row : r.fusion) {
    if (row.invalid_by_status.empty()) continue;
    std::vector<std::string> counts;
    for (const auto& [status, n] : row.invalid_by_status) {
      counts.push_back(fmt::format("{} `{}`", cite.count("invalid_" + row.filter + "_" + status, n), status));
      statuses.insert(status);
      ukf_uncertain = ukf_uncertain || (row.filter == "paper-ukf" && status == "uncertain");
    }
    parts.push_back(fmt::format("`{}` {}", row.filter, fmt::join(counts, ", ")));
  }
  if (parts.empty()) return "\n- *Invalid poses.* None: every filter gives a valid pose at every image.\n";
  std::string md = fmt::format("\n- *Invalid poses, by status.* {}.", fmt::join(parts, "; "));
  if (statuses.count("uncertain")) {
    md += fmt::format(
        " `uncertain`: the pose's covariance exceeds the validity bounds, a position sigma of {} mm or a rotation "
        "sigma of "
        "{} deg per axis (docs/valid_pose.md).",
        cite("max_position_sigma_mm", r.max_position_sigma_m * units::kMmPerM, 0),
        cite("max_rotation_sigma_deg", r.max_rotation_sigma_rad * units::kDegPerRad, 0));
  }
  for (const std::string& status : statuses) {
    if (status != "uncertain") md += fmt::format(" `{}`: see docs/valid_pose.md.", status);
  }
  if (ukf_uncertain) {
    const double added_mm = std::sqrt(r.paper_ukf_position_q_m2_s * r.tracking_interval_s) * units::kMmPerM;
    const double bound_mm = r.max_position_sigma_m * units::kMmPerM;
    md += fmt::format(
        " An image falls between two tracking samples, and `paper-ukf`'s process noise (Q = diag(...) dt, at least {} "
        "m^2/s on each position axis) adds to its position variance over the time since the last sample: over a whole "
        "tracking interval ({} ms) a sigma of {} mm alone, {} the bound's {} mm.",
        cite("paper_ukf_position_q_m2_s", r.paper_ukf_position_q_m2_s, 3),
        cite("tracking_interval_ms", r.tracking_interval_s * units::kMsPerS, 0),
        cite("paper_ukf_interval_sigma_mm", added_mm, 1), compared(added_mm, bound_mm, 1), fixed(bound_mm, 0));
  }
  return md + "\n";
}

/// "- *Consistency.* ...": each estimator's NEES against its bounds, in words chosen by
/// the comparison, and why a filter that takes the correlated error as white is not
/// consistent on it.
std::string consistency_bullet(const ViveRealFitResult& r, Cited& cite) {
  std::vector<std::string> parts;
  long overconfident_white = 0;                    // of the estimators that take the error as white
  std::vector<const ViveRealFusionRow*> modelled;  // eskf-gm, imu-eskf-gm, the smoother over eskf-gm
  for (const ViveRealFusionRow& row : r.fusion) {
    if (row.nees_samples == 0) continue;
    const bool above = row.nees_mean > row.nees_bounds.upper, below = row.nees_mean < row.nees_bounds.lower;
    if (fusion::models_correlated_error(fusion::Estimator::parse(row.filter).filter)) modelled.push_back(&row);
    else overconfident_white += above;
    parts.push_back(
        fmt::format("`{}` {} ({}{})", row.filter, cite("nees_" + row.filter, row.nees_mean, 2),
                    above   ? "overconfident"
                    : below ? "conservative"
                            : "within its bounds",
                    above ? fmt::format(": its standard deviations understate the error {}x",
                                        cite("nees_sigma_factor_" + row.filter, std::sqrt(row.nees_mean / 6.0), 1))
                          : std::string()));
  }
  if (parts.empty()) return "";
  std::string gm_text;
  if (!modelled.empty()) {
    std::vector<std::string> each, names;
    for (const ViveRealFusionRow* m : modelled) {
      names.push_back(fmt::format("`{}`", m->filter));
      // "rts-eskf-gm" -> "rts-eskf": the smoother over the white counterpart.
      fusion::Estimator white_estimator = fusion::Estimator::parse(m->filter);
      white_estimator.filter = fusion::white_counterpart(white_estimator.filter);
      const std::string white = white_estimator.name();
      double white_mm = std::nan("");
      for (const ViveRealFusionRow& row : r.fusion) white_mm = row.filter == white ? row.mean_mm : white_mm;
      const bool within = m->nees_mean >= m->nees_bounds.lower && m->nees_mean <= m->nees_bounds.upper;
      each.push_back(fmt::format("`{}`'s NEES is {}, and its error, {} mm, is {} `{}`'s {} mm", m->filter,
                                 within ? "within its bounds" : "outside its bounds too", fixed(m->mean_mm, 3),
                                 compared(m->mean_mm, white_mm, 3), white, fixed(white_mm, 3)));
    }
    const std::string last = names.back();
    names.pop_back();
    gm_text = fmt::format(
        " {} model{} the error as the Gauss-Markov process it is (a state per controller, `correlation_time_s` {} s "
        "in the scenario's fusion section{}): {}.",
        names.empty() ? last : fmt::format("{} and {}", fmt::join(names, ", "), last), names.empty() ? "s" : "",
        cite("fusion_correlation_time_s", r.fusion_correlation_time_s, 3),
        std::abs(r.fusion_correlation_time_s / r.fitted.correlation_time_s - 1.0) <= 0.01
            ? ", the fit's"
            : fmt::format(", not the fit's {} s: update it", fixed(r.fitted.correlation_time_s, 3)),
        fmt::join(each, "; "));
  }
  return fmt::format(
      "- *Consistency.* Mean NEES of the 6-D pose error at the image stamps, after {} s, on samples {} s apart (five "
      "correlation times of the scenario's tracker, so independent), pooled over the datasets; a consistent filter "
      "gives 6: {}.{} Every other estimator takes a controller's error as white noise of the fitted sigmas "
      "(vive_real_square.yaml, `fusion: controller_noise`), while the fitted tracker's error is correlated over {} s: "
      "averaging successive samples does not reduce it as such a filter assumes{}.\n",
      fixed(r.nees_burn_in_s, 0), fixed(r.nees_spacing_s, 1), fmt::join(parts, "; "), gm_text,
      fixed(r.in_scenario.correlation_time_s, 3),
      overconfident_white > 0 ? ", so on such a tracker the covariance they give with each pose "
                                "(groundtruth_per_image.csv), which its validity is checked against "
                                "(docs/valid_pose.md), understates its error"
                              : "");
}

}  // namespace

ExperimentResult report_vive_real_fit(const ViveRealFitResult& r) {
  ExperimentResult out;
  out.scenarios = {r.square_file, r.fitted_file};
  out.json["start"] = parameters_json(r.start);
  out.json["fitted"] = parameters_json(r.fitted);
  out.json["in_scenario"] = parameters_json(r.in_scenario);
  out.json["target"] = statistics_json(r.target);
  out.json["at_start"] = statistics_json(r.at_start);
  out.json["at_fit"] = statistics_json(r.at_fit);
  out.json["at_scenario"] = statistics_json(r.at_scenario);
  out.json["iterations"] = r.iterations;
  out.json["converged"] = r.converged;
  out.json["datasets"] = r.datasets;
  Cited cite(out.json["cited"]);

  std::string md = fmt::format(
      "The `vive-real` profile (a stationary Gauss-Markov body-frame error per controller: translation, tilt and yaw "
      "sigmas and a correlation time) fitted by least squares (Ceres, {} iterations, {}) to the means of the paper's "
      "real per-dataset values of {} and {} on the {} datasets of `paper_square` (its motion and seeds; true hand-eye "
      "transforms, so the camera-to-camera statistics hold no calibration error, which the paper's do). Residuals are "
      "relative to the paper's mean; the acceptance band is ±{} %.\n\n",
      r.iterations, r.converged ? "converged" : "stopped before convergence", paper::ref(paper::Table::kRealTracking),
      paper::ref(paper::Table::kRealCameras), r.datasets, cite("tolerance_percent", 100 * kTolerance, 0));
  md +=
      "| statistic | paper real (range) | paper real mean | at the start | fitted | residual | within ±20 % | "
      "vive_real_square.yaml |\n|---|---|---|---|---|---|---|---|\n";
  int within = 0;
  std::vector<std::string> outside;
  for (int i = 0; i < 5; ++i) {
    const double residual = r.at_fit.values[i] / r.target.values[i] - 1.0;
    const bool ok = std::abs(residual) <= kTolerance;
    within += ok;
    if (!ok) outside.push_back(kLabels[i]);
    const int d = i == 2 || i == 4 ? 3 : 2;
    md += fmt::format("| {} | {}–{} | {} | {} | {} | {:+.1f} % | {} | {} |\n", kLabels[i],
                      fixed(r.target_min.values[i], 2), fixed(r.target_max.values[i], 2), fixed(r.target.values[i], d),
                      fixed(r.at_start.values[i], d), fixed(r.at_fit.values[i], d), 100 * residual, ok ? "yes" : "no",
                      fixed(r.at_scenario.values[i], d));
    out.json["residual_percent"][ViveRealStatistics::kKeys[i]] = 100 * residual;
  }
  md += "\n| parameter | start | fitted | vive_real_square.yaml |\n|---|---|---|---|\n";
  const auto param_row = [&](const char* name, double start, double fit, double scenario, int decimals) {
    md += fmt::format("| {} | {} | {} | {} |\n", name, fixed(start, decimals), fixed(fit, decimals),
                      fixed(scenario, decimals));
  };
  param_row("translation sigma (mm)", r.start.translation_sigma_m * units::kMmPerM,
            r.fitted.translation_sigma_m * units::kMmPerM, r.in_scenario.translation_sigma_m * units::kMmPerM, 3);
  param_row("tilt sigma (deg)", r.start.tilt_sigma_rad * units::kDegPerRad, r.fitted.tilt_sigma_rad * units::kDegPerRad,
            r.in_scenario.tilt_sigma_rad * units::kDegPerRad, 4);
  param_row("yaw sigma (deg)", r.start.yaw_sigma_rad * units::kDegPerRad, r.fitted.yaw_sigma_rad * units::kDegPerRad,
            r.in_scenario.yaw_sigma_rad * units::kDegPerRad, 4);
  param_row("correlation time (s)", r.start.correlation_time_s, r.fitted.correlation_time_s,
            r.in_scenario.correlation_time_s, 3);

  // Does the scenario carry the fit? Each of its values against the fitted one.
  double worst_parameter = 0.0;
  const double pairs[4][2] = {{r.in_scenario.translation_sigma_m, r.fitted.translation_sigma_m},
                              {r.in_scenario.tilt_sigma_rad, r.fitted.tilt_sigma_rad},
                              {r.in_scenario.yaw_sigma_rad, r.fitted.yaw_sigma_rad},
                              {r.in_scenario.correlation_time_s, r.fitted.correlation_time_s}};
  for (const auto& p : pairs) worst_parameter = std::max(worst_parameter, std::abs(p[0] / p[1] - 1.0));
  md += fmt::format(
      "\n- *The fit.* {} of the five statistics are within ±{} % of the paper's real means{}. The scenario's "
      "parameters differ from the fitted ones by at most {} %{}.\n",
      cite.count("statistics_within", within), fixed(100 * kTolerance, 0),
      outside.empty() ? "" : fmt::format(" (outside: {})", fmt::join(outside, "; ")),
      cite("scenario_vs_fit_percent", 100 * worst_parameter, 1),
      worst_parameter <= 0.01 ? " (rounding): vive_real_square.yaml is this fit"
                              : ": vive_real_square.yaml is not this fit, update it from the fitted column");

  // The fusion beside the paper's real Table 5 (against its optical camera pose).
  double paper_c1 = 0, paper_c2 = 0, paper_ukf = 0, paper_c1_deg = 0, paper_c2_deg = 0, paper_ukf_deg = 0;
  for (int k = 0; k < 5; ++k) {
    paper_c1 += paper::kRealOpticalMm[k].c1 / 5;
    paper_c2 += paper::kRealOpticalMm[k].c2 / 5;
    paper_ukf += paper::kRealOpticalMm[k].ukf / 5;
    paper_c1_deg += paper::kRealOpticalDeg[k].c1 / 5;
    paper_c2_deg += paper::kRealOpticalDeg[k].c2 / 5;
    paper_ukf_deg += paper::kRealOpticalDeg[k].ukf / 5;
  }
  md += fmt::format(
      "\nFusion on `vive_real_square` (all datasets), error of the camera pose at the image stamps against the truth; "
      "the paper's real {} is against its optical camera pose (which has its own error), mean of its five "
      "datasets:\n\n",
      paper::ref(paper::Table::kRealOptical));
  md +=
      "| estimator | ours mm | ours deg | invalid / images | paper real mm | paper real deg | NEES [bounds] |\n"
      "|---|---|---|---|---|---|---|\n";
  nlohmann::json fusion = nlohmann::json::array();
  double ours_ukf = 0, ours_eskf = 0, ours_imu = std::nan(""), ours_imu_gm = std::nan("");
  long ukf_invalid = 0, ukf_images = 0;
  for (const ViveRealFusionRow& row : r.fusion) {
    fusion.push_back({{"filter", row.filter},
                      {"mean_mm", row.mean_mm},
                      {"mean_deg", row.mean_deg},
                      {"invalid", row.invalid},
                      {"invalid_by_status", row.invalid_by_status},
                      {"images", row.images},
                      {"nees",
                       {{"samples", row.nees_samples},
                        {"mean", row.nees_mean},
                        {"lower", row.nees_bounds.lower},
                        {"upper", row.nees_bounds.upper}}}});
    std::string paper_mm = "—", paper_deg = "—";
    if (row.filter == "controller1") paper_mm = fixed(paper_c1), paper_deg = fixed(paper_c1_deg);
    if (row.filter == "controller2") paper_mm = fixed(paper_c2), paper_deg = fixed(paper_c2_deg);
    if (row.filter == "paper-ukf")
      paper_mm = fixed(paper_ukf), paper_deg = fixed(paper_ukf_deg), ours_ukf = row.mean_mm, ukf_invalid = row.invalid,
      ukf_images = row.images;
    if (row.filter == "eskf") ours_eskf = row.mean_mm;
    if (row.filter == "imu-eskf") ours_imu = row.mean_mm;
    if (row.filter == "imu-eskf-gm") ours_imu_gm = row.mean_mm;
    md += fmt::format("| {} | {} | {} | {} / {} | {} | {} | {} |\n", row.filter, fixed(row.mean_mm, 3),
                      fixed(row.mean_deg, 4), row.invalid, row.images, paper_mm, paper_deg,
                      row.nees_samples > 0 ? fmt::format("{} [{}, {}]", fixed(row.nees_mean),
                                                         fixed(row.nees_bounds.lower), fixed(row.nees_bounds.upper))
                                           : std::string("—"));
  }
  out.json["fusion"] = fusion;
  out.json["nees_method"] = {{"burn_in_s", r.nees_burn_in_s}, {"spacing_s", r.nees_spacing_s}, {"probability", 0.95}};
  md += invalid_by_status_bullet(r, cite);
  md += consistency_bullet(r, cite);
  out.json["paper_real_optical_means"] = {{"c1_mm", paper_c1},      {"c2_mm", paper_c2},
                                          {"ukf_mm", paper_ukf},    {"c1_deg", paper_c1_deg},
                                          {"c2_deg", paper_c2_deg}, {"ukf_deg", paper_ukf_deg}};
  md += fmt::format(
      "\n- *Against the paper's real UKF.* Our `paper-ukf` on the fitted tracker is {} mm against the truth{}, {} the "
      "paper's real {} mm against its optical pose; `eskf` gives {} mm{}. The paper's column also holds the optical "
      "pose's own error and the calibration's, which ours does not.\n",
      fixed(ours_ukf, 3),
      ukf_invalid > 0 ? fmt::format(" over the {} of {} images where it gives a valid pose",
                                    cite.count("paper_ukf_valid_images", ukf_images - ukf_invalid), ukf_images)
                      : "",
      compared(ours_ukf, paper_ukf, 2), fixed(paper_ukf), fixed(ours_eskf, 3),
      std::isnan(ours_imu)
          ? std::string()
          : fmt::format(" and `imu-eskf`, with the controllers' IMUs, {} mm ({} `eskf`){}", fixed(ours_imu, 3),
                        compared(ours_imu, ours_eskf, 3),
                        std::isnan(ours_imu_gm)
                            ? std::string()
                            : fmt::format("; `imu-eskf-gm`, which also models the error's correlation, {} mm ({} "
                                          "`imu-eskf`)",
                                          fixed(ours_imu_gm, 3), compared(ours_imu_gm, ours_imu, 3))));
  out.markdown = md;
  return out;
}

}  // namespace camstick::experiments
