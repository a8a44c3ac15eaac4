// E3: the paper's camera-pose analysis (Sec. 4.2, its real camera-to-camera table and simulated mean): the
// transform between the camera poses propagated through controller 1 and controller 2,
// TF_Cams = T_C1_C2, over each square dataset, with the calibration of the paper's
// procedure (from the matching paper_handeye dataset), beside the jointly refined and
// the true calibration and the closed-form floor of the tracker noise.
#include <fmt/format.h>

#include <cmath>

#include "core/units.h"
#include "core/geometry/se3.h"
#include "core/handeye/camera_agreement.h"
#include "core/handeye/options.h"
#include "core/version.h"
#include "experiments/common.h"
#include "experiments/handeye_experiment.h"
#include "experiments/paper_values.h"
#include "sim/noise.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {


/// RMS of |t| and of the angle of T_C1_C2 for perfect X under body-frame tracker noise
/// of per-axis sigmas: to first order T_C1_C2 = Exp(-Ad(X_1^-1) xi_1 + Ad(X_2^-1) xi_2).
std::pair<double, double> predicted_rms(const Pose& X_1, const Pose& X_2, const sim::GaussianPoseNoise& noise) {
  Vector6d variances;
  variances << Eigen::Vector3d::Constant(noise.translation_sigma_m * noise.translation_sigma_m),
      Eigen::Vector3d::Constant(noise.rotation_sigma_rad * noise.rotation_sigma_rad);
  const Matrix6d Sigma = variances.asDiagonal();
  const Matrix6d A_1 = se3::adjoint(X_1.inverse()), A_2 = se3::adjoint(X_2.inverse());
  const Matrix6d C = A_1 * Sigma * A_1.transpose() + A_2 * Sigma * A_2.transpose();
  return {std::sqrt(C.topLeftCorner<3, 3>().trace()), std::sqrt(C.bottomRightCorner<3, 3>().trace())};
}

ExperimentResult run_handeye_e3(const ReproduceOptions& options) {
  const sim::Scenario square = load_scenario_for(options, "paper_square.yaml");
  const sim::Scenario handeye = load_scenario_for(options, "paper_handeye.yaml");
  const handeye::CalibrationOptions calibration_options =
      handeye::read_calibration_options(handeye.calibration, handeye.source);
  const double max_gap_s = calibration_options.samples.max_tracking_gap_s;
  const auto noise = sim::make_tracker_noise(square)->gaussian();
  ExperimentResult result;
  result.scenarios = {square.file, handeye.file};

  nlohmann::json datasets = nlohmann::json::array();
  std::string rows;
  double sum_mean_mm = 0, sum_mean_deg = 0, sum_truth_mm = 0, sum_truth_deg = 0, sum_joint_mm = 0, sum_joint_deg = 0;
  double predicted_mm = 0, predicted_deg = 0, sum_truth_rms_mm = 0, sum_truth_rms_deg = 0;
  for (int index = 1; index <= square.dataset_count; ++index) {
    const int calibrated_on = (index - 1) % handeye.dataset_count + 1;
    progress(options, "E3", fmt::format("dataset {}/{} (calibration of paper_handeye dataset {})", index,
                                        square.dataset_count, calibrated_on));
    const HandEyeTable& table = paper_handeye_table(options, calibrated_on);
    const handeye::HandEyeCalibration& c = *table.calibration;
    const sim::SimulatedDataset d = sim::simulate(square, index);
    const auto& c1 = d.measured.controller_1;
    const auto& c2 = d.measured.controller_2;
    const handeye::CameraAgreement combined = handeye::camera_agreement(
        c1, c2, c.controllers[0].combined.T, c.controllers[1].combined.T, max_gap_s);
    const handeye::CameraAgreement truth = handeye::camera_agreement(c1, c2, d.T_H1_C, d.T_H2_C, max_gap_s);
    std::optional<handeye::CameraAgreement> joint;
    if (c.joint) joint = handeye::camera_agreement(c1, c2, c.joint->T_H1_C, c.joint->T_H2_C, max_gap_s);
    if (noise) std::tie(predicted_mm, predicted_deg) = predicted_rms(d.T_H1_C, d.T_H2_C, *noise);

    nlohmann::json row;
    row["id"] = index;
    row["calibrated_on_paper_handeye_dataset"] = calibrated_on;
    row["stamps"] = combined.translation.count;
    row["unmatched"] = combined.unmatched;
    row["cams_mean_mm"] = combined.translation.mean * units::kMmPerM;
    row["cams_max_mm"] = combined.translation.max * units::kMmPerM;
    row["cams_max_dev_mm"] = combined.translation.max_deviation * units::kMmPerM;
    row["cams_std_mm"] = combined.translation.std * units::kMmPerM;
    row["cams_mean_deg"] = combined.rotation.mean * units::kDegPerRad;
    row["cams_max_deg"] = combined.rotation.max * units::kDegPerRad;
    row["cams_max_dev_deg"] = combined.rotation.max_deviation * units::kDegPerRad;
    row["cams_std_deg"] = combined.rotation.std * units::kDegPerRad;
    row["cams_truth_mean_mm"] = truth.translation.mean * units::kMmPerM;
    row["cams_truth_mean_deg"] = truth.rotation.mean * units::kDegPerRad;
    row["cams_truth_rms_mm"] = truth.translation.rmse * units::kMmPerM;
    row["cams_truth_rms_deg"] = truth.rotation.rmse * units::kDegPerRad;
    row["predicted_truth_rms_mm"] = predicted_mm * units::kMmPerM;
    row["predicted_truth_rms_deg"] = predicted_deg * units::kDegPerRad;
    if (joint) {
      row["cams_joint_mean_mm"] = joint->translation.mean * units::kMmPerM;
      row["cams_joint_mean_deg"] = joint->rotation.mean * units::kDegPerRad;
      sum_joint_mm += joint->translation.mean * units::kMmPerM;
      sum_joint_deg += joint->rotation.mean * units::kDegPerRad;
    }
    datasets.push_back(row);
    sum_mean_mm += combined.translation.mean * units::kMmPerM;
    sum_mean_deg += combined.rotation.mean * units::kDegPerRad;
    sum_truth_mm += truth.translation.mean * units::kMmPerM;
    sum_truth_deg += truth.rotation.mean * units::kDegPerRad;
    sum_truth_rms_mm += truth.translation.rmse * units::kMmPerM;
    sum_truth_rms_deg += truth.rotation.rmse * units::kDegPerRad;
    rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", index,
                        calibrated_on, combined.translation.count, fixed(combined.translation.mean * units::kMmPerM),
                        fixed(combined.translation.max * units::kMmPerM), fixed(combined.translation.max_deviation * units::kMmPerM),
                        fixed(combined.translation.std * units::kMmPerM), fixed(combined.rotation.mean * units::kDegPerRad, 3),
                        fixed(combined.rotation.max * units::kDegPerRad, 3), fixed(combined.rotation.max_deviation * units::kDegPerRad, 3),
                        fixed(combined.rotation.std * units::kDegPerRad, 3),
                        joint ? fixed(joint->translation.mean * units::kMmPerM) : std::string("—"),
                        joint ? fixed(joint->rotation.mean * units::kDegPerRad, 3) : std::string("—"),
                        fixed(truth.translation.mean * units::kMmPerM), fixed(truth.rotation.mean * units::kDegPerRad, 3));

    if (index == 1 && options.figures) {
      const TimeSeries distance =
          deviation_series("distance deviation [mm]", combined.t_s, combined.translation_m, units::kMmPerM);
      const TimeSeries angle = deviation_series("rotation deviation [deg]", combined.t_s, combined.rotation_rad, units::kDegPerRad);
      result.figures.push_back(plot_deviation_over_time(
          options.out_dir, "e3_cams_dataset1.png",
          fmt::format("E3: camera via controller 1 vs 2, dataset 1 ({}, {})", square.name,
                      git_commit()),
          {distance, angle}));
    }
  }
  const double count = square.dataset_count;
  result.json["datasets"] = datasets;
  result.json["paper"] = {{"cams_mean_mm", paper::kSimCamerasMeanMm}, {"cams_mean_deg", paper::kSimCamerasMeanDeg}};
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
  result.json["paper_real"] = paper_real;
  result.json["mean"] = {{"cams_mean_mm", sum_mean_mm / count},       {"cams_mean_deg", sum_mean_deg / count},
                         {"cams_joint_mean_mm", sum_joint_mm / count}, {"cams_joint_mean_deg", sum_joint_deg / count},
                         {"cams_truth_mean_mm", sum_truth_mm / count}, {"cams_truth_mean_deg", sum_truth_deg / count}};

  result.json["scenario"] = scenario_json(square);
  Cited cite(result.json["cited"]);
  // The paper's rows whose eps_max is below their mean: eps_max is a deviation from the mean there.
  std::string max_below_mean;
  for (int i = 0; i < 5; ++i) {
    if (paper::kRealCamerasMm[i].max_dev < paper::kRealCamerasMm[i].mean) {
      max_below_mean += fmt::format("{}dataset {} has epsilon_max {} mm below its mean of {} mm",
                                    max_below_mean.empty() ? "" : "; ", i + 1, fixed(paper::kRealCamerasMm[i].max_dev),
                                    fixed(paper::kRealCamerasMm[i].mean));
    }
  }
  std::string md;
  md += fmt::format(
      "Scenario `{}` ({} datasets of {} s, tracking at {:g} Hz, tracker noise `{}`); each dataset uses the "
      "calibration of the paper's procedure (`{}`, {} x {}, combination) from the paper_handeye dataset of "
      "the same number (same stick; a different recording). TF_Cams = T_C1_C2 = (T_W_H1 X_1)^-1 (T_W_H2 X_2) "
      "at every tracking stamp. `max` is the largest value, `max dev` the largest deviation from the mean "
      "(what the paper's epsilon_max is in its {}{}).\n\n",
      square.name, square.dataset_count, fmt::join(square.durations_s, "/"), square.rates.tracking_hz,
      square.tracker_noise.kind, calibration_options.solver, calibration_options.set_count,
      calibration_options.set_size, paper::ref(paper::Table::kRealTracking),
      max_below_mean.empty() ? "" : ", and must be in its " + paper::ref(paper::Table::kRealCameras) + ": its " + max_below_mean);
  md += "| dataset | calibrated on | stamps | mean [mm] | max [mm] | max dev [mm] | std [mm] | mean [deg] | "
        "max [deg] | max dev [deg] | std [deg] | mean, joint X [mm] | mean, joint X [deg] | mean, true X [mm] | "
        "mean, true X [deg] |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
        rows;
  md += fmt::format("| **mean** | | | **{}** | | | | **{}** | | | | {} | {} | {} | {} |\n\n", fixed(sum_mean_mm / count),
                    fixed(sum_mean_deg / count, 3), fixed(sum_joint_mm / count), fixed(sum_joint_deg / count, 3),
                    fixed(sum_truth_mm / count), fixed(sum_truth_deg / count, 3));
  md += fmt::format("Paper: simulated mean {} mm / {} deg ({}); real system ({}), mean {} mm / {} deg:\n\n",
                    fixed(paper::kSimCamerasMeanMm), fixed(paper::kSimCamerasMeanDeg),
                    paper::ref(paper::Section::kHandEyeAnalysis), paper::ref(paper::Table::kRealCameras),
                    fixed(paper::kRealCamerasMeanMm), fixed(paper::kRealCamerasMeanDeg));
  md += "| dataset | mean [mm] | eps_max [mm] | sigma [mm] | mean [deg] | eps_max [deg] | sigma [deg] |\n"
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
  // The lever of the camera below the controllers and what the rotation noise does through it.
  const sim::SimulatedDataset geometry = sim::simulate(square, 1);
  const double lever_m = geometry.T_H1_C.translation().norm();
  const double paper_op_mm = 0.5 * (paper::mean_of(paper::kSimHandEyeMm, &paper::HandEyeRow::c1_op) +
                                    paper::mean_of(paper::kSimHandEyeMm, &paper::HandEyeRow::c2_op));
  md += "\n**Why ours and the paper's differ.**\n\n";
  md += fmt::format(
      "- *The floor is the tracker.* With the true X_1, X_2 the mean is {} mm / {} deg: the two controllers' "
      "noise carried to the camera, to first order T_C1_C2 = Exp(-Ad(X_1^-1) xi_1 + Ad(X_2^-1) xi_2), whose "
      "predicted RMS is {} mm / {} deg (measured {} mm / {} deg).",
      fixed(sum_truth_mm / count), fixed(sum_truth_deg / count, 3), fixed(predicted_mm * units::kMmPerM),
      fixed(predicted_deg * units::kDegPerRad, 3), cite("truth_rms_mm", sum_truth_rms_mm / count),
      cite("truth_rms_deg", sum_truth_rms_deg / count, 3));
  if (noise) {
    const double swing_mm = noise->rotation_sigma_rad * lever_m * units::kMmPerM;
    const double translation_mm = noise->translation_sigma_m * units::kMmPerM;
    md += fmt::format(
        " The rotation noise of {:g} deg per axis moves the camera, {} m from the controller, by {} mm per axis "
        "perpendicular to the lever, {} the {:g} mm of translation noise: the leverage the paper names.",
        noise->rotation_sigma_rad * units::kDegPerRad, cite("lever_m", lever_m), cite("rotation_swing_mm", swing_mm),
        compared(swing_mm, translation_mm, 2, "below", "above"), translation_mm);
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
      fixed(paper::kSimCamerasMeanMm), cite("paper_calibration_quadrature_mm", paper_op_mm * paper_op_mm / (2.0 * paper::kSimCamerasMeanMm)),
      paper::kNoiseMm, paper::kNoiseDeg, fixed(paper::kSimTrackingStdMm), cite("paper_closed_form_std_mm", paper_closed_std_mm),
      paper::kLeverM, fixed(paper::kSimTrackingStdMm), fixed(paper_closed_std_mm),
      cite("scaled_floor_mm", sum_truth_mm / count * e1_ratio), fixed(paper::kSimCamerasMeanMm));
  md += fmt::format(
      "- *Against the real system* ({} mm / {} deg): the paper names the reasons, drift and outliers of "
      "the real tracker, which our `paper` noise profile does not have (the `drift` and `outliers` profiles "
      "of sim/noise.h model them).\n"
      "- *Maxima* grow with the number of samples: ours are over {} stamps per dataset at {:g} Hz.\n",
      fixed(paper::kRealCamerasMeanMm), fixed(paper::kRealCamerasMeanDeg),
      datasets.empty() ? 0L : datasets[0]["stamps"].get<long>(), square.rates.tracking_hz);
  if (!result.figures.empty()) md += fmt::format("\n![E3 dataset 1]({})\n", result.figures.front());
  md += fmt::format("\nCommit {}.\n", git_commit());
  result.markdown = md;
  return result;
}

}  // namespace

CAMSTICK_REGISTER_EXPERIMENT("E3", "Camera poses through the two controllers: the transform between them",
                             run_handeye_e3);

}  // namespace camstick::experiments
