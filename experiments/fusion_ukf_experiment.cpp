// E4: the paper's UKF analysis (Sec. 4.3) in simulation with a perfect hand-eye
// calibration (the true X_1, X_2): the camera pose of each controller alone, their
// per-sample average, the paper's 15-D UKF, our error-state filter on SO(3) and its RTS
// smoother, against the true camera pose; NEES of the filters; a process-noise sweep.
#include <fmt/format.h>

#include <cmath>

#include "core/units.h"
#include "core/fusion/camera_measurement.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/version.h"
#include "experiments/common.h"
#include "experiments/fusion_evaluation.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

// NEES: skip the initial transient, then one sample per second (several filter time
// constants of about 0.2 s apart, so the samples are independent).
constexpr double kNeesBurnIn = 5.0, kNeesSpacing = 1.0;

constexpr double kPaperSimMm = 2.44, kPaperSimDeg = 0.09;
struct PaperRealRow {
  double c1_mm, c2_mm, ukf_mm, c1_deg, c2_deg, ukf_deg;
};
// The paper's Table 5 (real system against the optically determined camera pose).
constexpr PaperRealRow kPaperReal[5] = {{3.61, 5.49, 3.20, 0.32, 0.38, 0.32},
                                        {3.83, 2.91, 2.01, 0.30, 0.39, 0.33},
                                        {4.78, 2.63, 2.46, 0.23, 0.32, 0.22},
                                        {5.28, 3.31, 2.40, 0.25, 0.30, 0.21},
                                        {6.09, 3.61, 2.47, 0.25, 0.34, 0.23}};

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
};

nlohmann::json nees_json(const fusion::NeesSummary& n) {
  return {{"mean", n.mean}, {"lower", n.bounds.lower}, {"upper", n.bounds.upper}, {"within", n.within},
          {"samples", n.samples}, {"all_mean", n.all_mean}, {"fraction_below_95", n.fraction_below}};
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

ExperimentResult run_fusion_ukf(const ReproduceOptions& options) {
  const sim::Scenario scenario = load_scenario_for(options, "paper_square.yaml");
  const fusion::FusionOptions fo = fusion_options(scenario);
  const fusion::FusionOptions tuned = tuned_paper_ukf(fo);
  ExperimentResult result;
  result.scenarios = {scenario.file};
  const std::string best = fusion::kBestFilter;
  const int figure_dataset = std::min(2, scenario.dataset_count);

  nlohmann::json datasets = nlohmann::json::array();
  std::string mm_rows, deg_rows, nees_rows;
  std::map<std::string, double> sums;
  long nees_within = 0;
  for (int index = 1; index <= scenario.dataset_count; ++index) {
    progress(options, "E4", fmt::format("dataset {}/{}", index, scenario.dataset_count));
    const sim::SimulatedDataset d = sim::simulate(scenario, index);
    const std::vector<PoseSample> stream = d.measured.pose_stream();
    std::vector<double> stamps, image_stamps;
    for (const StampedPose& s : d.truth_camera) stamps.push_back(s.t_s);
    for (const StampedPose& s : d.truth_camera_at_images) image_stamps.push_back(s.t_s);
    const auto run = [&](const std::string& name, const fusion::FusionOptions& o, const std::vector<double>& q) {
      return fusion::fuse(stream, q, d.T_H1_C, d.T_H2_C, o, name);
    };
    std::vector<Row> rows;
    rows.push_back({"controller1", "controller 1 alone", evaluate_run(run("controller1", fo, stamps), d.truth_camera)});
    rows.push_back({"controller2", "controller 2 alone", evaluate_run(run("controller2", fo, stamps), d.truth_camera)});
    rows.push_back({"average", "per-sample average", evaluate_run(run("average", fo, stamps), d.truth_camera)});
    rows.push_back({"paper_ukf", "paper's UKF", evaluate_run(run("paper-ukf", fo, stamps), d.truth_camera)});
    rows.push_back({"paper_ukf_tuned", "paper's UKF, our process noise",
                    evaluate_run(run("paper-ukf", tuned, stamps), d.truth_camera)});
    const fusion::FusionRun best_run = run(best, fo, stamps);
    rows.push_back({"best_filter", best, evaluate_run(best_run, d.truth_camera)});
    rows.push_back({"smoother", "RTS smoother over " + best,
                    evaluate_run(fusion::smooth(stream, stamps, d.T_H1_C, d.T_H2_C, fo), d.truth_camera)});
    const FusionErrors best_images = evaluate_run(run(best, fo, image_stamps), d.truth_camera_at_images);
    const FusionErrors smoother_images =
        evaluate_run(fusion::smooth(stream, image_stamps, d.T_H1_C, d.T_H2_C, fo), d.truth_camera_at_images);

    // Closed form of the raw measurements: the camera covariance of each controller
    // (lever-arm propagation) and of the average, (C1 + C2) / 4.
    const Matrix6d C1 = fusion::propagate_to_camera(d.T_H1_C, fusion::controller_covariance(fo.controller_noise));
    const Matrix6d C2 = fusion::propagate_to_camera(d.T_H2_C, fusion::controller_covariance(fo.controller_noise));
    const Matrix6d Ca = 0.25 * (C1 + C2);
    // The information-weighted combination of the two, what a filter that follows every
    // sample reaches: (C1^-1 + C2^-1)^-1.
    const Matrix6d Cw = (C1.inverse() + C2.inverse()).inverse();
    const auto closed_mm = [](const Matrix6d& C) { return expected_gaussian_norm(C.topLeftCorner<3, 3>()) * units::kMmPerM; };
    const auto closed_deg = [](const Matrix6d& C) { return expected_gaussian_norm(C.bottomRightCorner<3, 3>()) * units::kDegPerRad; };

    nlohmann::json row;
    row["id"] = index;
    row["duration_s"] = d.duration_s;
    row["samples"] = stamps.size();
    row["best_filter"] = best;
    for (const Row& r : rows) {
      row[r.key + "_mm"] = r.errors.translation_mean_m * units::kMmPerM;
      row[r.key + "_deg"] = r.errors.rotation_mean_rad * units::kDegPerRad;
      row[r.key + "_invalid"] = r.errors.invalid;
      sums[r.key + "_mm"] += r.errors.translation_mean_m * units::kMmPerM;
      sums[r.key + "_deg"] += r.errors.rotation_mean_rad * units::kDegPerRad;
    }
    row["closed_form_controller1_mm"] = closed_mm(C1);
    row["closed_form_controller2_mm"] = closed_mm(C2);
    row["closed_form_average_mm"] = closed_mm(Ca);
    row["closed_form_weighted_average_mm"] = closed_mm(Cw);
    row["closed_form_weighted_average_deg"] = closed_deg(Cw);
    sums["closed_form_weighted_average_mm"] += closed_mm(Cw);
    sums["closed_form_weighted_average_deg"] += closed_deg(Cw);
    row["closed_form_controller1_deg"] = closed_deg(C1);
    row["closed_form_controller2_deg"] = closed_deg(C2);
    row["closed_form_average_deg"] = closed_deg(Ca);
    row["best_filter_at_images_mm"] = best_images.translation_mean_m * units::kMmPerM;
    row["best_filter_at_images_deg"] = best_images.rotation_mean_rad * units::kDegPerRad;
    row["smoother_at_images_mm"] = smoother_images.translation_mean_m * units::kMmPerM;
    row["smoother_at_images_deg"] = smoother_images.rotation_mean_rad * units::kDegPerRad;
    row["images"] = image_stamps.size();
    row["best_filter_outliers"] = best_run.counters[fusion::Rejection::kOutlier];
    row["best_filter_rejected"] = best_run.counters.rejected_by_reason();
    const std::vector<std::pair<std::string, const FusionErrors*>> nees_of = {
        {"paper_ukf", &rows[3].errors}, {"best_filter", &rows[5].errors}, {"smoother", &rows[6].errors}};
    std::string nees_cells;
    for (const auto& [key, errors] : nees_of) {
      const fusion::NeesSummary n = fusion::summarize_nees(errors->t_s, errors->nees, kNeesBurnIn, kNeesSpacing);
      row[key + "_nees"] = nees_json(n);
      nees_cells += fmt::format(" {} [{}, {}] {} | {} |", fixed(n.mean), fixed(n.bounds.lower), fixed(n.bounds.upper),
                                n.within ? "in" : "**out**", fixed(n.fraction_below, 3));
      if (key == "best_filter" && n.within) ++nees_within;
    }
    nees_rows += fmt::format("| {} |{}\n", index, nees_cells);
    datasets.push_back(row);

    const PaperRealRow* paper = index <= 5 ? &kPaperReal[index - 1] : nullptr;
    // Columns: each controller with its closed form, the average's closed form, then the
    // average and every filter (rows 2..), the best filter at the image stamps, the paper.
    const auto table_row = [&](bool mm) {
      const auto v = [&](const FusionErrors& e) {
        return mm ? fixed(e.translation_mean_m * units::kMmPerM) : fixed(e.rotation_mean_rad * units::kDegPerRad, 3);
      };
      const auto cf = [&](const Matrix6d& C) { return mm ? fixed(closed_mm(C)) : fixed(closed_deg(C), 3); };
      std::string line = fmt::format("| {} | {} ({}) | {} ({}) | {} |", index, v(rows[0].errors), cf(C1), v(rows[1].errors),
                                     cf(C2), cf(Ca));
      for (size_t k = 2; k < rows.size(); ++k) line += fmt::format(" {} |", v(rows[k].errors));
      line += fmt::format(" {} | ", v(best_images));
      if (!paper) return line + "— |\n";
      return line + (mm ? fmt::format("{} / {} / {}", fixed(paper->c1_mm), fixed(paper->c2_mm), fixed(paper->ukf_mm))
                        : fmt::format("{} / {} / {}", fixed(paper->c1_deg), fixed(paper->c2_deg), fixed(paper->ukf_deg))) +
             " |\n";
    };
    mm_rows += table_row(true);
    deg_rows += table_row(false);

    if (index == figure_dataset && options.figures) {
      const FusionErrors& ukf = rows[3].errors;
      const FusionErrors& eskf = rows[5].errors;
      const FusionErrors& rts = rows[6].errors;
      const size_t step = std::max<size_t>(1, static_cast<size_t>(std::lround(scenario.rates.tracking_hz / 25.0)));
      result.figures.push_back(plot_deviation_over_time(
          options.out_dir, fmt::format("e4_fusion_dataset{}.png", index),
          fmt::format("E4: camera pose error vs truth, dataset {} ({}, commit {})", index, scenario.name, git_commit()),
          {decimated("paper UKF [mm]", ukf, ukf.translation_m, units::kMmPerM, step),
           decimated("paper UKF [deg]", ukf, ukf.rotation_rad, units::kDegPerRad, step),
           decimated(best + " [mm]", eskf, eskf.translation_m, units::kMmPerM, step),
           decimated(best + " [deg]", eskf, eskf.rotation_rad, units::kDegPerRad, step),
           decimated("RTS smoother [mm]", rts, rts.translation_m, units::kMmPerM, step),
           decimated("RTS smoother [deg]", rts, rts.rotation_rad, units::kDegPerRad, step)}));
    }
  }
  const double count = scenario.dataset_count;
  nlohmann::json mean;
  for (const auto& [key, sum] : sums) mean[key] = sum / count;

  // Process-noise sweep of the error-state filter on dataset 1: error and consistency.
  progress(options, "E4", "process-noise sweep on dataset 1");
  const sim::SimulatedDataset d1 = sim::simulate(scenario, 1);
  const std::vector<PoseSample> stream1 = d1.measured.pose_stream();
  std::vector<double> stamps1;
  for (const StampedPose& s : d1.truth_camera) stamps1.push_back(s.t_s);
  nlohmann::json sweep = nlohmann::json::array();
  std::string sweep_rows;
  double mid_mm = 0.0, worst_low = 0.0, worst_high = 0.0;  // relative error growth off the middle
  for (double fj : {0.1, 1.0, 10.0}) {
    for (double fa : {0.1, 1.0, 10.0}) {
      fusion::FusionOptions o = fo;
      o.eskf.jerk_psd_m2_s5 *= fj;
      o.eskf.angular_acceleration_psd_rad2_s3 *= fa;
      const FusionErrors e = evaluate_run(fusion::fuse(stream1, stamps1, d1.T_H1_C, d1.T_H2_C, o, best), d1.truth_camera);
      const fusion::NeesSummary n = fusion::summarize_nees(e.t_s, e.nees, kNeesBurnIn, kNeesSpacing);
      sweep.push_back({{"jerk_psd_m2_s5", o.eskf.jerk_psd_m2_s5},
                       {"angular_acceleration_psd_rad2_s3", o.eskf.angular_acceleration_psd_rad2_s3},
                       {"best_filter_mm", e.translation_mean_m * units::kMmPerM}, {"best_filter_deg", e.rotation_mean_rad * units::kDegPerRad},
                       {"nees", nees_json(n)}});
      const double mm = e.translation_mean_m * units::kMmPerM;
      if (fj == 1.0 && fa == 1.0) {
        mid_mm = mm;
      } else {
        double& worst = fj < 1.0 || fa < 1.0 ? worst_low : worst_high;
        worst = std::max(worst, mm);
      }
      sweep_rows += fmt::format("| {:g} | {:g} | {} | {} | {} [{}, {}] |\n", o.eskf.jerk_psd_m2_s5,
                                o.eskf.angular_acceleration_psd_rad2_s3, fixed(e.translation_mean_m * units::kMmPerM, 3),
                                fixed(e.rotation_mean_rad * units::kDegPerRad, 4), fixed(n.mean), fixed(n.bounds.lower), fixed(n.bounds.upper));
    }
  }

  result.json["datasets"] = datasets;
  result.json["mean"] = mean;
  result.json["best_filter"] = best;
  result.json["paper"] = {{"paper_ukf_mm", kPaperSimMm}, {"paper_ukf_deg", kPaperSimDeg}};
  nlohmann::json paper_real = nlohmann::json::array();
  for (int i = 0; i < 5; ++i) {
    const PaperRealRow& p = kPaperReal[i];
    paper_real.push_back({{"id", i + 1}, {"controller1_mm", p.c1_mm}, {"controller2_mm", p.c2_mm}, {"paper_ukf_mm", p.ukf_mm},
                          {"controller1_deg", p.c1_deg}, {"controller2_deg", p.c2_deg}, {"paper_ukf_deg", p.ukf_deg}});
  }
  result.json["paper_real"] = paper_real;
  result.json["process_noise_sweep"] = sweep;
  result.json["nees_method"] = {{"burn_in_s", kNeesBurnIn}, {"spacing_s", kNeesSpacing}, {"probability", 0.95}};
  result.json["options"] = {{"eskf_jerk_psd_m2_s5", fo.eskf.jerk_psd_m2_s5},
                            {"eskf_angular_acceleration_psd_rad2_s3", fo.eskf.angular_acceleration_psd_rad2_s3},
                            {"eskf_gate_probability", fo.eskf.gate_probability},
                            {"paper_ukf_alpha", fo.paper_ukf.alpha}, {"paper_ukf_beta", fo.paper_ukf.beta},
                            {"paper_ukf_kappa", fo.paper_ukf.kappa},
                            {"paper_ukf_process_noise_per_s", fo.paper_ukf.process_noise_per_s}};

  const auto m = [&](const std::string& key) { return mean[key].get<double>(); };
  std::string md;
  md += fmt::format(
      "Scenario `{}`: {} datasets of {} s, tracking at {:g} Hz, tracker noise `{}`; perfect hand-eye (the true "
      "X_1, X_2). Errors are means over every tracking stamp (the filters' outputs after both controllers' samples "
      "of that stamp) against the true camera pose; `at images` is the filter predicted to the image stamps, "
      "against the truth at the exposure. In brackets: the closed-form mean error of the raw measurement (its "
      "covariance propagated through the lever arm, E|x| of that Gaussian). Paper: its simulated UKF (2.44 mm, "
      "0.09 deg, a mean over datasets) and its real Table 5 (C1 / C2 / UKF against the optical camera pose).\n\n",
      scenario.name, scenario.dataset_count, fmt::join(scenario.durations_s, "/"), scenario.rates.tracking_hz,
      scenario.tracker_noise.kind);
  const std::string header =
      "| dataset | controller 1 (closed form) | controller 2 (closed form) | average closed form | average | paper's UKF | "
      "paper's UKF, our Q | {} | RTS smoother | {} at images | paper real C1 / C2 / UKF |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  md += "Translation error (mm):\n\n" + fmt::format(fmt::runtime(header), best, best) + mm_rows;
  md += fmt::format("| **mean** | {} | {} | | {} | **{}** | {} | **{}** | **{}** | | paper sim UKF: **{}** |\n\n",
                    fixed(m("controller1_mm")), fixed(m("controller2_mm")), fixed(m("average_mm")), fixed(m("paper_ukf_mm")),
                    fixed(m("paper_ukf_tuned_mm")), fixed(m("best_filter_mm")), fixed(m("smoother_mm")), fixed(kPaperSimMm));
  md += "Rotation error (deg):\n\n" + fmt::format(fmt::runtime(header), best, best) + deg_rows;
  md += fmt::format("| **mean** | {} | {} | | {} | **{}** | {} | **{}** | **{}** | | paper sim UKF: **{}** |\n\n",
                    fixed(m("controller1_deg"), 3), fixed(m("controller2_deg"), 3), fixed(m("average_deg"), 3),
                    fixed(m("paper_ukf_deg"), 3), fixed(m("paper_ukf_tuned_deg"), 3), fixed(m("best_filter_deg"), 3),
                    fixed(m("smoother_deg"), 3), fixed(kPaperSimDeg));
  md += fmt::format(
      "Consistency: mean NEES of the 6-D pose error over samples {:g} s apart after a {:g} s burn-in, with the 95 % "
      "bounds of that mean for a consistent filter (chi-square(6 n) / n), and the fraction of all samples below the "
      "95 % point of chi-square(6) (0.95 when consistent). {} of {} datasets have the {} NEES within its bounds.\n\n"
      "| dataset | paper's UKF NEES [bounds] | below 95 % | {} NEES [bounds] | below 95 % | smoother NEES [bounds] | below 95 % |\n"
      "|---|---|---|---|---|---|---|\n",
      kNeesSpacing, kNeesBurnIn, nees_within, scenario.dataset_count, best, best);
  md += nees_rows + "\n";
  md += fmt::format("Process-noise sweep of {} on dataset 1 (the scenario's values in the middle row):\n\n"
                    "| jerk PSD (m^2/s^5) | angular acceleration PSD (rad^2/s^3) | mm | deg | NEES [bounds] |\n"
                    "|---|---|---|---|---|\n", best);
  md += sweep_rows + "\n";
  md += fmt::format(
      "**Why ours and the paper's differ, and what each filter shows.**\n\n"
      "- *Single controllers.* The camera is 0.9 m below the controllers, so each controller's 0.1 deg rotation "
      "noise moves the camera by about 1.6 mm per axis perpendicular to the lever arm, on top of its 1 mm "
      "translation noise: {} mm mean error per controller, as the closed form predicts. This matches the paper's "
      "simulated deviation between the two camera poses (3.53 mm, E3), which is about sqrt(2) times the single "
      "error.\n"
      "- *The paper's 2.44 mm.* It is only {:.0f} % below a single controller, worse than simply averaging the two "
      "({} mm), while its 0.09 deg is below the average's {} deg: the paper's UKF smoothed the rotation over time but "
      "did not fuse the positions as well as their average would. The paper states neither its process nor its "
      "measurement noise. Our `paper-ukf` implements its state, motion model and sigma points as written, with the "
      "defaults of ROS robot_localization's UKF (the common ROS UKF, whose 15-D state and alpha, beta, kappa the "
      "paper's description matches) as the documented choice of process noise, and the lever-arm covariances: it "
      "reaches {} mm / {} deg, close to the closed form of the information-weighted combination of the two "
      "controllers ({} mm / {} deg), because that process noise (0.05 m^2/s on position) lets the state follow every "
      "sample; a little of the past still gets in, hence slightly below.\n"
      "- *Structure or tuning?* The same UKF with our filter's process noise (white jerk, white angular "
      "acceleration) gives {} mm / {} deg, equal to {} ({} mm / {} deg): on this motion the orientation stays far from "
      "the 180 deg singularity of the quaternion's vector part, and the measurement is linear in the UKF's state, "
      "so both filters are the same Kalman filter. The gain over the paper is the process noise: a smooth, slow "
      "motion (56.8 mm/s, rms jerk about 7 mm/s^3) is best followed by a model that lets the acceleration and the "
      "angular velocity drift slowly, so that each estimate draws on many past samples ({:.1f}x below the "
      "per-sample average). {} adds what a live filter needs (chi-square gating of outliers with the {:.4g} % point "
      "of chi-square(6), consistent covariance, no singular orientation, less than half the cost per step: "
      "bench/fusion_bench.cpp) and is our best causal filter, {:.1f}x better than the paper's 2.44 mm.\n"
      "- *Process noise choice.* In the sweep, ten times less noise in either spectral density raises the error by "
      "up to {:.0f} % and makes the filter overconfident (NEES far above 6: it lags where the motion turns); ten "
      "times more raises it by up to {:.0f} % and makes it underconfident. The scenario's values are those for which "
      "the NEES is consistent on dataset 1; the other datasets (other noise) test that choice.\n"
      "- *Smoother.* The RTS smoother uses the samples after each stamp as well, {:.1f}x below the causal filter "
      "({} mm / {} deg): the ground truth per image of a recording should be taken from it. Its NEES is below "
      "6 (conservative) because the white-noise motion model is rougher than the real, smooth motion; the causal "
      "filter's lag at the corners uses up that margin, the smoother has no lag.\n"
      "- *At the image stamps* the causal filter predicts up to one tracking interval ahead; its error there ({} mm) "
      "is that of the tracking stamps.\n"
      "- *The real system* (the paper's Table 5: 2.51 mm, 0.26 deg against the optical camera pose) includes "
      "hand-eye, vision and drift errors that a perfect-hand-eye simulation does not have.\n",
      fixed(0.5 * (m("controller1_mm") + m("controller2_mm"))),
      100.0 * (1.0 - kPaperSimMm / (0.5 * (m("controller1_mm") + m("controller2_mm")))), fixed(m("average_mm")),
      fixed(m("average_deg"), 3), fixed(m("paper_ukf_mm")), fixed(m("paper_ukf_deg"), 3),
      fixed(m("closed_form_weighted_average_mm")), fixed(m("closed_form_weighted_average_deg"), 3),
      fixed(m("paper_ukf_tuned_mm"), 3), fixed(m("paper_ukf_tuned_deg"), 4), best, fixed(m("best_filter_mm"), 3),
      fixed(m("best_filter_deg"), 4), m("average_mm") / m("best_filter_mm"), best, 100.0 * fo.eskf.gate_probability, kPaperSimMm / m("best_filter_mm"), 100.0 * (worst_low / mid_mm - 1.0),
      100.0 * (worst_high / mid_mm - 1.0), m("best_filter_mm") / m("smoother_mm"), fixed(m("smoother_mm"), 3),
      fixed(m("smoother_deg"), 4), fixed(datasets[0]["best_filter_at_images_mm"].get<double>(), 3));
  if (!result.figures.empty()) md += fmt::format("\n![E4 dataset {}]({})\n", figure_dataset, result.figures.front());
  result.markdown = md;
  return result;
}

}  // namespace

CAMSTICK_REGISTER_EXPERIMENT("E4", "Fusion: the paper's UKF, our error-state filter and smoother vs. truth (perfect hand-eye)",
                             run_fusion_ukf);

}  // namespace camstick::experiments
