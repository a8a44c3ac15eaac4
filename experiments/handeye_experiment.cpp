#include "experiments/handeye_experiment.h"

#include <fmt/format.h>

#include <memory>

#include "core/geometry/pose_ops.h"
#include "core/handeye/options.h"
#include "experiments/common.h"
#include "experiments/run_cache.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

/// Translation norm and angle of T_C1_C2 = X_1^-1 T_H1_H2 X_2 (identity when both are true).
PoseError camera_to_camera(const Pose& X_1, const Pose& X_2, const DatasetTruth& truth) {
  const Pose T_H1_H2 = truth.T_H1_C * truth.T_H2_C.inverse();
  return pose_error(Pose::Identity(), X_1.inverse() * T_H1_H2 * X_2);
}

}  // namespace

handeye::CalibrationOptions fit_options_to_samples(handeye::CalibrationOptions options, long samples) {
  const long needed = static_cast<long>(options.set_count) * options.set_size;
  if (samples >= needed) return options;
  options.set_count = static_cast<int>(std::max(2L, samples / options.set_size));
  if (static_cast<long>(options.set_count) * options.set_size > samples) {
    options.set_size = static_cast<int>(samples / options.set_count);
  }
  return options;
}

HandEyeTable run_handeye_table(const Dataset& measured, const DatasetTruth& truth,
                               const handeye::CalibrationOptions& options) {
  const handeye::SampleSet samples = handeye::build_samples(measured, options.samples);
  HandEyeTable table;
  table.samples = static_cast<long>(samples.samples.size());
  table.rejected = samples.rejected;
  auto calibration = std::make_shared<handeye::HandEyeCalibration>(handeye::calibrate(samples.samples, options));
  table.sets = static_cast<int>(calibration->sets.size());
  table.set_size = options.set_size;

  const Pose X_true[2] = {truth.T_H1_C, truth.T_H2_C};
  const auto& singles_1 = calibration->controllers[0].singles;
  const auto& singles_2 = calibration->controllers[1].singles;
  const double n = static_cast<double>(singles_1.size());
  for (size_t k = 0; k < singles_1.size(); ++k) {
    const PoseError tf = camera_to_camera(singles_1[k], singles_2[k], truth);
    table.handeye_single_m += tf.translation_m / n;
    table.handeye_single_rad += tf.rotation_rad / n;
    for (int c = 0; c < 2; ++c) {
      const PoseError e = pose_error(X_true[c], calibration->controllers[static_cast<size_t>(c)].singles[k]);
      table.camera_single_m[c] += e.translation_m / n;
      table.camera_single_rad[c] += e.rotation_rad / n;
    }
  }
  const PoseError combined =
      camera_to_camera(calibration->controllers[0].combined.T, calibration->controllers[1].combined.T, truth);
  table.handeye_combined_m = combined.translation_m;
  table.handeye_combined_rad = combined.rotation_rad;
  for (int c = 0; c < 2; ++c) {
    const PoseError e = pose_error(X_true[c], calibration->controllers[static_cast<size_t>(c)].combined.T);
    table.camera_combined_m[c] = e.translation_m;
    table.camera_combined_rad[c] = e.rotation_rad;
  }
  if (calibration->joint) {
    const handeye::JointResult& j = *calibration->joint;
    const PoseError joint = camera_to_camera(j.T_H1_C, j.T_H2_C, truth);
    table.handeye_joint_m = joint.translation_m;
    table.handeye_joint_rad = joint.rotation_rad;
    for (int c = 0; c < 2; ++c) {
      const PoseError e = pose_error(X_true[c], c == 0 ? j.T_H1_C : j.T_H2_C);
      table.camera_joint_m[c] = e.translation_m;
      table.camera_joint_rad[c] = e.rotation_rad;
      const Matrix6d cov = c == 0 ? j.covariance_H1_C() : j.covariance_H2_C();
      table.joint_sigma_m[c] = std::sqrt(cov.topLeftCorner<3, 3>().trace() / 3.0);
      table.joint_sigma_rad[c] = std::sqrt(cov.bottomRightCorner<3, 3>().trace() / 3.0);
    }
    const PoseError target = pose_error(truth.T_W_B, j.T_W_B);
    table.target_joint_m = target.translation_m;
    table.target_joint_rad = target.rotation_rad;
    table.joint_chi2_per_dof = j.chi2_per_dof;
  }
  table.calibration = std::move(calibration);
  return table;
}

HandEyeTable numbers_only(HandEyeTable table) {
  table.calibration.reset();
  return table;
}

std::shared_ptr<const HandEyeTable> paper_handeye_table(const ReproduceOptions& options, int index) {
  const auto make = [&] {
    const std::shared_ptr<const sim::SimulatedDataset> d = default_dataset(options, "paper_handeye.yaml", index);
    DatasetTruth truth;
    truth.T_H1_C = d->T_H1_C;
    truth.T_H2_C = d->T_H2_C;
    truth.T_W_B = d->T_W_B;
    const sim::Scenario scenario = load_scenario_for(options, "paper_handeye.yaml");
    const handeye::CalibrationOptions configured = scenario.calibration_options;
    const long usable = static_cast<long>(handeye::build_samples(d->measured, configured.samples).samples.size());
    return run_handeye_table(d->measured, truth, fit_options_to_samples(configured, usable));
  };
  if (!options.cache) return std::make_shared<const HandEyeTable>(make());
  return options.cache->handeye_tables.get(fmt::format("{}|{}", scenario_options_key(options), index), make);
}

}  // namespace camstick::experiments
