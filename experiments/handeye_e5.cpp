// E5's run step: on each paper_handeye dataset, with the calibration of a different
// dataset (the next one), T_W_B is estimated from all chain poses T_W_Hk X_k T_C_B by the
// paper's equal-weight Ceres pose optimization (core/handeye/combination.h); then each
// image's optical camera pose T_W_B T_C_B^-1 is compared with the tracked ones T_W_Hk X_k
// and all three with the truth.
#include "experiments/handeye_e5.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/eval/statistics.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/handeye/combination.h"
#include "core/handeye/options.h"
#include "core/stream/trajectory_lookup.h"
#include "core/units.h"
#include "experiments/chain_analysis.h"
#include "experiments/parallel.h"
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

}  // namespace

HandEyeE5Result run_handeye_e5(const ReproduceOptions& options) {
  const sim::Scenario scenario = load_scenario_for(options, "paper_handeye.yaml");
  const handeye::CalibrationOptions calibration_options = scenario.calibration_options;
  const auto tracker = sim::make_tracker_noise(scenario)->gaussian();
  io::YamlMap vision_map(scenario.vision.params, scenario.vision.file, scenario.vision.prefix);
  const sim::GaussianPoseNoise vision = sim::read_gaussian_pose_noise(vision_map);
  HandEyeE5Result result;
  result.scenario = scenario_facts(scenario);
  result.procedure = {calibration_options.solver, calibration_options.set_count, calibration_options.set_size};
  result.vision_noise_mm = vision.translation_sigma_m * units::kMmPerM;
  result.vision_noise_deg = vision.rotation_sigma_rad * units::kDegPerRad;

  // The datasets on the pool (ReproduceOptions::jobs), each filling its own slot.
  const size_t count = static_cast<size_t>(scenario.dataset_count);
  result.datasets.resize(count);
  std::vector<double> range_lo_m(count), range_hi_m(count);
  parallel_for(count, options.jobs, [&](size_t slot) {
    const int index = static_cast<int>(slot) + 1;
    const int calibrated_on = index % scenario.dataset_count + 1;
    progress(options, "E5",
             fmt::format("dataset {}/{} (calibration of dataset {})", index, scenario.dataset_count, calibrated_on));
    const std::shared_ptr<const HandEyeTable> table = paper_handeye_table(options, calibrated_on);
    const Pose X[2] = {table->calibration->controllers[0].combined.T, table->calibration->controllers[1].combined.T};
    const std::shared_ptr<const sim::SimulatedDataset> dataset = default_dataset(options, "paper_handeye.yaml", index);
    const sim::SimulatedDataset& d = *dataset;
    const handeye::SampleSet samples = handeye::build_samples(d.measured, calibration_options.samples);

    const ChainAnalysis chain = analyse_chain(samples.samples, X[0], X[1]);
    const handeye::CombinedPose& T_W_B = chain.T_W_B;
    const PoseError target = pose_error(d.T_W_B, T_W_B.T);
    range_lo_m[slot] = chain.range_m.min;
    range_hi_m[slot] = chain.range_m.max;
    // The lever of the last dataset's calibration, as the report cites it.
    if (slot + 1 == count) result.lever_m = X[0].translation().norm();

    Errors optical_vs[2], optical_truth, tracked_truth[2];
    for (int k = 0; k < 2; ++k) {
      optical_vs[k].m = chain.optical_vs_tracked_m[k];
      optical_vs[k].rad = chain.optical_vs_tracked_rad[k];
    }
    double predicted_sq[2] = {0, 0};
    const Matrix6d Sigma_H =
        tracker ? gaussian(tracker->translation_sigma_m, tracker->rotation_sigma_rad) : Matrix6d::Zero();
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
    HandEyeE5Row& row = result.datasets[slot];
    row.id = index;
    row.calibrated_on_dataset = calibrated_on;
    row.samples = static_cast<long>(samples.samples.size());
    row.rejected = samples.rejected;
    row.target_chain_mm = target.translation_m * units::kMmPerM;
    row.target_chain_deg = target.rotation_rad * units::kDegPerRad;
    row.optical_vs_camera1_mm = optical_vs[0].mean_mm();
    row.optical_vs_camera1_deg = optical_vs[0].mean_deg();
    row.optical_vs_camera2_mm = optical_vs[1].mean_mm();
    row.optical_vs_camera2_deg = optical_vs[1].mean_deg();
    row.optical_vs_camera1_rms_mm = optical_vs[0].rms_mm();
    row.optical_vs_camera2_rms_mm = optical_vs[1].rms_mm();
    row.predicted_optical_vs_camera1_rms_mm = std::sqrt(predicted_sq[0] / n) * units::kMmPerM;
    row.predicted_optical_vs_camera2_rms_mm = std::sqrt(predicted_sq[1] / n) * units::kMmPerM;
    row.optical_vs_truth_mm = optical_truth.mean_mm();
    row.optical_vs_truth_deg = optical_truth.mean_deg();
    row.camera1_vs_truth_mm = tracked_truth[0].mean_mm();
    row.camera1_vs_truth_deg = tracked_truth[0].mean_deg();
    row.camera2_vs_truth_mm = tracked_truth[1].mean_mm();
    row.camera2_vs_truth_deg = tracked_truth[1].mean_deg();
  });
  result.range_min_m = *std::min_element(range_lo_m.begin(), range_lo_m.end());
  result.range_max_m = *std::max_element(range_hi_m.begin(), range_hi_m.end());
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT("E5", "Target in the world through the chain; optical vs tracked camera pose",
                                 run_handeye_e5, report_handeye_e5);

}  // namespace camstick::experiments
