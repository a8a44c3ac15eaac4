// E3's run step: the transform between the camera poses propagated through controller 1
// and controller 2, TF_Cams = T_C1_C2, over each square dataset, with the calibration of
// the paper's procedure (from the matching paper_handeye dataset), the jointly refined and
// the true calibration, and the closed-form floor of the tracker noise.
#include "experiments/handeye_e3.h"

#include <fmt/format.h>

#include <cmath>

#include "core/geometry/se3.h"
#include "core/handeye/camera_agreement.h"
#include "core/handeye/options.h"
#include "core/units.h"
#include "core/version.h"
#include "experiments/parallel.h"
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

}  // namespace

HandEyeE3Result run_handeye_e3(const ReproduceOptions& options) {
  const sim::Scenario square = load_scenario_for(options, "paper_square.yaml");
  const sim::Scenario handeye = load_scenario_for(options, "paper_handeye.yaml");
  const handeye::CalibrationOptions calibration_options = handeye.calibration_options;
  const double max_gap_s = calibration_options.samples.max_tracking_gap_s;
  const auto noise = sim::make_tracker_noise(square)->gaussian();
  HandEyeE3Result result;
  result.scenario = scenario_facts(square);
  result.handeye_scenario_file = handeye.file;
  result.procedure = {calibration_options.solver, calibration_options.set_count, calibration_options.set_size};

  // The datasets on the pool (ReproduceOptions::jobs), each filling its own row.
  result.datasets.resize(static_cast<size_t>(square.dataset_count));
  parallel_for(result.datasets.size(), options.jobs, [&](size_t slot) {
    const int index = static_cast<int>(slot) + 1;
    const int calibrated_on = (index - 1) % handeye.dataset_count + 1;
    progress(options, "E3",
             fmt::format("dataset {}/{} (calibration of paper_handeye dataset {})", index, square.dataset_count,
                         calibrated_on));
    const std::shared_ptr<const HandEyeTable> table = paper_handeye_table(options, calibrated_on);
    const handeye::HandEyeCalibration& c = *table->calibration;
    const std::shared_ptr<const sim::SimulatedDataset> dataset = default_dataset(options, "paper_square.yaml", index);
    const sim::SimulatedDataset& d = *dataset;
    // The lever of the camera below the controllers, through which the rotation noise acts.
    if (index == 1) result.lever_m = d.T_H1_C.translation().norm();
    const auto& c1 = d.measured.controller_1;
    const auto& c2 = d.measured.controller_2;
    const handeye::CameraAgreement combined =
        handeye::camera_agreement(c1, c2, c.controllers[0].combined.T, c.controllers[1].combined.T, max_gap_s);
    const handeye::CameraAgreement truth = handeye::camera_agreement(c1, c2, d.T_H1_C, d.T_H2_C, max_gap_s);
    std::optional<handeye::CameraAgreement> joint;
    if (c.joint) joint = handeye::camera_agreement(c1, c2, c.joint->T_H1_C, c.joint->T_H2_C, max_gap_s);
    double predicted_mm = 0, predicted_deg = 0;
    if (noise) std::tie(predicted_mm, predicted_deg) = predicted_rms(d.T_H1_C, d.T_H2_C, *noise);

    HandEyeE3Row& row = result.datasets[slot];
    row.id = index;
    row.calibrated_on_paper_handeye_dataset = calibrated_on;
    row.stamps = combined.translation.count;
    row.unmatched = combined.unmatched;
    row.cams_mean_mm = combined.translation.mean * units::kMmPerM;
    row.cams_max_mm = combined.translation.max * units::kMmPerM;
    row.cams_max_dev_mm = combined.translation.max_deviation * units::kMmPerM;
    row.cams_std_mm = combined.translation.std * units::kMmPerM;
    row.cams_mean_deg = combined.rotation.mean * units::kDegPerRad;
    row.cams_max_deg = combined.rotation.max * units::kDegPerRad;
    row.cams_max_dev_deg = combined.rotation.max_deviation * units::kDegPerRad;
    row.cams_std_deg = combined.rotation.std * units::kDegPerRad;
    row.cams_truth_mean_mm = truth.translation.mean * units::kMmPerM;
    row.cams_truth_mean_deg = truth.rotation.mean * units::kDegPerRad;
    row.cams_truth_rms_mm = truth.translation.rmse * units::kMmPerM;
    row.cams_truth_rms_deg = truth.rotation.rmse * units::kDegPerRad;
    row.predicted_truth_rms_mm = predicted_mm * units::kMmPerM;
    row.predicted_truth_rms_deg = predicted_deg * units::kDegPerRad;
    if (joint) {
      row.cams_joint_mean_mm = joint->translation.mean * units::kMmPerM;
      row.cams_joint_mean_deg = joint->rotation.mean * units::kDegPerRad;
    }

    if (index == 1 && options.figures) {
      const TimeSeries distance =
          deviation_series("distance deviation [mm]", combined.t_s, combined.translation_m, units::kMmPerM);
      const TimeSeries angle =
          deviation_series("rotation deviation [deg]", combined.t_s, combined.rotation_rad, units::kDegPerRad);
      result.figures.push_back(plot_deviation_over_time(
          options.out_dir, "e3_cams_dataset1.png",
          fmt::format("E3: camera via controller 1 vs 2, dataset 1 ({}, {})", square.name, git_commit()),
          {distance, angle}));
    }
  });
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT("E3", "Camera poses through the two controllers: the transform between them",
                                 run_handeye_e3, report_handeye_e3);

}  // namespace camstick::experiments
