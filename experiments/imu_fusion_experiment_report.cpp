// E8's report step: the table and the sentences from ImuFusionResult alone.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/fusion/rts_smoother.h"
#include "experiments/imu_fusion_experiment.h"

namespace camstick::experiments {
namespace {

const ImuFusionRow& row_of(const ImuFusionResult& r, const std::string& case_key, const std::string& filter) {
  for (const ImuFusionRow& row : r.rows) {
    if (row.case_key == case_key && row.filter == filter) return row;
  }
  throw std::logic_error("E8: no row " + case_key + " / " + filter);
}

const ImuFusionCase& case_of(const ImuFusionResult& r, const std::string& key) {
  for (const ImuFusionCase& c : r.cases) {
    if (c.key == key) return c;
  }
  throw std::logic_error("E8: no case " + key);
}

std::string cell(double v, int decimals) { return std::isnan(v) ? "—" : fixed(v, decimals); }

/// "1.23x below" / "1.23x above": the factor between a and b in the comparison's direction.
std::string factor(Cited& cite, const std::string& key, double a, double b) {
  const bool below = a < b;
  return cite(key, below ? b / a : a / b, 2) + "x " + (below ? "below" : "above");
}

/// The cases: key, label, scenario, duration, IMU noise and the occlusion when there is one.
nlohmann::json cases_json(const ImuFusionResult& r) {
  nlohmann::json cases = nlohmann::json::array();
  for (const ImuFusionCase& c : r.cases) {
    nlohmann::json j = {{"key", c.key},
                        {"label", c.label},
                        {"scenario", source_relative_path(c.scenario_file)},
                        {"duration_s", c.duration_s},
                        {"gyro_noise_deg_s_sqrt_hz", c.gyro_noise_deg_s_sqrt_hz},
                        {"accel_noise_m_s2_sqrt_hz", c.accel_noise_m_s2_sqrt_hz}};
    if (!std::isnan(c.occlusion_from_s)) {
      j["occlusion_from_s"] = c.occlusion_from_s;
      j["occlusion_to_s"] = c.occlusion_to_s;
    }
    cases.push_back(j);
  }
  return cases;
}

/// The rows as JSON and as the table's Markdown lines.
void add_rows(const ImuFusionResult& r, nlohmann::json& rows, std::string& table) {
  for (const ImuFusionRow& row : r.rows) {
    nlohmann::json j = {{"case", row.case_key},
                        {"filter", row.filter},
                        {"causal", row.causal},
                        {"poses", row.poses},
                        {"translation_mean_mm", row.translation_mean_mm},
                        {"translation_max_mm", row.translation_max_mm},
                        {"rotation_mean_deg", row.rotation_mean_deg},
                        {"predicted_translation_mean_mm", row.predicted_translation_mean_mm},
                        {"invalid", row.invalid},
                        {"stamps", row.stamps},
                        {"nees_mean", row.nees_mean},
                        {"nees_lower", row.nees_lower},
                        {"nees_upper", row.nees_upper},
                        {"nees_samples", row.nees_samples},
                        {"imu_not_used", row.imu_not_used}};
    if (!std::isnan(row.occluded_translation_mean_mm)) {
      j["occluded_translation_mean_mm"] = row.occluded_translation_mean_mm;
      j["occluded_translation_max_mm"] = row.occluded_translation_max_mm;
    }
    rows.push_back(j);
    std::string label;
    for (const ImuFusionCase& c : r.cases) {
      if (c.key == row.case_key) label = c.label;
    }
    const std::string notes = row.causal && row.poses == "controller poses"
                                  ? ""
                                  : fmt::format(" ({}{}{})", row.causal ? "" : "offline",
                                                !row.causal && row.poses != "controller poses" ? ", " : "",
                                                row.poses != "controller poses" ? row.poses : "");
    table +=
        fmt::format("| {} | {}{} | {} | {} | {} | {} | {} | {} | {} / {} | {} [{}, {}] |\n", label, row.filter, notes,
                    fixed(row.translation_mean_mm, 3), cell(row.predicted_translation_mean_mm, 3),
                    fixed(row.translation_max_mm, 2), fixed(row.rotation_mean_deg, 4),
                    cell(row.occluded_translation_mean_mm, 3), cell(row.occluded_translation_max_mm, 2), row.invalid,
                    row.stamps, fixed(row.nees_mean, 2), fixed(row.nees_lower, 2), fixed(row.nees_upper, 2));
  }
}

/// The bullets on the sensors: the paper's noise, the smoother with the IMUs, what the sensors allow, a third IMU.
std::string sensor_bullets(const ImuFusionResult& r, Cited& cite) {
  const ImuFusionCase& consumer = case_of(r, "consumer_imu");
  std::string md;
  const ImuFusionRow& eskf = row_of(r, "consumer_imu", "eskf");
  const ImuFusionRow& imu = row_of(r, "consumer_imu", "imu-eskf");
  const ImuFusionRow& smoother = row_of(r, "consumer_imu", fusion::smoother_name("eskf"));
  const ImuFusionRow& imu_smoother = row_of(r, "consumer_imu", fusion::smoother_name("imu-eskf"));
  const ImuFusionRow& quiet = row_of(r, "low_noise_imu", "imu-eskf");
  md += fmt::format(
      "- *The paper's noise.* With a consumer IMU on each controller (gyroscope {} deg/s/sqrt(Hz), accelerometer {} "
      "m/s^2/sqrt(Hz)), `imu-eskf`'s causal error is {} mm / {} deg, {} `eskf`'s {} mm; the offline smoother without "
      "IMU gives {} mm, {} the IMU-aided causal filter. With ten times less IMU noise `imu-eskf` reaches {} mm, {} "
      "the consumer IMU's.\n",
      cite("consumer_gyro_noise_deg_s_sqrt_hz", consumer.gyro_noise_deg_s_sqrt_hz, 3),
      cite("consumer_accel_noise_m_s2_sqrt_hz", consumer.accel_noise_m_s2_sqrt_hz, 4),
      fixed(imu.translation_mean_mm, 3), fixed(imu.rotation_mean_deg, 4),
      factor(cite, "imu_vs_eskf_factor", imu.translation_mean_mm, eskf.translation_mean_mm),
      fixed(eskf.translation_mean_mm, 3), fixed(smoother.translation_mean_mm, 3),
      factor(cite, "smoother_vs_imu_factor", smoother.translation_mean_mm, imu.translation_mean_mm),
      fixed(quiet.translation_mean_mm, 3),
      factor(cite, "quiet_vs_consumer_factor", quiet.translation_mean_mm, imu.translation_mean_mm));
  const bool imu_smoother_consistent =
      imu_smoother.nees_mean >= imu_smoother.nees_lower && imu_smoother.nees_mean <= imu_smoother.nees_upper;
  md += fmt::format(
      "- *Offline, with the IMUs.* The smoother over `imu-eskf` gives {} mm / {} deg, {} `rts-eskf`'s {} mm and {} "
      "the causal `imu-eskf`'s; its covariance predicts {} mm, and its NEES, {}, is {} its bounds [{}, {}].{}\n",
      fixed(imu_smoother.translation_mean_mm, 3), fixed(imu_smoother.rotation_mean_deg, 4),
      factor(cite, "imu_smoother_vs_smoother_factor", imu_smoother.translation_mean_mm, smoother.translation_mean_mm),
      fixed(smoother.translation_mean_mm, 3),
      factor(cite, "imu_smoother_vs_imu_factor", imu_smoother.translation_mean_mm, imu.translation_mean_mm),
      fixed(imu_smoother.predicted_translation_mean_mm, 3), fixed(imu_smoother.nees_mean, 2),
      imu_smoother_consistent ? "within" : "outside", fixed(imu_smoother.nees_lower, 2),
      fixed(imu_smoother.nees_upper, 2),
      // Within 10 %: the two models carry about the same information about the motion.
      std::abs(imu_smoother.predicted_translation_mean_mm / smoother.predicted_translation_mean_mm - 1.0) <= 0.1
          ? fmt::format(" The two smoothers' own covariances predict about the same error ({} mm without IMU): the "
                        "consumer IMUs, taken as the motion's input with their noise, tell the smoother about as "
                        "much of the motion between the poses as `eskf`'s white-jerk motion model does, and "
                        "`imu-eskf` has no motion model of its own to add to them.",
                        fixed(smoother.predicted_translation_mean_mm, 3))
          : std::string());
  const bool imu_consistent = imu.nees_mean >= imu.nees_lower && imu.nees_mean <= imu.nees_upper;
  md += fmt::format(
      "- *What the sensors allow.* `imu-eskf`'s own covariance predicts a mean error of {} mm with the consumer IMU "
      "(\"predicted mean\": E|e| of its position covariance every 0.1 s over the same run), {} the {} mm it has, and "
      "{} mm with "
      "the quieter IMU ({} mm measured); its NEES with the consumer IMU, {}, is {} its bounds.{}\n",
      fixed(imu.predicted_translation_mean_mm, 3),
      compared(imu.predicted_translation_mean_mm, imu.translation_mean_mm, 3, "below", "above"),
      fixed(imu.translation_mean_mm, 3), fixed(quiet.predicted_translation_mean_mm, 3),
      fixed(quiet.translation_mean_mm, 3), fixed(imu.nees_mean, 2), imu_consistent ? "within" : "outside",
      imu_consistent
          ? " With the simulation's noise model in the filter and a covariance that matches its error, it is "
            "(to first order) the Kalman filter of what it is given, the two controllers' IMUs and poses: a "
            "lower error needs more information (quieter IMUs, or more of them), not another tuning."
          : "");

  const ImuFusionRow& third = row_of(r, "camera_imu", "imu-eskf");
  md += fmt::format(
      "- *A third IMU.* With one more consumer IMU beside the camera (the paper's camera housing carries IMUs), "
      "`imu-eskf` combines the three: {} mm, {} the two controllers' {} mm, for a predicted {} mm; {}.\n",
      fixed(third.translation_mean_mm, 3),
      factor(cite, "camera_imu_vs_consumer_factor", third.translation_mean_mm, imu.translation_mean_mm),
      fixed(imu.translation_mean_mm, 3), fixed(third.predicted_translation_mean_mm, 3),
      third.imu_not_used == 0
          ? "it used every sample of the three IMUs"
          : "it left " + cite.count("camera_imu_not_used", third.imu_not_used) + " IMU samples unused");

  return md;
}

/// The bullets on the tracker: through an occlusion, and every run's consistency.
std::string tracker_bullets(const ImuFusionResult& r, Cited& cite) {
  const ImuFusionCase& occlusion = case_of(r, "lighthouse_occlusion");
  std::string md;
  const ImuFusionRow& lh_eskf = row_of(r, "lighthouse_occlusion", "eskf");
  const ImuFusionRow& lh_imu = row_of(r, "lighthouse_occlusion", "imu-eskf");
  if (!std::isnan(lh_eskf.occluded_translation_mean_mm) && !std::isnan(lh_imu.occluded_translation_mean_mm)) {
    md += fmt::format(
        "- *Through an occlusion.* With the operator's hand over controller 1 from {} s to {} s, its tracker loses "
        "the optical fix and, after its IMU-only interval, stops; the fusion runs on controller 2. Inside the window "
        "`eskf`'s mean error is {} mm (max {} mm), {} its {} mm over the whole run; `imu-eskf`'s is {} mm (max {} mm), "
        "{} `eskf`'s there. Stamps without a valid pose after the burn-in: {} for `eskf`, {} for `imu-eskf`.\n",
        fixed(occlusion.occlusion_from_s, 1), fixed(occlusion.occlusion_to_s, 1),
        fixed(lh_eskf.occluded_translation_mean_mm, 3), fixed(lh_eskf.occluded_translation_max_mm, 2),
        compared(lh_eskf.occluded_translation_mean_mm, lh_eskf.translation_mean_mm, 3),
        fixed(lh_eskf.translation_mean_mm, 3), fixed(lh_imu.occluded_translation_mean_mm, 3),
        fixed(lh_imu.occluded_translation_max_mm, 2),
        compared(lh_imu.occluded_translation_mean_mm, lh_eskf.occluded_translation_mean_mm, 3), lh_eskf.invalid,
        lh_imu.invalid);
  }
  long within = 0, overconfident_on_fused_poses = 0;
  std::vector<std::string> outside;
  for (const ImuFusionRow& row : r.rows) {
    if (row.nees_mean >= row.nees_lower && row.nees_mean <= row.nees_upper) {
      ++within;
      continue;
    }
    const bool over = row.nees_mean > row.nees_upper;
    if (over && row.case_key == "lighthouse_occlusion" && row.poses == "controller poses") {
      ++overconfident_on_fused_poses;
    }
    outside.push_back(
        fmt::format("`{}` on \"{}\" ({})", row.filter, row.case_key, over ? "overconfident" : "conservative"));
  }
  md += fmt::format(
      "- *Consistency.* {} of {} runs have their mean NEES within its bounds{}.{}\n",
      cite.count("nees_within_runs", within), cite.count("runs", static_cast<long>(r.rows.size())),
      outside.empty() ? "" : fmt::format("; outside: {}", fmt::join(outside, ", ")),
      overconfident_on_fused_poses
          ? " On the lighthouse tracker the pose-only filters fuse the tracker's poses, the state of its own IMU "
            "filter: their errors are correlated from sample to sample (sim/lighthouse/lighthouse_tracker.h), which "
            "a filter that takes each sample as independent does not model, the smoother the least (it uses every "
            "sample on both sides)."
          : "");
  return md;
}

}  // namespace

ExperimentResult report_imu_fusion(const ImuFusionResult& r) {
  ExperimentResult out;
  out.id = "E8";
  out.scenarios = r.scenario_files;
  out.figures = r.figures;
  const nlohmann::json cases = cases_json(r);
  nlohmann::json rows = nlohmann::json::array();
  std::string table;
  add_rows(r, rows, table);
  out.json["cases"] = cases;
  out.json["rows"] = rows;
  out.json["burn_in_s"] = r.burn_in_s;
  Cited cite(out.json["cited"]);

  std::string md = fmt::format(
      "Dataset 1 of each case; errors of the camera pose against the truth at every tracking stamp after a {} s "
      "burn-in. `imu-eskf` propagates with the mean of the IMUs a case has (both controllers', `tracking/imu_1.csv`, "
      "`imu_2.csv`; in one case also the camera's, `imu_0.csv`), a virtual IMU at the centroid of their origins whose "
      "noise variance is one IMU's divided by their number, and corrects with both controllers' poses; "
      "`eskf` has no IMU; the smoothers run offline over `eskf` and over `imu-eskf` (through every IMU step). On the "
      "lighthouse tracker, whose poses already hold the controllers' IMUs, `imu-eskf` and its smoother fuse the "
      "tracker's optical fixes with their covariance (`tracking/optical_<d>.csv`), so each IMU is counted once. "
      "NEES: samples 1 s apart, 95 % bounds of the mean.\n\n",
      cite("burn_in_s", r.burn_in_s, 0));
  md +=
      "| case | filter | mean mm | predicted mean mm | max mm | mean deg | occluded mean mm | occluded max mm | "
      "invalid / "
      "stamps | NEES [bounds] |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n" +
      table + "\n";

  md += sensor_bullets(r, cite);
  md += tracker_bullets(r, cite);
  if (!out.figures.empty()) md += fmt::format("\n![E8 occlusion]({})\n", out.figures.front());
  out.markdown = md;
  return out;
}

}  // namespace camstick::experiments
