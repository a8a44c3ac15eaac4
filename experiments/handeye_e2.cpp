// E2's run step on paper_handeye.yaml: per dataset, the N single calibrations, the Ceres
// combination and the joint refinement scored against the truth (the table shared with
// E3 and E5); then every solver on dataset 1 and the calibration motion's amplitude as
// an ablation.
#include "experiments/handeye_e2.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <functional>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "core/handeye/options.h"
#include "core/handeye/solver.h"
#include "core/io/yaml_map.h"
#include "core/units.h"
#include "experiments/fusion_evaluation.h"
#include "experiments/parallel.h"
#include "sim/noise.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

/// Single and combined camera-pose errors of one variant of dataset 1 (joint refinement off).
HandEyeVariant run_variant(const std::string& label, const Dataset& measured, const DatasetTruth& truth,
                           const handeye::CalibrationOptions& options) {
  HandEyeVariant v;
  v.label = label;
  try {
    v.table = numbers_only(run_handeye_table(measured, truth, options));
    v.ok = true;
  } catch (const InputError& e) {
    v.error = e.what();
  }
  return v;
}

DatasetTruth truth_of(const sim::SimulatedDataset& d) {
  DatasetTruth truth;
  truth.T_H1_C = d.T_H1_C;
  truth.T_H2_C = d.T_H2_C;
  truth.T_W_B = d.T_W_B;
  return truth;
}

}  // namespace

HandEyeE2Result run_handeye_e2(const ReproduceOptions& options) {
  const sim::Scenario scenario = load_scenario_for(options, "paper_handeye.yaml");
  const handeye::CalibrationOptions configured = scenario.calibration_options;
  HandEyeE2Result result;
  result.scenario = scenario_facts(scenario);
  result.solver = configured.solver;
  result.set_selection = handeye::to_string(configured.set_selection);
  result.robust_loss = configured.joint.robust_loss;
  io::YamlMap vision_map(scenario.vision.params, scenario.vision.file, scenario.vision.prefix);
  const sim::GaussianPoseNoise vision = sim::read_gaussian_pose_noise(vision_map);
  result.vision_noise_mm = vision.translation_sigma_m * units::kMmPerM;
  result.vision_noise_deg = vision.rotation_sigma_rad * units::kDegPerRad;

  // Every solver, and the motion's amplitude, on dataset 1 (the procedure without the
  // joint refinement, which does not depend on the solver beyond its start).
  const std::shared_ptr<const sim::SimulatedDataset> dataset1 = default_dataset(options, "paper_handeye.yaml", 1);
  const sim::SimulatedDataset& d1 = *dataset1;
  const DatasetTruth truth1 = truth_of(d1);
  const long usable1 = static_cast<long>(handeye::build_samples(d1.measured, configured.samples).samples.size());
  handeye::CalibrationOptions base = fit_options_to_samples(configured, usable1);
  base.joint_refinement = false;
  result.amplitudes_deg = {5.0, 10.0, 20.0, 30.0};

  // One task per calibration, on the pool (ReproduceOptions::jobs): each fills its own slot
  // and reads no YAML node another task reads.
  std::vector<std::function<void()>> tasks;
  result.datasets.resize(static_cast<size_t>(scenario.dataset_count));
  for (int index = 1; index <= scenario.dataset_count; ++index) {
    tasks.push_back([&, index] {
      progress(options, "E2", fmt::format("dataset {}/{}: simulate and calibrate", index, scenario.dataset_count));
      result.datasets[static_cast<size_t>(index - 1)] = numbers_only(*paper_handeye_table(options, index));
    });
  }
  const std::vector<std::string> solvers = handeye::solver_names();
  result.solvers.resize(solvers.size());
  for (size_t k = 0; k < solvers.size(); ++k) {
    tasks.push_back([&, k] {
      progress(options, "E2", fmt::format("dataset 1: solver {}", solvers[k]));
      handeye::CalibrationOptions o = base;
      o.solver = solvers[k];
      result.solvers[k] = run_variant(solvers[k], d1.measured, truth1, o);
    });
  }
  for (const handeye::SetSelection selection : {handeye::SetSelection::kContiguous, handeye::SetSelection::kRandom}) {
    tasks.push_back([&, selection] {
      handeye::CalibrationOptions o = base;
      o.set_selection = selection;
      const HandEyeVariant v =
          run_variant(fmt::format("{} sets", handeye::to_string(selection)), d1.measured, truth1, o);
      (selection == handeye::SetSelection::kContiguous ? result.contiguous_selection : result.random_selection) = v;
    });
  }
  result.amplitudes.resize(result.amplitudes_deg.size());
  for (size_t k = 0; k < result.amplitudes_deg.size(); ++k) {
    tasks.push_back([&, k] {
      const double amplitude = result.amplitudes_deg[k];
      progress(options, "E2", fmt::format("dataset 1 at motion amplitude +-{:g} deg", amplitude));
      // A scenario of its own: yaml-cpp nodes are not safe to read from two threads, and a
      // copied Scenario would share the nodes of `scenario` (and assigning to them would
      // write into its motion section).
      sim::Scenario varied = load_scenario_for(options, "paper_handeye.yaml");
      for (const char* key : {"azimuth_amplitude_deg", "elevation_amplitude_deg", "roll_amplitude_deg"}) {
        varied.motion.params[key] = amplitude;
      }
      const sim::SimulatedDataset dv = sim::simulate(varied, 1);
      const long usable = static_cast<long>(handeye::build_samples(dv.measured, base.samples).samples.size());
      result.amplitudes[k] = run_variant(fmt::format("+-{:g} deg", amplitude), dv.measured, truth_of(dv),
                                         fit_options_to_samples(base, usable));
    });
  }
  tasks.push_back([&] {
    result.scenario_selection = run_variant(
        fmt::format("{} sets (the scenario's)", handeye::to_string(base.set_selection)), d1.measured, truth1, base);
  });
  parallel_for(tasks.size(), options.jobs, [&](size_t i) { tasks[i](); });
  result.base_set_selection = handeye::to_string(base.set_selection);
  result.scenario_amplitude_deg = scenario.motion.params["azimuth_amplitude_deg"]
                                      ? scenario.motion.params["azimuth_amplitude_deg"].as<double>()
                                      : 0.0;

  const Pose T_H1_H2 = truth1.T_H1_C * truth1.T_H2_C.inverse();
  result.x1_angle_deg = so3::angle(truth1.T_H1_C.linear()) * units::kDegPerRad;
  result.x2_angle_deg = so3::angle(truth1.T_H2_C.linear()) * units::kDegPerRad;
  result.controllers_angle_deg = so3::angle(T_H1_H2.linear()) * units::kDegPerRad;
  // The tracker noise carried to the camera through X_1 (E|x| of its covariance there).
  if (const auto tracker = sim::make_tracker_noise(scenario)->gaussian()) {
    Vector6d v;
    v << Eigen::Vector3d::Constant(tracker->translation_sigma_m * tracker->translation_sigma_m),
        Eigen::Vector3d::Constant(tracker->rotation_sigma_rad * tracker->rotation_sigma_rad);
    const Matrix6d A = se3::adjoint(d1.T_H1_C.inverse());
    const Matrix6d C = A * Matrix6d(v.asDiagonal()) * A.transpose();
    result.tracker_at_camera_mm = expected_gaussian_norm(C.topLeftCorner<3, 3>()) * units::kMmPerM;
  }
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT("E2", "Hand-eye calibration: 20 singles, their combination and the joint refinement",
                                 run_handeye_e2, report_handeye_e2);

}  // namespace camstick::experiments
