// E8: IMU-aided fusion against the pose-only filter and the smoother, on the paper's
// noise and through an occlusion of the physical tracker (experiments/imu_fusion_experiment.h).
#include "experiments/imu_fusion_experiment.h"

#include <fmt/format.h>

#include <cmath>

#include "core/fusion/consistency.h"
#include "core/fusion/offline_fusion.h"
#include "core/geometry/pose_ops.h"
#include "core/units.h"
#include "core/version.h"
#include "experiments/figures.h"
#include "experiments/fusion_evaluation.h"
#include "sim/imu/imu_config.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

constexpr double kBurnIn_s = 5.0;      // the filters' start-up transient (as E4)
constexpr double kOcclusion_s = 2.0;   // the length of the cover over controller 1
constexpr double kNoiseReduction = 10.0;  // the better IMU of the second case

sim::Scenario load_dataset_1(const ReproduceOptions& options, const std::string& file,
                             const std::vector<sim::Override>& extra) {
  ReproduceOptions o = options;
  o.max_datasets = 1;
  o.overrides.insert(o.overrides.end(), extra.begin(), extra.end());
  return load_scenario_for(o, file);
}

/// Scores one run against the truth at its query stamps.
ImuFusionRow score(const std::string& case_key, const std::string& filter, bool causal, const fusion::FusionRun& run,
                   const Trajectory& truth, double occluded_from_s, double occluded_to_s) {
  ImuFusionRow row;
  row.case_key = case_key;
  row.filter = filter;
  row.causal = causal;
  double sum_t = 0, sum_r = 0, sum_occluded = 0;
  long valid = 0, occluded = 0;
  std::vector<double> t_s, nees;
  for (size_t k = 0; k < truth.size(); ++k) {
    const fusion::CameraEstimate& e = run.estimates[k];
    if (truth[k].t_s < kBurnIn_s) continue;
    ++row.stamps;
    if (!e.valid) {
      ++row.invalid;
      continue;
    }
    const PoseError err = pose_error(truth[k].pose, e.T_W_C);
    const double mm = err.translation_m * units::kMmPerM;
    sum_t += mm;
    sum_r += err.rotation_rad * units::kDegPerRad;
    row.translation_max_mm = std::max(row.translation_max_mm, mm);
    ++valid;
    if (truth[k].t_s >= occluded_from_s && truth[k].t_s < occluded_to_s) {
      sum_occluded += mm;
      row.occluded_translation_max_mm = occluded == 0 ? mm : std::max(row.occluded_translation_max_mm, mm);
      ++occluded;
    }
    t_s.push_back(truth[k].t_s);
    nees.push_back(fusion::pose_nees(e, truth[k].pose));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  row.translation_mean_mm = valid ? sum_t / valid : nan;
  row.rotation_mean_deg = valid ? sum_r / valid : nan;
  if (occluded > 0) row.occluded_translation_mean_mm = sum_occluded / occluded;
  const fusion::NeesSummary n = fusion::summarize_nees(t_s, nees, kBurnIn_s, 1.0);
  row.nees_mean = n.mean;
  row.nees_lower = n.bounds.lower;
  row.nees_upper = n.bounds.upper;
  row.nees_samples = n.samples;
  return row;
}

/// Translation error over time (mm), every 0.1 s, for the figure.
TimeSeries error_series(const std::string& label, const fusion::FusionRun& run, const Trajectory& truth) {
  TimeSeries s{label, {}, {}};
  for (size_t k = 0; k < truth.size(); k += 25) {
    const fusion::CameraEstimate& e = run.estimates[k];
    if (!e.valid) continue;
    s.t_s.push_back(truth[k].t_s);
    s.values.push_back(pose_error(truth[k].pose, e.T_W_C).translation_m * units::kMmPerM);
  }
  return s;
}

std::vector<double> stamps_of(const Trajectory& truth) {
  std::vector<double> t;
  t.reserve(truth.size());
  for (const StampedPose& s : truth) t.push_back(s.t_s);
  return t;
}

ImuFusionCase case_of(const std::string& key, const std::string& label, const sim::Scenario& s) {
  ImuFusionCase c;
  c.key = key;
  c.label = label;
  c.scenario_file = s.file;
  c.duration_s = s.durations_s.front();
  const sim::imu::ImuParameters p = sim::imu::imu_config(s).parameters;
  c.gyro_noise_deg_s_sqrt_hz = p.gyro_noise_density * units::kDegPerRad;
  c.accel_noise_m_s2_sqrt_hz = p.accel_noise_density;
  return c;
}

}  // namespace

ImuFusionResult run_imu_fusion(const ReproduceOptions& options) {
  ImuFusionResult result;
  result.burn_in_s = kBurnIn_s;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // 1. The paper's noise with a consumer IMU on each controller.
  progress(options, "E8", "paper_square with the controllers' IMUs");
  const sim::Scenario consumer = load_dataset_1(options, "paper_square.yaml", {{"imu.devices", "[1, 2]"}});
  result.scenario_files.push_back(consumer.file);
  result.cases.push_back(case_of("consumer_imu", "paper noise, consumer IMUs", consumer));
  {
    const sim::SimulatedDataset d = sim::simulate(consumer, 1);
    const auto stream = d.measured.pose_stream();
    const auto imu = d.measured.imu_stream();
    const auto stamps = stamps_of(d.truth_camera);
    const fusion::FusionOptions fo = fusion_options(consumer);
    for (const char* filter : {"eskf", "imu-eskf"}) {
      result.rows.push_back(score("consumer_imu", filter, true, fusion::fuse(stream, imu, stamps, d.T_H1_C, d.T_H2_C, fo, filter),
                                  d.truth_camera, nan, nan));
    }
    result.rows.push_back(score("consumer_imu", "rts-eskf", false,
                                fusion::smooth(stream, stamps, d.T_H1_C, d.T_H2_C, fo), d.truth_camera, nan, nan));
  }

  // 2. The same motion and tracker noise with an IMU ten times quieter (simulated and
  //    assumed by the filter alike).
  progress(options, "E8", "paper_square with ten times less IMU noise");
  const ImuFusionCase& c1 = result.cases.front();
  const std::string quiet_keys =
      fmt::format("gyro_noise_density_deg_s_sqrt_hz: {:.17g}, accel_noise_density_m_s2_sqrt_hz: {:.17g}",
                  c1.gyro_noise_deg_s_sqrt_hz / kNoiseReduction, c1.accel_noise_m_s2_sqrt_hz / kNoiseReduction);
  const sim::Scenario better = load_dataset_1(
      options, "paper_square.yaml",
      {{"imu", "{devices: [1, 2], " + quiet_keys + "}"}, {"fusion.imu", "{" + quiet_keys + "}"}});
  result.cases.push_back(case_of("low_noise_imu", "paper noise, IMUs with 10x less noise", better));
  {
    const sim::SimulatedDataset d = sim::simulate(better, 1);
    result.rows.push_back(score("low_noise_imu", "imu-eskf", true,
                                fusion::fuse(d.measured.pose_stream(), d.measured.imu_stream(), stamps_of(d.truth_camera),
                                             d.T_H1_C, d.T_H2_C, fusion_options(better), "imu-eskf"),
                                d.truth_camera, nan, nan));
  }

  // 3. The physical tracker with controller 1 covered for 2 s, 40 % into the run.
  progress(options, "E8", "lighthouse_square with controller 1 covered");
  const double duration = load_dataset_1(options, "lighthouse_square.yaml", {}).durations_s.front();
  const double from = std::round(0.4 * duration * 10.0) / 10.0, to = from + kOcclusion_s;
  const sim::Scenario lighthouse = load_dataset_1(
      options, "lighthouse_square.yaml",
      {{"world.covers", fmt::format("[{{controller: 1, from_s: {:.1f}, to_s: {:.1f}}}]", from, to)}});
  result.scenario_files.push_back(lighthouse.file);
  ImuFusionCase c3 = case_of("lighthouse_occlusion", "lighthouse tracker, controller 1 covered", lighthouse);
  c3.occlusion_from_s = from;
  c3.occlusion_to_s = to;
  result.cases.push_back(c3);
  {
    const sim::SimulatedDataset d = sim::simulate(lighthouse, 1);
    const auto stream = d.measured.pose_stream();
    const auto imu = d.measured.imu_stream();
    const auto stamps = stamps_of(d.truth_camera);
    const fusion::FusionOptions fo = fusion_options(lighthouse);
    std::vector<TimeSeries> curves;
    for (const char* filter : {"eskf", "imu-eskf"}) {
      const fusion::FusionRun run = fusion::fuse(stream, imu, stamps, d.T_H1_C, d.T_H2_C, fo, filter);
      result.rows.push_back(score("lighthouse_occlusion", filter, true, run, d.truth_camera, from, to));
      curves.push_back(error_series(filter, run, d.truth_camera));
    }
    const fusion::FusionRun smoothed = fusion::smooth(stream, stamps, d.T_H1_C, d.T_H2_C, fo);
    result.rows.push_back(score("lighthouse_occlusion", "rts-eskf", false, smoothed, d.truth_camera, from, to));
    curves.push_back(error_series("RTS smoother over eskf", smoothed, d.truth_camera));
    if (options.figures) {
      result.figures.push_back(plot_error_over_time(
          options.out_dir, "e8_imu_occlusion.png",
          fmt::format("E8: camera translation error, {} dataset 1, controller 1 covered (commit {})", lighthouse.name,
                      git_commit()),
          "translation error [mm]", curves, from, to));
    }
  }
  return result;
}

namespace {

const ImuFusionRow& row_of(const ImuFusionResult& r, const std::string& case_key, const std::string& filter) {
  for (const ImuFusionRow& row : r.rows) {
    if (row.case_key == case_key && row.filter == filter) return row;
  }
  throw std::logic_error("E8: no row " + case_key + " / " + filter);
}

std::string cell(double v, int decimals) { return std::isnan(v) ? "—" : fixed(v, decimals); }

/// "1.23x below" / "1.23x above": the factor between a and b in the comparison's direction.
std::string factor(Cited& cite, const std::string& key, double a, double b) {
  const bool below = a < b;
  return cite(key, below ? b / a : a / b, 2) + "x " + (below ? "below" : "above");
}

}  // namespace

ExperimentResult report_imu_fusion(const ImuFusionResult& r) {
  ExperimentResult out;
  out.id = "E8";
  out.scenarios = r.scenario_files;
  out.figures = r.figures;
  nlohmann::json cases = nlohmann::json::array();
  for (const ImuFusionCase& c : r.cases) {
    nlohmann::json j = {{"key", c.key},
                        {"label", c.label},
                        {"scenario", c.scenario_file},
                        {"duration_s", c.duration_s},
                        {"gyro_noise_deg_s_sqrt_hz", c.gyro_noise_deg_s_sqrt_hz},
                        {"accel_noise_m_s2_sqrt_hz", c.accel_noise_m_s2_sqrt_hz}};
    if (!std::isnan(c.occlusion_from_s)) {
      j["occlusion_from_s"] = c.occlusion_from_s;
      j["occlusion_to_s"] = c.occlusion_to_s;
    }
    cases.push_back(j);
  }
  nlohmann::json rows = nlohmann::json::array();
  std::string table;
  for (const ImuFusionRow& row : r.rows) {
    nlohmann::json j = {{"case", row.case_key},
                        {"filter", row.filter},
                        {"causal", row.causal},
                        {"translation_mean_mm", row.translation_mean_mm},
                        {"translation_max_mm", row.translation_max_mm},
                        {"rotation_mean_deg", row.rotation_mean_deg},
                        {"invalid", row.invalid},
                        {"stamps", row.stamps},
                        {"nees_mean", row.nees_mean},
                        {"nees_lower", row.nees_lower},
                        {"nees_upper", row.nees_upper},
                        {"nees_samples", row.nees_samples}};
    if (!std::isnan(row.occluded_translation_mean_mm)) {
      j["occluded_translation_mean_mm"] = row.occluded_translation_mean_mm;
      j["occluded_translation_max_mm"] = row.occluded_translation_max_mm;
    }
    rows.push_back(j);
    std::string label;
    for (const ImuFusionCase& c : r.cases) {
      if (c.key == row.case_key) label = c.label;
    }
    table += fmt::format("| {} | {}{} | {} | {} | {} | {} | {} | {} / {} | {} [{}, {}] |\n", label, row.filter,
                         row.causal ? "" : " (offline)", fixed(row.translation_mean_mm, 3),
                         fixed(row.translation_max_mm, 2), fixed(row.rotation_mean_deg, 4),
                         cell(row.occluded_translation_mean_mm, 3), cell(row.occluded_translation_max_mm, 2), row.invalid,
                         row.stamps, fixed(row.nees_mean, 2), fixed(row.nees_lower, 2), fixed(row.nees_upper, 2));
  }
  out.json["cases"] = cases;
  out.json["rows"] = rows;
  out.json["burn_in_s"] = r.burn_in_s;
  Cited cite(out.json["cited"]);

  const ImuFusionCase& consumer = r.cases[0];
  const ImuFusionCase& occlusion = r.cases[2];
  std::string md = fmt::format(
      "Dataset 1 of each case; errors of the camera pose against the truth at every tracking stamp after a {} s "
      "burn-in. `imu-eskf` propagates with the first controller's IMU (`tracking/imu_1.csv`) and corrects with both "
      "controllers' poses; `eskf` has no IMU; the smoother runs offline over `eskf`. NEES: samples 1 s apart, 95 % "
      "bounds of the mean.\n\n",
      cite("burn_in_s", r.burn_in_s, 0));
  md += "| case | filter | mean mm | max mm | mean deg | occluded mean mm | occluded max mm | invalid / stamps | NEES [bounds] |\n"
        "|---|---|---|---|---|---|---|---|---|\n" + table + "\n";

  const ImuFusionRow& eskf = row_of(r, "consumer_imu", "eskf");
  const ImuFusionRow& imu = row_of(r, "consumer_imu", "imu-eskf");
  const ImuFusionRow& smoother = row_of(r, "consumer_imu", "rts-eskf");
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
  long within = 0, overconfident_with_tracker_imu = 0;
  std::vector<std::string> outside;
  for (const ImuFusionRow& row : r.rows) {
    if (row.nees_mean >= row.nees_lower && row.nees_mean <= row.nees_upper) {
      ++within;
      continue;
    }
    const bool over = row.nees_mean > row.nees_upper;
    if (over && row.case_key == "lighthouse_occlusion" && row.filter == "imu-eskf") ++overconfident_with_tracker_imu;
    outside.push_back(fmt::format("`{}` on \"{}\" ({})", row.filter, row.case_key, over ? "overconfident" : "conservative"));
  }
  md += fmt::format("- *Consistency.* {} of {} runs have their mean NEES within its bounds{}.{}\n",
                    cite.count("nees_within_runs", within), cite.count("runs", static_cast<long>(r.rows.size())),
                    outside.empty() ? "" : fmt::format("; outside: {}", fmt::join(outside, ", ")),
                    overconfident_with_tracker_imu
                        ? " The lighthouse tracker already fuses the controller's IMU into the poses it delivers "
                          "(sim/lighthouse/lighthouse_tracker.h), so `imu-eskf` given the same IMU counts those samples "
                          "twice: a likely cause of its overconfidence there, which a filter fed the optical fixes "
                          "alone would not have."
                        : "");
  if (!out.figures.empty()) md += fmt::format("\n![E8 occlusion]({})\n", out.figures.front());
  out.markdown = md;
  return out;
}

ExperimentResult run_and_report_imu_fusion(const ReproduceOptions& options) {
  return report_imu_fusion(run_imu_fusion(options));
}

CAMSTICK_REGISTER_EXPERIMENT("E8", "IMU-aided fusion: with and without the controllers' IMUs, through an occlusion",
                             run_and_report_imu_fusion);

}  // namespace camstick::experiments
