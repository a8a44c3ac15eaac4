// E5: the target in the world through the chain of transforms and the optical camera
// pose against the tracked one (the paper's Sec. 4.3, first part, and the real optical-pose table
// without its UKF column, which the fusion experiment E4 owns). On each paper_handeye dataset,
// with the calibration of a different dataset (the next one), T_W_B is estimated from
// all chain poses T_W_Hk X_k T_C_B by the paper's equal-weight Ceres pose optimization
// (core/handeye/combination.h); then each image's optical camera pose T_W_B T_C_B^-1 is
// compared with the tracked ones T_W_Hk X_k and all three with the truth.
#include <fmt/format.h>

#include <cmath>

#include "core/units.h"
#include "core/eval/statistics.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/handeye/combination.h"
#include "core/handeye/options.h"
#include "core/stream/trajectory_lookup.h"
#include "core/version.h"
#include "experiments/common.h"
#include "experiments/handeye_experiment.h"
#include "experiments/chain_analysis.h"
#include "experiments/paper_values.h"
#include "sim/noise.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {


struct Errors {
  std::vector<double> m, rad;
  void add(const PoseError& e) {
    m.push_back(e.translation_m);
    rad.push_back(e.rotation_rad);
  }
  double mean_mm() const { return compute_statistics(m).mean * units::kMmPerM; }
  double mean_deg() const { return compute_statistics(rad).mean * units::kDegPerRad; }
  double rms_mm() const { return compute_statistics(m).rmse * units::kMmPerM; }
};

Matrix6d gaussian(double translation_sigma_m, double rotation_sigma_rad) {
  Vector6d v;
  v << Eigen::Vector3d::Constant(translation_sigma_m * translation_sigma_m),
      Eigen::Vector3d::Constant(rotation_sigma_rad * rotation_sigma_rad);
  return v.asDiagonal();
}

ExperimentResult run_handeye_e5(const ReproduceOptions& options) {
  const sim::Scenario scenario = load_scenario_for(options, "paper_handeye.yaml");
  const handeye::CalibrationOptions calibration_options =
      handeye::read_calibration_options(scenario.calibration, scenario.source);
  const auto tracker = sim::make_tracker_noise(scenario)->gaussian();
  io::YamlMap vision_map(scenario.vision.params, scenario.vision.file, scenario.vision.prefix);
  const sim::GaussianPoseNoise vision = sim::read_gaussian_pose_noise(vision_map);
  ExperimentResult result;
  result.scenarios = {scenario.file};

  nlohmann::json datasets = nlohmann::json::array();
  std::string rows;
  double sums[10] = {0};
  double range_lo_m = 1e9, range_hi_m = 0.0, lever_m = 0.0;
  for (int index = 1; index <= scenario.dataset_count; ++index) {
    const int calibrated_on = index % scenario.dataset_count + 1;
    progress(options, "E5", fmt::format("dataset {}/{} (calibration of dataset {})", index, scenario.dataset_count,
                                        calibrated_on));
    const HandEyeTable& table = paper_handeye_table(options, calibrated_on);
    const Pose X[2] = {table.calibration->controllers[0].combined.T, table.calibration->controllers[1].combined.T};
    const sim::SimulatedDataset d = sim::simulate(scenario, index);
    const handeye::SampleSet samples = handeye::build_samples(d.measured, calibration_options.samples);

    const ChainAnalysis chain = analyse_chain(samples.samples, X[0], X[1]);
    const handeye::CombinedPose& T_W_B = chain.T_W_B;
    const PoseError target = pose_error(d.T_W_B, T_W_B.T);
    range_lo_m = std::min(range_lo_m, chain.range_m.min);
    range_hi_m = std::max(range_hi_m, chain.range_m.max);
    lever_m = X[0].translation().norm();

    Errors optical_vs[2], optical_truth, tracked_truth[2];
    for (int k = 0; k < 2; ++k) {
      optical_vs[k].m = chain.optical_vs_tracked_m[k];
      optical_vs[k].rad = chain.optical_vs_tracked_rad[k];
    }
    double predicted_sq[2] = {0, 0};
    const Matrix6d Sigma_H = tracker ? gaussian(tracker->translation_sigma_m, tracker->rotation_sigma_rad)
                                     : Matrix6d::Zero();
    const Matrix6d Sigma_B = gaussian(vision.translation_sigma_m, vision.rotation_sigma_rad);
    for (const handeye::HandEyeSample& s : samples.samples) {
      const Lookup truth = pose_at(d.truth_camera_at_images, s.t_s, 1e-6);
      const Pose T_W_C_optical = T_W_B.T * s.T_C_B.inverse();
      const Pose T_W_C_tracked[2] = {s.T_W_H1 * X[0], s.T_W_H2 * X[1]};
      for (int k = 0; k < 2; ++k) {
        if (truth.status == LookupStatus::kOk) tracked_truth[k].add(pose_error(truth.T, T_W_C_tracked[k]));
        // T_W_C_optical^-1 T_W_C_tracked = T_C_B e T_C_B^-1 for the chain residual e in B,
        // e ~ Ad((X T_C_B)^-1) xi_H + xi_B (joint_refinement.h); in C: Ad(T_C_B) e.
        const Matrix6d A = se3::adjoint(s.T_C_B) * se3::adjoint((X[k] * s.T_C_B).inverse());
        const Matrix6d A_B = se3::adjoint(s.T_C_B);
        const double scale = k == 0 ? s.variance_scale_H1 : s.variance_scale_H2;
        const Matrix6d C = scale * A * Sigma_H * A.transpose() + A_B * Sigma_B * A_B.transpose();
        predicted_sq[k] += C.topLeftCorner<3, 3>().trace();
      }
      if (truth.status == LookupStatus::kOk) optical_truth.add(pose_error(truth.T, T_W_C_optical));
    }
    const double n = static_cast<double>(samples.samples.size());
    const double values[10] = {target.translation_m * units::kMmPerM, target.rotation_rad * units::kDegPerRad,
                               optical_vs[0].mean_mm(),    optical_vs[0].mean_deg(),
                               optical_vs[1].mean_mm(),    optical_vs[1].mean_deg(),
                               optical_truth.mean_mm(),    optical_truth.mean_deg(),
                               tracked_truth[0].mean_mm(), tracked_truth[1].mean_mm()};
    for (int q = 0; q < 10; ++q) sums[q] += values[q];
    nlohmann::json row;
    row["id"] = index;
    row["calibrated_on_dataset"] = calibrated_on;
    row["samples"] = samples.samples.size();
    row["rejected"] = samples.rejected;
    row["target_chain_mm"] = values[0];
    row["target_chain_deg"] = values[1];
    row["optical_vs_camera1_mm"] = values[2];
    row["optical_vs_camera1_deg"] = values[3];
    row["optical_vs_camera2_mm"] = values[4];
    row["optical_vs_camera2_deg"] = values[5];
    row["optical_vs_camera1_rms_mm"] = optical_vs[0].rms_mm();
    row["optical_vs_camera2_rms_mm"] = optical_vs[1].rms_mm();
    row["predicted_optical_vs_camera1_rms_mm"] = std::sqrt(predicted_sq[0] / n) * units::kMmPerM;
    row["predicted_optical_vs_camera2_rms_mm"] = std::sqrt(predicted_sq[1] / n) * units::kMmPerM;
    row["optical_vs_truth_mm"] = values[6];
    row["optical_vs_truth_deg"] = values[7];
    row["camera1_vs_truth_mm"] = values[8];
    row["camera1_vs_truth_deg"] = tracked_truth[0].mean_deg();
    row["camera2_vs_truth_mm"] = values[9];
    row["camera2_vs_truth_deg"] = tracked_truth[1].mean_deg();
    datasets.push_back(row);
    rows += fmt::format("| {} | {} | {} | {} / {} | {} / {} ({} / {}) | {} / {} ({} / {}) | {} / {} | {} / {} | {} / {} |\n",
                        index, calibrated_on, samples.samples.size(), fixed(values[0]), fixed(values[1], 3),
                        fixed(values[2]), fixed(values[3], 3), fixed(optical_vs[0].rms_mm()),
                        fixed(std::sqrt(predicted_sq[0] / n) * units::kMmPerM), fixed(values[4]), fixed(values[5], 3),
                        fixed(optical_vs[1].rms_mm()), fixed(std::sqrt(predicted_sq[1] / n) * units::kMmPerM), fixed(values[6]),
                        fixed(values[7], 3), fixed(values[8]), fixed(tracked_truth[0].mean_deg(), 3), fixed(values[9]),
                        fixed(tracked_truth[1].mean_deg(), 3));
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
  result.json["vision_noise_mm"] = vision.translation_sigma_m * units::kMmPerM;
  result.json["vision_noise_deg"] = vision.rotation_sigma_rad * units::kDegPerRad;
  result.json["mean"] = {{"target_chain_mm", sums[0] / count}, {"target_chain_deg", sums[1] / count},
                         {"optical_vs_camera1_mm", sums[2] / count}, {"optical_vs_camera1_deg", sums[3] / count},
                         {"optical_vs_camera2_mm", sums[4] / count}, {"optical_vs_camera2_deg", sums[5] / count},
                         {"optical_vs_truth_mm", sums[6] / count}, {"optical_vs_truth_deg", sums[7] / count},
                         {"camera1_vs_truth_mm", sums[8] / count}, {"camera2_vs_truth_mm", sums[9] / count}};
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
      scenario.name, scenario.dataset_count, calibration_options.solver, calibration_options.set_count,
      calibration_options.set_size, paper::ref(paper::Section::kFilterAnalysis));
  md += "| dataset | calibrated on | samples | T_W_B vs truth | optical vs camera 1 (RMS / predicted) | optical vs "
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
      fixed(sums[1] / count, 3), cite.count("chain_poses_dataset1", datasets.empty() ? 0 : 2 * datasets[0]["samples"].get<long>()),
      fixed(sums[2] / count), fixed(sums[3] / count, 3), fixed(sums[4] / count), fixed(sums[5] / count, 3),
      vision.translation_sigma_m * units::kMmPerM, vision.rotation_sigma_rad * units::kDegPerRad,
      cite("range_min_m", range_lo_m, 1), cite("range_max_m", range_hi_m, 1), cite("lever_m", lever_m, 1),
      fixed(optical_truth_mm), compared(optical_truth_mm, tracked_truth_mm, 2), fixed(sums[8] / count),
      fixed(sums[9] / count), fixed(paper_c1_mm), fixed(paper_c2_mm), fixed(paper_c1_deg), fixed(paper_c2_deg),
      compared(std::min(paper_c1_mm, paper_c2_mm), ours_optical_mm, 2, "below", "above"),
      cite("optical_vs_tracked_mean_mm", ours_optical_mm));
  md += fmt::format("\nCommit {}.\n", git_commit());
  result.markdown = md;
  return result;
}

}  // namespace

CAMSTICK_REGISTER_EXPERIMENT("E5", "Target in the world through the chain; optical vs tracked camera pose",
                             run_handeye_e5);

}  // namespace camstick::experiments
