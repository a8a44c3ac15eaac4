// E3's report step: the camera-to-camera table beside the paper's simulated mean and its
// real table, and why ours and the paper's differ.
#include <fmt/format.h>

#include <cmath>

#include "core/units.h"
#include "core/version.h"
#include "experiments/handeye_e3.h"
#include "experiments/json_rows.h"
#include "experiments/paper_values.h"

namespace camstick::experiments {

CAMSTICK_JSON_ROW(HandEyeE3Row, id, calibrated_on_paper_handeye_dataset, stamps, unmatched, cams_mean_mm, cams_max_mm,
                  cams_max_dev_mm, cams_std_mm, cams_mean_deg, cams_max_deg, cams_max_dev_deg, cams_std_deg,
                  cams_joint_mean_mm, cams_joint_mean_deg, cams_truth_mean_mm, cams_truth_mean_deg, cams_truth_rms_mm,
                  cams_truth_rms_deg, predicted_truth_rms_mm, predicted_truth_rms_deg)

namespace {

/// The paper's real camera-to-camera table, one row per dataset.
nlohmann::json paper_real_rows() {
  nlohmann::json paper_real = nlohmann::json::array();
  for (int i = 0; i < 5; ++i) {
    paper_real.push_back({{"id", i + 1},
                          {"cams_mean_mm", paper::kRealCamerasMm[i].mean},
                          {"cams_max_dev_mm", paper::kRealCamerasMm[i].max_dev},
                          {"cams_std_mm", paper::kRealCamerasMm[i].std},
                          {"cams_mean_deg", paper::kRealCamerasDeg[i].mean},
                          {"cams_max_dev_deg", paper::kRealCamerasDeg[i].max_dev},
                          {"cams_std_deg", paper::kRealCamerasDeg[i].std}});
  }
  return paper_real;
}

}  // namespace

ExperimentResult report_handeye_e3(const HandEyeE3Result& r) {
  const ScenarioFacts& square = r.scenario;
  const bool noise = square.tracker_noise_sigma_m && square.tracker_noise_sigma_rad;
  ExperimentResult result;
  result.scenarios = {square.file, r.handeye_scenario_file};
  result.figures = r.figures;

  nlohmann::json datasets = nlohmann::json::array();
  std::string rows;
  double sum_mean_mm = 0, sum_mean_deg = 0, sum_truth_mm = 0, sum_truth_deg = 0, sum_joint_mm = 0, sum_joint_deg = 0;
  double sum_truth_rms_mm = 0, sum_truth_rms_deg = 0;
  for (const HandEyeE3Row& row : r.datasets) {
    datasets.push_back(nlohmann::json(row));
    if (row.cams_joint_mean_mm) {
      sum_joint_mm += *row.cams_joint_mean_mm;
      sum_joint_deg += *row.cams_joint_mean_deg;
    }
    sum_mean_mm += row.cams_mean_mm;
    sum_mean_deg += row.cams_mean_deg;
    sum_truth_mm += row.cams_truth_mean_mm;
    sum_truth_deg += row.cams_truth_mean_deg;
    sum_truth_rms_mm += row.cams_truth_rms_mm;
    sum_truth_rms_deg += row.cams_truth_rms_deg;
    rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", row.id,
                        row.calibrated_on_paper_handeye_dataset, row.stamps, fixed(row.cams_mean_mm),
                        fixed(row.cams_max_mm), fixed(row.cams_max_dev_mm), fixed(row.cams_std_mm),
                        fixed(row.cams_mean_deg, 3), fixed(row.cams_max_deg, 3), fixed(row.cams_max_dev_deg, 3),
                        fixed(row.cams_std_deg, 3),
                        row.cams_joint_mean_mm ? fixed(*row.cams_joint_mean_mm) : std::string("—"),
                        row.cams_joint_mean_deg ? fixed(*row.cams_joint_mean_deg, 3) : std::string("—"),
                        fixed(row.cams_truth_mean_mm), fixed(row.cams_truth_mean_deg, 3));
  }
  // The prediction of the last dataset (the same geometry in every one).
  const double predicted_mm = r.datasets.empty() ? 0.0 : r.datasets.back().predicted_truth_rms_mm;
  const double predicted_deg = r.datasets.empty() ? 0.0 : r.datasets.back().predicted_truth_rms_deg;
  const double count = square.dataset_count;
  result.json["datasets"] = datasets;
  result.json["paper"] = {{"cams_mean_mm", paper::kSimCamerasMeanMm}, {"cams_mean_deg", paper::kSimCamerasMeanDeg}};
  result.json["paper_real"] = paper_real_rows();
  result.json["mean"] = {{"cams_mean_mm", sum_mean_mm / count},        {"cams_mean_deg", sum_mean_deg / count},
                         {"cams_joint_mean_mm", sum_joint_mm / count}, {"cams_joint_mean_deg", sum_joint_deg / count},
                         {"cams_truth_mean_mm", sum_truth_mm / count}, {"cams_truth_mean_deg", sum_truth_deg / count}};

  result.json["scenario"] = scenario_json(square);
  Cited cite(result.json["cited"]);
  // The paper's rows whose eps_max is below their mean: eps_max is a deviation from the mean there.
  std::string max_below_mean;
  for (int i = 0; i < 5; ++i) {
    if (paper::kRealCamerasMm[i].max_dev < paper::kRealCamerasMm[i].mean) {
      max_below_mean +=
          fmt::format("{}dataset {} has epsilon_max {} mm below its mean of {} mm", max_below_mean.empty() ? "" : "; ",
                      i + 1, fixed(paper::kRealCamerasMm[i].max_dev), fixed(paper::kRealCamerasMm[i].mean));
    }
  }
  std::string md;
  md += fmt::format(
      "Scenario `{}` ({} datasets of {} s, tracking at {:g} Hz, tracker noise `{}`); each dataset uses the "
      "calibration of the paper's procedure (`{}`, {} x {}, combination) from the paper_handeye dataset of "
      "the same number (same stick; a different recording). TF_Cams = T_C1_C2 = (T_W_H1 X_1)^-1 (T_W_H2 X_2) "
      "at every tracking stamp. `max` is the largest value, `max dev` the largest deviation from the mean "
      "(what the paper's epsilon_max is in its {}{}).\n\n",
      square.name, square.dataset_count, fmt::join(square.durations_s, "/"), square.tracking_hz,
      square.tracker_noise_kind, r.procedure.solver, r.procedure.set_count, r.procedure.set_size,
      paper::ref(paper::Table::kRealTracking),
      max_below_mean.empty()
          ? ""
          : ", and must be in its " + paper::ref(paper::Table::kRealCameras) + ": its " + max_below_mean);
  md +=
      "| dataset | calibrated on | stamps | mean [mm] | max [mm] | max dev [mm] | std [mm] | mean [deg] | "
      "max [deg] | max dev [deg] | std [deg] | mean, joint X [mm] | mean, joint X [deg] | mean, true X [mm] | "
      "mean, true X [deg] |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
      rows;
  md += fmt::format("| **mean** | | | **{}** | | | | **{}** | | | | {} | {} | {} | {} |\n\n",
                    fixed(sum_mean_mm / count), fixed(sum_mean_deg / count, 3), fixed(sum_joint_mm / count),
                    fixed(sum_joint_deg / count, 3), fixed(sum_truth_mm / count), fixed(sum_truth_deg / count, 3));
  md += fmt::format("Paper: simulated mean {} mm / {} deg ({}); real system ({}), mean {} mm / {} deg:\n\n",
                    fixed(paper::kSimCamerasMeanMm), fixed(paper::kSimCamerasMeanDeg),
                    paper::ref(paper::Section::kHandEyeAnalysis), paper::ref(paper::Table::kRealCameras),
                    fixed(paper::kRealCamerasMeanMm), fixed(paper::kRealCamerasMeanDeg));
  md +=
      "| dataset | mean [mm] | eps_max [mm] | sigma [mm] | mean [deg] | eps_max [deg] | sigma [deg] |\n"
      "|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < 5; ++i) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", i + 1, fixed(paper::kRealCamerasMm[i].mean),
                      fixed(paper::kRealCamerasMm[i].max_dev), fixed(paper::kRealCamerasMm[i].std),
                      fixed(paper::kRealCamerasDeg[i].mean), fixed(paper::kRealCamerasDeg[i].max_dev),
                      fixed(paper::kRealCamerasDeg[i].std));
  }
  // E1's paper value: the simulated distance std against sqrt(2) x the paper's stated sigma.
  const double paper_closed_std_mm = std::sqrt(2.0) * paper::kNoiseMm;
  const double e1_ratio = paper::kSimTrackingStdMm / paper_closed_std_mm;
  const double floor_share = sum_mean_mm > 0 ? sum_truth_mm / sum_mean_mm : 0.0;
  const double lever_m = r.lever_m;
  const double paper_op_mm = 0.5 * (paper::mean_of(paper::kSimHandEyeMm, &paper::HandEyeRow::c1_op) +
                                    paper::mean_of(paper::kSimHandEyeMm, &paper::HandEyeRow::c2_op));
  md += "\n**Why ours and the paper's differ.**\n\n";
  md += fmt::format(
      "- *The floor is the tracker.* With the true X_1, X_2 the mean is {} mm / {} deg: the two controllers' "
      "noise carried to the camera, to first order T_C1_C2 = Exp(-Ad(X_1^-1) xi_1 + Ad(X_2^-1) xi_2), whose "
      "predicted RMS is {} mm / {} deg (measured {} mm / {} deg).",
      fixed(sum_truth_mm / count), fixed(sum_truth_deg / count, 3), fixed(predicted_mm), fixed(predicted_deg, 3),
      cite("truth_rms_mm", sum_truth_rms_mm / count), cite("truth_rms_deg", sum_truth_rms_deg / count, 3));
  if (noise) {
    const double swing_mm = *square.tracker_noise_sigma_rad * lever_m * units::kMmPerM;
    const double translation_mm = *square.tracker_noise_sigma_m * units::kMmPerM;
    md += fmt::format(
        " The rotation noise of {:g} deg per axis moves the camera, {} m from the controller, by {} mm per axis "
        "perpendicular to the lever, {} the {:g} mm of translation noise: the leverage the paper names.",
        *square.tracker_noise_sigma_rad * units::kDegPerRad, cite("lever_m", lever_m),
        cite("rotation_swing_mm", swing_mm), compared(swing_mm, translation_mm, 2, "below", "above"), translation_mm);
  }
  md += fmt::format(
      " With the combined X the mean is {} mm (the floor is {} % of it), with the jointly refined X {} mm: a "
      "calibration error adds in quadrature to the floor.\n",
      fixed(sum_mean_mm / count), cite("floor_share_percent", 100.0 * floor_share, 1), fixed(sum_joint_mm / count));
  md += fmt::format(
      "- *Against the paper's simulated {} mm / {} deg.* Ours is {} mm / {} deg. The paper's calibration errors "
      "({} mm after its optimization, the mean of eps_C1_op and eps_C2_op in {}) would add only about "
      "{}^2 / (2 x {}) = {} mm in quadrature. Its mean differs probably because its simulated tracker noise differs "
      "from the stated {:g} mm / {:g} deg on both controllers (E1 finds the same for its tracking table: {} mm where "
      "the stated noise gives {} mm), or its stick's lever differs (the paper gives only \"about {:g} m\" and the "
      "camera's orientation is our choice). Scaling our floor by E1's ratio of the paper's simulated std to the "
      "stated noise's ({} / {}) gives {} mm, against the paper's {} mm.\n",
      fixed(paper::kSimCamerasMeanMm), fixed(paper::kSimCamerasMeanDeg), fixed(sum_mean_mm / count),
      fixed(sum_mean_deg / count, 3), fixed(paper_op_mm), paper::ref(paper::Table::kSimHandEye), fixed(paper_op_mm),
      fixed(paper::kSimCamerasMeanMm),
      cite("paper_calibration_quadrature_mm", paper_op_mm * paper_op_mm / (2.0 * paper::kSimCamerasMeanMm)),
      paper::kNoiseMm, paper::kNoiseDeg, fixed(paper::kSimTrackingStdMm),
      cite("paper_closed_form_std_mm", paper_closed_std_mm), paper::kLeverM, fixed(paper::kSimTrackingStdMm),
      fixed(paper_closed_std_mm), cite("scaled_floor_mm", sum_truth_mm / count * e1_ratio),
      fixed(paper::kSimCamerasMeanMm));
  md += fmt::format(
      "- *Against the real system* ({} mm / {} deg): the paper names the reasons, drift and outliers of "
      "the real tracker, which our `paper` noise profile does not have (the `drift` and `outliers` profiles "
      "of sim/noise.h model them).\n"
      "- *Maxima* grow with the number of samples: ours are over {} stamps per dataset at {:g} Hz.\n",
      fixed(paper::kRealCamerasMeanMm), fixed(paper::kRealCamerasMeanDeg),
      r.datasets.empty() ? 0L : r.datasets[0].stamps, square.tracking_hz);
  if (!result.figures.empty()) md += fmt::format("\n![E3 dataset 1]({})\n", result.figures.front());
  md += fmt::format("\nCommit `{}`.\n", git_commit());
  result.markdown = md;
  return result;
}

}  // namespace camstick::experiments
