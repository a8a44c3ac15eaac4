// E5's report step: the chain and optical-vs-tracked table beside the paper's real
// optical-pose table, and why ours and the paper's differ.
#include <fmt/format.h>

#include <algorithm>

#include "core/version.h"
#include "experiments/handeye_e5.h"
#include "experiments/json_rows.h"
#include "experiments/paper_values.h"

namespace camstick::experiments {

CAMSTICK_JSON_ROW(HandEyeE5Row, id, calibrated_on_dataset, samples, rejected, target_chain_mm, target_chain_deg,
                  optical_vs_camera1_mm, optical_vs_camera1_deg, optical_vs_camera2_mm, optical_vs_camera2_deg,
                  optical_vs_camera1_rms_mm, optical_vs_camera2_rms_mm, predicted_optical_vs_camera1_rms_mm,
                  predicted_optical_vs_camera2_rms_mm, optical_vs_truth_mm, optical_vs_truth_deg, camera1_vs_truth_mm,
                  camera1_vs_truth_deg, camera2_vs_truth_mm, camera2_vs_truth_deg)
namespace {}  // namespace

ExperimentResult report_handeye_e5(const HandEyeE5Result& r) {
  const ScenarioFacts& scenario = r.scenario;
  ExperimentResult result;
  result.scenarios = {scenario.file};

  nlohmann::json datasets = nlohmann::json::array();
  std::string rows;
  double sums[10] = {0};
  for (const HandEyeE5Row& row : r.datasets) {
    const double values[10] = {row.target_chain_mm,        row.target_chain_deg,      row.optical_vs_camera1_mm,
                               row.optical_vs_camera1_deg, row.optical_vs_camera2_mm, row.optical_vs_camera2_deg,
                               row.optical_vs_truth_mm,    row.optical_vs_truth_deg,  row.camera1_vs_truth_mm,
                               row.camera2_vs_truth_mm};
    for (int q = 0; q < 10; ++q) sums[q] += values[q];
    datasets.push_back(nlohmann::json(row));
    rows += fmt::format(
        "| {} | {} | {} | {} / {} | {} / {} ({} / {}) | {} / {} ({} / {}) | {} / {} | {} / {} | {} / {} |\n", row.id,
        row.calibrated_on_dataset, row.samples, fixed(values[0]), fixed(values[1], 3), fixed(values[2]),
        fixed(values[3], 3), fixed(row.optical_vs_camera1_rms_mm), fixed(row.predicted_optical_vs_camera1_rms_mm),
        fixed(values[4]), fixed(values[5], 3), fixed(row.optical_vs_camera2_rms_mm),
        fixed(row.predicted_optical_vs_camera2_rms_mm), fixed(values[6]), fixed(values[7], 3), fixed(values[8]),
        fixed(row.camera1_vs_truth_deg, 3), fixed(values[9]), fixed(row.camera2_vs_truth_deg, 3));
  }
  const double count = scenario.dataset_count;
  result.json["datasets"] = datasets;
  // The paper has no simulated value for E5; its real table is given under paper_real.
  result.json["paper"] = nlohmann::json::object();
  nlohmann::json paper_real = nlohmann::json::array();
  for (int i = 0; i < 5; ++i) {
    paper_real.push_back({{"id", i + 1},
                          {"optical_vs_camera1_mm", paper::kRealOpticalMm[i].c1},
                          {"optical_vs_camera2_mm", paper::kRealOpticalMm[i].c2},
                          {"optical_vs_ukf_mm", paper::kRealOpticalMm[i].ukf},
                          {"optical_vs_camera1_deg", paper::kRealOpticalDeg[i].c1},
                          {"optical_vs_camera2_deg", paper::kRealOpticalDeg[i].c2},
                          {"optical_vs_ukf_deg", paper::kRealOpticalDeg[i].ukf}});
  }
  result.json["paper_real"] = paper_real;
  const double paper_c1_mm = paper::mean_of(paper::kRealOpticalMm, &paper::OpticalRow::c1);
  const double paper_c2_mm = paper::mean_of(paper::kRealOpticalMm, &paper::OpticalRow::c2);
  const double paper_c1_deg = paper::mean_of(paper::kRealOpticalDeg, &paper::OpticalRow::c1);
  const double paper_c2_deg = paper::mean_of(paper::kRealOpticalDeg, &paper::OpticalRow::c2);
  result.json["scenario"] = scenario_json(scenario);
  result.json["vision_noise_mm"] = r.vision_noise_mm;
  result.json["vision_noise_deg"] = r.vision_noise_deg;
  result.json["mean"] = {{"target_chain_mm", sums[0] / count},       {"target_chain_deg", sums[1] / count},
                         {"optical_vs_camera1_mm", sums[2] / count}, {"optical_vs_camera1_deg", sums[3] / count},
                         {"optical_vs_camera2_mm", sums[4] / count}, {"optical_vs_camera2_deg", sums[5] / count},
                         {"optical_vs_truth_mm", sums[6] / count},   {"optical_vs_truth_deg", sums[7] / count},
                         {"camera1_vs_truth_mm", sums[8] / count},   {"camera2_vs_truth_mm", sums[9] / count}};
  Cited cite(result.json["cited"]);

  std::string md;
  md += fmt::format(
      "Scenario `{}` ({} datasets; the target stays in view, which it never is in the square datasets). Each "
      "dataset is evaluated with the combined calibration (`{}`, {} x {}) of the next dataset, so calibration "
      "and evaluation use different recordings. T_W_B: the equal-weight Ceres pose optimization over the "
      "chain poses T_W_Hk X_k T_C_B of both controllers, two per sample (the paper, {}: \"a large set of poses ... a "
      "pose-optimization based on the Ceres library\"). Cells are mean translation / rotation error (mm / "
      "deg); for optical vs tracked also the RMS translation and, in brackets after it, the first-order "
      "prediction from the noise model (controller noise through Ad((X T_C_B)^-1), target-pose noise, both "
      "moved into the camera frame).\n\n",
      scenario.name, scenario.dataset_count, r.procedure.solver, r.procedure.set_count, r.procedure.set_size,
      paper::ref(paper::Section::kFilterAnalysis));
  md +=
      "| dataset | calibrated on | samples | T_W_B vs truth | optical vs camera 1 (RMS / predicted) | optical vs "
      "camera 2 (RMS / predicted) | optical vs truth | camera 1 vs truth | camera 2 vs truth |\n"
      "|---|---|---|---|---|---|---|---|---|\n" +
      rows;
  md += fmt::format("| **mean** | | | **{} / {}** | **{} / {}** | **{} / {}** | **{} / {}** | {} | {} |\n\n",
                    fixed(sums[0] / count), fixed(sums[1] / count, 3), fixed(sums[2] / count),
                    fixed(sums[3] / count, 3), fixed(sums[4] / count), fixed(sums[5] / count, 3),
                    fixed(sums[6] / count), fixed(sums[7] / count, 3), fixed(sums[8] / count), fixed(sums[9] / count));
  md += "The paper's real system (" + paper::ref(paper::Table::kRealOptical) +
        "; no simulated values are printed), mean deviation from the optical "
        "camera pose; its UKF column belongs to E4:\n\n| dataset | eps_C1 [mm] | eps_C2 [mm] | eps_UKF [mm] | "
        "eps_C1 [deg] | eps_C2 [deg] | eps_UKF [deg] |\n|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < 5; ++i) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", i + 1, fixed(paper::kRealOpticalMm[i].c1),
                      fixed(paper::kRealOpticalMm[i].c2), fixed(paper::kRealOpticalMm[i].ukf),
                      fixed(paper::kRealOpticalDeg[i].c1), fixed(paper::kRealOpticalDeg[i].c2),
                      fixed(paper::kRealOpticalDeg[i].ukf));
  }
  const double optical_truth_mm = sums[6] / count;
  const double tracked_truth_mm = 0.5 * (sums[8] + sums[9]) / count;
  const double ours_optical_mm = 0.5 * (sums[2] + sums[4]) / count;
  md += fmt::format(
      "| **mean** | {} | {} | | {} | {} | |\n\n"
      "**Why ours and the paper's differ.**\n\n"
      "- *The target in the world* is found to {} mm / {} deg: {} chain poses per dataset average the "
      "tracker and target noise down, leaving mostly the calibration's own error, which enters every chain pose "
      "alike and does not average out.\n"
      "- *Optical vs tracked* ({} mm / {} deg through controller 1, {} mm / {} deg through 2): the RMS columns set "
      "it beside the first-order prediction of the noise model. The optical pose carries the target-pose noise, "
      "{:g} mm and {:g} deg per axis at {}-{} m range, the tracked pose the controller noise through the {} m "
      "lever; the two add. Against the truth the optical pose ({} mm) is {} the tracked ones ({} / {} mm): the "
      "optical pose's lever for the target's rotation noise is the range, the tracked pose's the "
      "controller-to-camera lever, and an image falls between two tracking samples, so the interpolated controller "
      "pose averages their noise (variance (1 - a)^2 + a^2, 2/3 on average over a uniform a).\n"
      "- *The paper's real values* ({} / {} mm, {} / {} deg) are {} ours ({} mm). The real system adds what this "
      "simulation leaves out: the real marker detection's error (the paper does not measure it; E2R and V1 measure "
      "our rendered detection's), tracker drift and outliers, and the image stamps' offset from the tracking "
      "(E6).\n",
      fixed(paper_c1_mm), fixed(paper_c2_mm), fixed(paper_c1_deg), fixed(paper_c2_deg), fixed(sums[0] / count),
      fixed(sums[1] / count, 3), cite.count("chain_poses_dataset1", r.datasets.empty() ? 0 : 2 * r.datasets[0].samples),
      fixed(sums[2] / count), fixed(sums[3] / count, 3), fixed(sums[4] / count), fixed(sums[5] / count, 3),
      r.vision_noise_mm, r.vision_noise_deg, cite("range_min_m", r.range_min_m, 1),
      cite("range_max_m", r.range_max_m, 1), cite("lever_m", r.lever_m, 1), fixed(optical_truth_mm),
      compared(optical_truth_mm, tracked_truth_mm, 2), fixed(sums[8] / count), fixed(sums[9] / count),
      fixed(paper_c1_mm), fixed(paper_c2_mm), fixed(paper_c1_deg), fixed(paper_c2_deg),
      compared(std::min(paper_c1_mm, paper_c2_mm), ours_optical_mm, 2, "below", "above"),
      cite("optical_vs_tracked_mean_mm", ours_optical_mm));
  md += fmt::format("\nCommit `{}`.\n", git_commit());
  result.markdown = md;
  return result;
}

}  // namespace camstick::experiments
