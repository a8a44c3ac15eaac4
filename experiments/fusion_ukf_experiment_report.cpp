// E4's report step: the error tables of every estimator beside the paper's UKF, the
// filters' consistency, the process-noise sweep, and why ours and the paper's differ.
#include <fmt/format.h>

#include <cmath>

#include "core/units.h"
#include "experiments/fusion_ukf_experiment.h"
#include "experiments/json_rows.h"
#include "experiments/paper_values.h"

namespace camstick::experiments {

// The row's fields (the columns, one per estimator, go in under their keys).
CAMSTICK_JSON_ROW(FusionUkfRow, id, duration_s, samples, images, closed_form_controller1_mm, closed_form_controller2_mm,
                  closed_form_average_mm, closed_form_weighted_average_mm, closed_form_controller1_deg,
                  closed_form_controller2_deg, closed_form_average_deg, closed_form_weighted_average_deg,
                  best_filter_at_images_mm, best_filter_at_images_deg, smoother_at_images_mm, smoother_at_images_deg,
                  best_filter_outliers, best_filter_rejected)
namespace {

using paper::kSimUkfDeg;
using paper::kSimUkfMm;

nlohmann::json nees_json(const fusion::NeesSummary& n) {
  return {{"mean", n.mean},
          {"lower", n.bounds.lower},
          {"upper", n.bounds.upper},
          {"within", n.within},
          {"samples", n.samples},
          {"all_mean", n.all_mean},
          {"fraction_below_95", n.fraction_below}};
}

const FusionColumn& column_of(const FusionUkfRow& row, const std::string& key) {
  for (const FusionColumn& c : row.columns) {
    if (c.key == key) return c;
  }
  throw std::logic_error("E4: no column " + key);
}

/// The rows of every dataset (JSON and the tables' lines), their means and the NEES counts.
struct DatasetTables {
  nlohmann::json datasets, mean;
  std::string mm_rows, deg_rows, nees_rows;
  std::map<std::string, long> nees_within, nees_below;  ///< datasets with the NEES inside / below its bounds
  std::vector<std::string> column_labels, column_keys, nees_labels;
};

DatasetTables dataset_tables(const FusionUkfResult& r) {
  const ScenarioFacts& scenario = r.scenario;
  const std::string& best = r.best_filter;
  const std::string& best_key = r.best_filter_key;
  nlohmann::json datasets = nlohmann::json::array();
  std::string mm_rows, deg_rows, nees_rows;
  std::map<std::string, double> sums;
  std::map<std::string, long> nees_within, nees_below;  // datasets with the NEES inside / below its bounds
  std::vector<std::string> column_labels, column_keys, nees_labels;
  for (const FusionUkfRow& d : r.datasets) {
    const int index = d.id;
    const std::vector<FusionColumn>& rows = d.columns;
    nlohmann::json row = d;  // the fields; the columns' keys follow
    row["best_filter"] = best;
    if (column_labels.empty()) {
      for (size_t k = 2; k < rows.size(); ++k) {
        column_labels.push_back(rows[k].label);
        column_keys.push_back(rows[k].key);
      }
      for (const FusionColumn& c : rows) {
        if (c.has_nees) nees_labels.push_back(c.label);
      }
    }
    row["best_filter_mm"] = column_of(d, best_key).mean_mm;
    row["best_filter_deg"] = column_of(d, best_key).mean_deg;
    sums["best_filter_mm"] += row["best_filter_mm"].get<double>();
    sums["best_filter_deg"] += row["best_filter_deg"].get<double>();
    for (const FusionColumn& c : rows) {
      row[c.key + "_mm"] = c.mean_mm;
      row[c.key + "_deg"] = c.mean_deg;
      row[c.key + "_invalid"] = c.invalid;
      sums[c.key + "_mm"] += c.mean_mm;
      sums[c.key + "_deg"] += c.mean_deg;
    }
    sums["closed_form_controller1_mm"] += d.closed_form_controller1_mm;
    sums["closed_form_controller2_mm"] += d.closed_form_controller2_mm;
    sums["closed_form_weighted_average_mm"] += d.closed_form_weighted_average_mm;
    sums["closed_form_weighted_average_deg"] += d.closed_form_weighted_average_deg;
    std::string nees_cells;
    for (const FusionColumn& c : rows) {
      if (!c.has_nees) continue;
      const fusion::NeesSummary& n = c.nees;
      row[c.key + "_nees"] = nees_json(n);
      if (c.key == best_key) row["best_filter_nees"] = nees_json(n);
      nees_cells += fmt::format(" {} [{}, {}] {} | {} |", fixed(n.mean), fixed(n.bounds.lower), fixed(n.bounds.upper),
                                n.within ? "in" : "**out**", fixed(n.fraction_below, 3));
      if (n.within) ++nees_within[c.key];
      if (n.mean < n.bounds.lower) ++nees_below[c.key];
    }
    nees_rows += fmt::format("| {} |{}\n", index, nees_cells);
    datasets.push_back(row);

    const paper::OpticalRow* paper_mm = index <= 5 ? &paper::kRealOpticalMm[index - 1] : nullptr;
    const paper::OpticalRow* paper_deg = index <= 5 ? &paper::kRealOpticalDeg[index - 1] : nullptr;
    // Columns: each controller with its closed form, the average's closed form, then the
    // average and every filter (rows 2..), the best filter at the image stamps, the paper.
    const auto table_row = [&](bool mm) {
      const auto v = [&](const FusionColumn& c) { return mm ? fixed(c.mean_mm) : fixed(c.mean_deg, 3); };
      const auto cf = [&](double closed_mm, double closed_deg) { return mm ? fixed(closed_mm) : fixed(closed_deg, 3); };
      std::string line = fmt::format("| {} | {} ({}) | {} ({}) | {} |", index, v(rows[0]),
                                     cf(d.closed_form_controller1_mm, d.closed_form_controller1_deg), v(rows[1]),
                                     cf(d.closed_form_controller2_mm, d.closed_form_controller2_deg),
                                     cf(d.closed_form_average_mm, d.closed_form_average_deg));
      for (size_t k = 2; k < rows.size(); ++k) line += fmt::format(" {} |", v(rows[k]));
      line += fmt::format(" {} | ", mm ? fixed(d.best_filter_at_images_mm) : fixed(d.best_filter_at_images_deg, 3));
      if (!paper_mm) return line + "— |\n";
      const paper::OpticalRow& p = mm ? *paper_mm : *paper_deg;
      return line + fmt::format("{} / {} / {}", fixed(p.c1), fixed(p.c2), fixed(p.ukf)) + " |\n";
    };
    mm_rows += table_row(true);
    deg_rows += table_row(false);
  }
  const double count = scenario.dataset_count;
  nlohmann::json mean;
  for (const auto& [key, sum] : sums) mean[key] = sum / count;
  return {std::move(datasets),    std::move(mean),        std::move(mm_rows),    std::move(deg_rows),
          std::move(nees_rows),   std::move(nees_within), std::move(nees_below), std::move(column_labels),
          std::move(column_keys), std::move(nees_labels)};
}

/// The process-noise sweep: its JSON, its table's lines, and the errors and NEES off the middle.
struct SweepTable {
  nlohmann::json sweep;
  std::string sweep_rows;
  double mid_mm = 0.0, worst_low = 0.0, worst_high = 0.0;  ///< relative error growth off the middle
  double low_nees_max = 0.0, high_nees_min = 1e300;        ///< NEES off the middle
  fusion::NeesSummary mid_nees;
};

SweepTable sweep_table(const FusionUkfResult& r) {
  nlohmann::json sweep = nlohmann::json::array();
  std::string sweep_rows;
  double mid_mm = 0.0, worst_low = 0.0, worst_high = 0.0;  // relative error growth off the middle
  double low_nees_max = 0.0, high_nees_min = 1e300;        // NEES off the middle
  fusion::NeesSummary mid_nees;
  for (const ProcessNoisePoint& p : r.process_noise_sweep) {
    const fusion::NeesSummary& n = p.nees;
    sweep.push_back({{"jerk_psd_m2_s5", p.jerk_psd_m2_s5},
                     {"angular_acceleration_psd_rad2_s3", p.angular_acceleration_psd_rad2_s3},
                     {"best_filter_mm", p.mean_mm},
                     {"best_filter_deg", p.mean_deg},
                     {"nees", nees_json(n)}});
    const double mm = p.mean_mm;
    if (p.jerk_factor == 1.0 && p.angular_acceleration_factor == 1.0) {
      mid_mm = mm;
      mid_nees = n;
    } else if (p.jerk_factor < 1.0 || p.angular_acceleration_factor < 1.0) {
      worst_low = std::max(worst_low, mm);
      low_nees_max = std::max(low_nees_max, n.mean);
    } else {
      worst_high = std::max(worst_high, mm);
      high_nees_min = std::min(high_nees_min, n.mean);
    }
    sweep_rows += fmt::format("| {:g} | {:g} | {} | {} | {} [{}, {}] |\n", p.jerk_psd_m2_s5,
                              p.angular_acceleration_psd_rad2_s3, fixed(p.mean_mm, 3), fixed(p.mean_deg, 4),
                              fixed(n.mean), fixed(n.bounds.lower), fixed(n.bounds.upper));
  }
  return {std::move(sweep), std::move(sweep_rows), mid_mm,        worst_low,
          worst_high,       low_nees_max,          high_nees_min, mid_nees};
}

/// The tables of the section: errors in mm and deg, NEES, the sweep.
std::string tables_markdown(const FusionUkfResult& r, const DatasetTables& t, const SweepTable& s) {
  const ScenarioFacts& scenario = r.scenario;
  const std::string& best = r.best_filter;
  const std::string& best_key = r.best_filter_key;
  const std::vector<std::string>&column_labels = t.column_labels, &column_keys = t.column_keys,
        &nees_labels = t.nees_labels;
  const std::string &mm_rows = t.mm_rows, &deg_rows = t.deg_rows, &nees_rows = t.nees_rows;
  const std::string& sweep_rows = s.sweep_rows;
  std::map<std::string, long> nees_within = t.nees_within;
  const auto m = [&](const std::string& key) { return t.mean.at(key).get<double>(); };
  std::string md;
  md += fmt::format(
      "Scenario `{}`: {} datasets of {} s, tracking at {:g} Hz, tracker noise `{}`; perfect hand-eye (the true "
      "X_1, X_2). Errors are means over every tracking stamp (the filters' outputs after both controllers' samples "
      "of that stamp) against the true camera pose; `at images` is the filter predicted to the image stamps, "
      "against the truth at the exposure. In brackets: the closed-form mean error of the raw measurement (its "
      "covariance propagated through the lever arm, E|x| of that Gaussian). The filter columns are every filter "
      "of core/fusion/filter_registry.h that this dataset can drive{}. Paper: its simulated UKF ({} mm, {} deg, a "
      "mean over datasets, {}) and its real {} (C1 / C2 / UKF against the optical camera pose).\n\n",
      scenario.name, scenario.dataset_count, fmt::join(scenario.durations_s, "/"), scenario.tracking_hz,
      scenario.tracker_noise_kind,
      [&] {
        std::string text;
        for (const auto& [name, why] : r.unavailable_filters) text += fmt::format("; `{}` cannot: {}", name, why);
        return text;
      }(),
      fixed(kSimUkfMm), fixed(kSimUkfDeg), paper::ref(paper::Section::kFilterAnalysis),
      paper::ref(paper::Table::kRealOptical));
  std::string header = "| dataset | controller 1 (closed form) | controller 2 (closed form) | average closed form |";
  std::string rule = "|---|---|---|---|";
  for (const std::string& label : column_labels) {
    header += " " + label + " |";
    rule += "---|";
  }
  header += fmt::format(" {} at images | paper real C1 / C2 / UKF |\n", best);
  rule += "---|---|\n";
  const auto mean_row = [&](bool mm) {
    const std::string unit = mm ? "_mm" : "_deg";
    const int decimals = mm ? 2 : 3;
    std::string line = fmt::format("| **mean** | {} | {} | |", fixed(m("controller1" + unit), decimals),
                                   fixed(m("controller2" + unit), decimals));
    for (size_t k = 0; k < column_labels.size(); ++k) {
      // the keys in column order: average, then the filters (see `columns`)
      line += " " + fixed(m(column_keys[k] + unit), decimals) + " |";
    }
    return line + fmt::format(" | paper sim UKF: **{}** |\n\n", fixed(mm ? kSimUkfMm : kSimUkfDeg));
  };
  md += "Translation error (mm):\n\n" + header + rule + mm_rows + mean_row(true);
  md += "Rotation error (deg):\n\n" + header + rule + deg_rows + mean_row(false);
  std::string nees_header = "| dataset |", nees_rule = "|---|";
  for (const std::string& label : nees_labels) {
    nees_header += fmt::format(" {} NEES [bounds] | below 95 % |", label);
    nees_rule += "---|---|";
  }
  md += fmt::format(
      "Consistency: mean NEES of the 6-D pose error over samples {:g} s apart after a {:g} s burn-in, with the 95 % "
      "bounds of that mean for a consistent filter (chi-square(6 n) / n), and the fraction of all samples below the "
      "95 % point of chi-square(6) (0.95 when consistent). {} of {} datasets have the {} NEES within its bounds.\n\n",
      r.nees_spacing_s, r.nees_burn_in_s, nees_within[best_key], scenario.dataset_count, best);
  md += nees_header + "\n" + nees_rule + "\n" + nees_rows + "\n";
  md += fmt::format(
      "Process-noise sweep of {} on dataset 1 (the scenario's values in the middle row):\n\n"
      "| jerk PSD (m^2/s^5) | angular acceleration PSD (rad^2/s^3) | mm | deg | NEES [bounds] |\n"
      "|---|---|---|---|---|\n",
      best);
  md += sweep_rows + "\n";
  return md;
}

/// "**Why ours and the paper's differ, and what each filter shows.**"
std::string discussion_markdown(const FusionUkfResult& r, const DatasetTables& t, const SweepTable& s, Cited& cite) {
  const ScenarioFacts& scenario = r.scenario;
  const std::string& best = r.best_filter;
  const std::string& best_key = r.best_filter_key;
  const fusion::FusionOptions& fo = r.options;
  const auto m = [&](const std::string& key) { return t.mean.at(key).get<double>(); };
  const auto has = [&](const std::string& key) { return t.mean.contains(key); };
  std::map<std::string, long> nees_within = t.nees_within, nees_below = t.nees_below;
  const double kSweepFactor = r.sweep_factor;
  const double mid_mm = s.mid_mm, worst_low = s.worst_low, worst_high = s.worst_high;
  const double low_nees_max = s.low_nees_max, high_nees_min = s.high_nees_min;
  const fusion::NeesSummary& mid_nees = s.mid_nees;
  std::string md;
  md += "**Why ours and the paper's differ, and what each filter shows.**\n\n";
  // Single controllers: the lever and the rotation noise's swing of the camera.
  const double lever_m = r.lever_m;
  const double sigma_rot_deg = fo.controller_noise.rotation_sigma_rad * units::kDegPerRad;
  const double sigma_t_mm = fo.controller_noise.translation_sigma_m * units::kMmPerM;
  const double single_mm = 0.5 * (m("controller1_mm") + m("controller2_mm"));
  const double closed_single_mm = 0.5 * (m("closed_form_controller1_mm") + m("closed_form_controller2_mm"));
  md += fmt::format(
      "- *Single controllers.* The camera is {} m from each controller, so each controller's {:g} deg rotation "
      "noise moves the camera by {} mm per axis perpendicular to the lever arm, on top of its {:g} mm translation "
      "noise: {} mm mean error per controller, the closed form {} mm. The paper's simulated deviation between the "
      "two camera poses ({} mm, E3) is {}x that single error; two independent errors of that size give sqrt(2) = "
      "{}x.\n",
      cite("lever_m", lever_m), sigma_rot_deg,
      cite("rotation_swing_mm", fo.controller_noise.rotation_sigma_rad * lever_m * units::kMmPerM), sigma_t_mm,
      cite("single_controller_mm", single_mm), cite("closed_form_single_controller_mm", closed_single_mm),
      fixed(paper::kSimCamerasMeanMm), cite("paper_cameras_over_single", paper::kSimCamerasMeanMm / single_mm),
      cite("sqrt2", std::sqrt(2.0)));
  // The paper's UKF number against the simple estimators.
  const double below_single = 100.0 * (1.0 - kSimUkfMm / single_mm);
  const bool worse_than_average_mm = kSimUkfMm > m("average_mm");
  const bool better_than_average_deg = kSimUkfDeg < m("average_deg");
  md += fmt::format(
      "- *The paper's {} mm / {} deg.* In translation it is {} % {} a single controller and {} simply averaging the "
      "two ({} mm); in rotation it is {} the average's {} deg{}. The paper states neither its process nor its "
      "measurement noise. Our `paper-ukf` implements its state, motion model and sigma points as written ({}), with "
      "the defaults of ROS robot_localization's UKF as the documented choice of process noise ({:g} m^2/s on "
      "position), and the lever-arm covariances: it reaches {} mm / {} deg, {} the closed form of the "
      "information-weighted combination of the two controllers ({} mm / {} deg).\n",
      fixed(kSimUkfMm), fixed(kSimUkfDeg), cite("paper_ukf_vs_single_percent", std::abs(below_single), 0),
      below_single >= 0 ? "below" : "above", worse_than_average_mm ? "worse than" : "better than",
      fixed(m("average_mm")), compared(kSimUkfDeg, m("average_deg"), 3), fixed(m("average_deg"), 3),
      worse_than_average_mm && better_than_average_deg
          ? ": the paper's UKF smoothed the rotation over time but did not fuse the positions as well as their "
            "average would"
          : "",
      paper::ref(paper::Section::kUkf), fo.paper_ukf.process_noise_per_s[0], fixed(m("paper_ukf_mm")),
      fixed(m("paper_ukf_deg"), 3), compared(m("paper_ukf_mm"), m("closed_form_weighted_average_mm"), 2),
      fixed(m("closed_form_weighted_average_mm")), fixed(m("closed_form_weighted_average_deg"), 3));
  if (has("rl_ukf_mm")) {
    // Which simple estimator the robot_localization-driven UKF is nearest to: the cause of its number.
    std::string nearest = "controller1";
    for (const char* key : {"controller2", "average", "paper_ukf"}) {
      if (std::abs(m(std::string(key) + "_mm") - m("rl_ukf_mm")) < std::abs(m(nearest + "_mm") - m("rl_ukf_mm"))) {
        nearest = key;
      }
    }
    const double rl_mm = m("rl_ukf_mm"), rl_deg = m("rl_ukf_deg");
    const bool same_mm = fixed(rl_mm) == fixed(kSimUkfMm), same_deg = fixed(rl_deg) == fixed(kSimUkfDeg);
    md += fmt::format(
        "- *The paper's UKF as robot_localization ran it* (`rl-ukf`: two pose inputs per step, the first correction "
        "after a predict reusing the predicted sigma points, the second overwriting the first) gives {} mm / {} deg "
        "against the paper's {} mm / {} deg: {} in translation ({} %), {} in rotation ({} %). Its translation error "
        "is nearest to that of `{}` ({} mm){}.\n",
        fixed(rl_mm), fixed(rl_deg, 3), fixed(kSimUkfMm), fixed(kSimUkfDeg),
        same_mm ? "equal to the printed digits" : compared(rl_mm, kSimUkfMm, 2),
        cite("rl_ukf_vs_paper_percent_mm", 100.0 * (rl_mm / kSimUkfMm - 1.0), 0),
        same_deg ? "equal to the printed digits" : compared(rl_deg, kSimUkfDeg, 2),
        cite("rl_ukf_vs_paper_percent_deg", 100.0 * (rl_deg / kSimUkfDeg - 1.0), 0), nearest, fixed(m(nearest + "_mm")),
        nearest == "controller2" ? ": the second correction overwrites the first, so the estimate follows the second "
                                   "controller and the first one's information is lost"
                                 : "");
  } else {
    md +=
        "- *The paper's UKF as robot_localization ran it* (`rl-ukf`) is not in this build's filter registry, so "
        "this report cannot say whether it reproduces the paper's number.\n";
  }
  md += fmt::format(
      "- *Structure or tuning?* The same UKF with our filter's process noise (white jerk, white angular "
      "acceleration) gives {} mm / {} deg, {} {} ({} mm / {} deg) at these digits. The gain over the paper is the "
      "process noise: a model that lets the acceleration and the angular velocity drift slowly draws each estimate "
      "from many past samples ({}x below the per-sample average). {} gates outliers at the {} % point of "
      "chi-square(6) and is our best causal filter, {}x below the paper's {} mm.\n",
      fixed(m("paper_ukf_tuned_mm"), 3), fixed(m("paper_ukf_tuned_deg"), 4),
      fixed(m("paper_ukf_tuned_mm"), 3) == fixed(m("best_filter_mm"), 3) ? "equal to" : "against", best,
      fixed(m("best_filter_mm"), 3), fixed(m("best_filter_deg"), 4),
      cite("average_over_best", m("average_mm") / m("best_filter_mm"), 1), best,
      cite("gate_percent", 100.0 * fo.eskf.gate_probability, 2),
      cite("paper_over_best", kSimUkfMm / m("best_filter_mm"), 1), fixed(kSimUkfMm));
  const bool mid_within = mid_nees.within;
  md += fmt::format(
      "- *Process noise choice.* In the sweep, {:g} times less noise in either spectral density raises the error by "
      "up to {} % and the NEES up to {} (upper bound {}: {}); {:g} times more raises the error by up to {} % with a "
      "NEES down to {} (lower bound {}: {}). The scenario's values give NEES {} on dataset 1, {} its bounds; the "
      "other datasets (other noise) test that choice.\n",
      kSweepFactor, cite("sweep_low_error_percent", 100.0 * (worst_low / mid_mm - 1.0), 0), fixed(low_nees_max),
      fixed(mid_nees.bounds.upper), low_nees_max > mid_nees.bounds.upper ? "overconfident" : "not overconfident",
      kSweepFactor, cite("sweep_high_error_percent", 100.0 * (worst_high / mid_mm - 1.0), 0), fixed(high_nees_min),
      fixed(mid_nees.bounds.lower), high_nees_min < mid_nees.bounds.lower ? "underconfident" : "not underconfident",
      fixed(mid_nees.mean), mid_within ? "within" : "outside");
  md += fmt::format(
      "- *Smoother.* The RTS smoother uses the samples after each stamp as well: {} mm / {} deg, {}x below the "
      "causal filter; the ground truth per image of a recording should be taken from it. Its NEES is within its "
      "bounds on {} and below them (conservative) on {} of {} datasets.\n",
      fixed(m("smoother_mm"), 3), fixed(m("smoother_deg"), 4),
      cite("best_over_smoother", m("best_filter_mm") / m("smoother_mm"), 1), nees_within["smoother"],
      nees_below["smoother"], scenario.dataset_count);
  const double at_images_mm = r.datasets.at(0).best_filter_at_images_mm;
  const double at_stamps_mm = column_of(r.datasets.at(0), best_key).mean_mm;
  md += fmt::format(
      "- *At the image stamps* the causal filter predicts up to one tracking interval ahead; its error there ({} mm, "
      "dataset 1) is {} that at the tracking stamps ({} mm).\n",
      fixed(at_images_mm, 3), compared(at_images_mm, at_stamps_mm, 3), fixed(at_stamps_mm, 3));
  md += fmt::format(
      "- *The real system* (the paper's {}: {} mm, {} deg for its UKF against the optical camera pose) includes "
      "hand-eye, vision and drift errors that a perfect-hand-eye simulation does not have.\n",
      paper::ref(paper::Table::kRealOptical), fixed(paper::kRealUkfMeanMm), fixed(paper::kRealUkfMeanDeg));
  return md;
}

}  // namespace

ExperimentResult report_fusion_ukf(const FusionUkfResult& r) {
  const ScenarioFacts& scenario = r.scenario;
  const fusion::FusionOptions& fo = r.options;
  const std::string& best = r.best_filter;
  const int figure_dataset = r.figure_dataset;
  ExperimentResult result;
  result.scenarios = {scenario.file};
  result.figures = r.figures;
  const DatasetTables tables = dataset_tables(r);
  const SweepTable sweep_of = sweep_table(r);
  const nlohmann::json &datasets = tables.datasets, &mean = tables.mean, &sweep = sweep_of.sweep;
  const std::vector<std::string>& column_labels = tables.column_labels;
  const std::map<std::string, long>&nees_within = tables.nees_within, &nees_below = tables.nees_below;
  const double kSweepFactor = r.sweep_factor;
  result.json["datasets"] = datasets;
  result.json["mean"] = mean;
  result.json["best_filter"] = best;
  result.json["filters"] = column_labels;
  result.json["unavailable_filters"] = r.unavailable_filters;
  result.json["paper"] = {{"paper_ukf_mm", kSimUkfMm}, {"paper_ukf_deg", kSimUkfDeg}};
  result.json["paper_real"] = paper::values_json()["real_optical_mm"]["rows"];
  result.json["process_noise_sweep"] = sweep;
  result.json["process_noise_sweep_factor"] = kSweepFactor;
  result.json["nees_method"] = {
      {"burn_in_s", r.nees_burn_in_s}, {"spacing_s", r.nees_spacing_s}, {"probability", 0.95}, {"dof", 6}};
  result.json["nees_within_datasets"] = nees_within;
  result.json["nees_below_datasets"] = nees_below;
  result.json["options"] = {{"eskf_jerk_psd_m2_s5", fo.eskf.jerk_psd_m2_s5},
                            {"eskf_angular_acceleration_psd_rad2_s3", fo.eskf.angular_acceleration_psd_rad2_s3},
                            {"eskf_gate_probability", fo.eskf.gate_probability},
                            {"paper_ukf_alpha", fo.paper_ukf.alpha},
                            {"paper_ukf_beta", fo.paper_ukf.beta},
                            {"paper_ukf_kappa", fo.paper_ukf.kappa},
                            {"paper_ukf_process_noise_per_s", fo.paper_ukf.process_noise_per_s}};
  result.json["scenario"] = scenario_json(scenario);
  Cited cite(result.json["cited"]);
  std::string md = tables_markdown(r, tables, sweep_of);
  md += discussion_markdown(r, tables, sweep_of, cite);
  if (!result.figures.empty()) md += fmt::format("\n![E4 dataset {}]({})\n", figure_dataset, result.figures.front());
  result.markdown = md;
  return result;
}

}  // namespace camstick::experiments
