// E2R's run step. The paper_handeye datasets are simulated again from
// paper_handeye_rendered.yaml (same seed, motion and tracker noise; vision profile
// `rendered`), their images rendered in air and the target detected in them, and E2's
// table (experiments/handeye_experiment.h) is computed on the detected T_C_B, beside E2's
// oracle table. The chain of E5 (T_W_B from all chain poses with the next dataset's
// calibration, optical against tracked camera poses) is computed in both modes alike.
#include "experiments/vision_handeye_rendered.h"

#include <fmt/format.h>

#include <cmath>
#include <mutex>

#include "core/eval/statistics.h"
#include "core/geometry/pose_ops.h"
#include "core/handeye/combination.h"
#include "core/handeye/options.h"
#include "core/handeye/sample.h"
#include "core/io/yaml_map.h"
#include "core/stream/trajectory_lookup.h"
#include "core/units.h"
#include "experiments/parallel.h"
#include "experiments/vision_common.h"
#include "render/scenario_scene.h"
#include "sim/noise.h"

namespace camstick::experiments {
namespace {

DatasetTruth truth_of(const sim::SimulatedDataset& d) {
  DatasetTruth truth;
  truth.T_H1_C = d.T_H1_C;
  truth.T_H2_C = d.T_H2_C;
  truth.T_W_B = d.T_W_B;
  truth.camera_at_images = d.truth_camera_at_images;
  return truth;
}

ChainErrors chain_errors(const Dataset& measured, const sim::SimulatedDataset& d, const HandEyeTable& calibration,
                         const handeye::SampleOptions& sample_options) {
  const Pose X[2] = {calibration.calibration->controllers[0].combined.T,
                     calibration.calibration->controllers[1].combined.T};
  const handeye::SampleSet samples = handeye::build_samples(measured, sample_options);
  std::vector<Pose> chain;
  for (const handeye::HandEyeSample& s : samples.samples) {
    chain.push_back(s.T_W_H1 * X[0] * s.T_C_B);
    chain.push_back(s.T_W_H2 * X[1] * s.T_C_B);
  }
  ChainErrors out;
  out.samples = static_cast<long>(samples.samples.size());
  if (chain.empty()) return out;
  const Pose T_W_B = handeye::combine_poses(chain).T;
  const PoseError target = pose_error(d.T_W_B, T_W_B);
  out.target_m = target.translation_m;
  out.target_rad = target.rotation_rad;
  std::vector<double> vs_m[2], vs_rad[2], truth_m, truth_rad;
  for (const handeye::HandEyeSample& s : samples.samples) {
    const Pose T_W_C_optical = T_W_B * s.T_C_B.inverse();
    for (int k = 0; k < 2; ++k) {
      const PoseError e = pose_error(T_W_C_optical, (k == 0 ? s.T_W_H1 : s.T_W_H2) * X[k]);
      vs_m[k].push_back(e.translation_m);
      vs_rad[k].push_back(e.rotation_rad);
    }
    const Lookup truth = pose_at(d.truth_camera_at_images, s.t_s, 1e-6);
    if (truth.status == LookupStatus::kOk) {
      const PoseError e = pose_error(truth.T, T_W_C_optical);
      truth_m.push_back(e.translation_m);
      truth_rad.push_back(e.rotation_rad);
    }
  }
  for (int k = 0; k < 2; ++k) {
    out.optical_vs_m[k] = compute_statistics(vs_m[k]).mean;
    out.optical_vs_rad[k] = compute_statistics(vs_rad[k]).mean;
  }
  out.optical_truth_m = compute_statistics(truth_m).mean;
  out.optical_truth_rad = compute_statistics(truth_rad).mean;
  return out;
}

struct RenderedDataset {
  sim::SimulatedDataset simulated;
  RenderedVision vision;
  HandEyeTable table;
};

/// Simulates, renders, detects and calibrates dataset `index` of the rendered scenario.
RenderedDataset rendered_dataset(const ReproduceOptions& options, const sim::Scenario& scenario, int index) {
  RenderedDataset r;
  r.simulated = sim::simulate(scenario, index);
  const render::RenderScene scene = render::make_render_scene(scenario);
  r.vision = render_and_detect(r.simulated, scenario, detector_options_for(scene), options, "E2R");
  const handeye::CalibrationOptions configured = scenario.calibration_options;
  const long usable = static_cast<long>(handeye::build_samples(r.vision.measured, configured.samples).samples.size());
  r.table = run_handeye_table(r.vision.measured, truth_of(r.simulated), fit_options_to_samples(configured, usable));
  return r;
}

}  // namespace

RenderedHandEyeResult run_vision_handeye_rendered(const ReproduceOptions& options) {
  const sim::Scenario oracle_scenario = load_scenario_for(options, "paper_handeye.yaml");
  const sim::Scenario scenario = load_scenario_for(options, "paper_handeye_rendered.yaml");
  const handeye::CalibrationOptions configured = scenario.calibration_options;
  const handeye::CalibrationOptions oracle_configured = oracle_scenario.calibration_options;
  RenderedHandEyeResult result;
  result.scenario = scenario_facts(scenario);
  result.oracle_name = oracle_scenario.name;
  result.oracle_file = oracle_scenario.file;
  const render::RenderScene scene = render::make_render_scene(scenario);
  result.supersampling = scene.options.supersampling;
  result.sensor_noise_sigma = scene.options.sensor.noise_sigma;
  result.procedure = {configured.solver, configured.set_count, configured.set_size};
  io::YamlMap oracle_vision_map(oracle_scenario.vision.params, oracle_scenario.vision.file,
                                oracle_scenario.vision.prefix);
  const sim::GaussianPoseNoise oracle_vision = sim::read_gaussian_pose_noise(oracle_vision_map);
  result.oracle_vision_sigma_m = oracle_vision.translation_sigma_m;
  result.oracle_vision_sigma_rad = oracle_vision.rotation_sigma_rad;
  const int count = scenario.dataset_count;

  // The datasets on the pool (ReproduceOptions::jobs): each task renders in a GL context
  // of its own thread and reads a scenario of its own (yaml-cpp nodes are not safe to
  // read from two threads).
  std::vector<RenderedDataset> rendered(static_cast<size_t>(count));
  std::vector<std::shared_ptr<const sim::SimulatedDataset>> oracle(static_cast<size_t>(count));
  parallel_for(rendered.size(), options.jobs, [&](size_t slot) {
    const int index = static_cast<int>(slot) + 1;
    progress(options, "E2R", fmt::format("dataset {}/{}: simulate, render, detect, calibrate", index, count));
    rendered[slot] = rendered_dataset(options, load_scenario_for(options, "paper_handeye_rendered.yaml"), index);
    oracle[slot] = default_dataset(options, "paper_handeye.yaml", index);
  });

  for (int index = 1; index <= count; ++index) {
    const RenderedDataset& r = rendered[static_cast<size_t>(index - 1)];
    const std::shared_ptr<const HandEyeTable> o = paper_handeye_table(options, index);
    const int calibrated_on = index % count + 1;
    RenderedHandEyeRow row;
    row.id = index;
    row.calibrated_on = calibrated_on;
    row.chain_rendered = chain_errors(r.vision.measured, r.simulated,
                                      rendered[static_cast<size_t>(calibrated_on - 1)].table, configured.samples);
    const sim::SimulatedDataset& oracle_dataset = *oracle[static_cast<size_t>(index - 1)];
    row.chain_oracle = chain_errors(oracle_dataset.measured, oracle_dataset,
                                    *paper_handeye_table(options, calibrated_on), oracle_configured.samples);
    const Statistics e_m = compute_statistics(r.vision.error_m), e_rad = compute_statistics(r.vision.error_rad);
    const Statistics rms = compute_statistics(r.vision.corner_rms_px);
    row.images = r.vision.images;
    row.detected = r.vision.detected;
    row.skipped = r.vision.skipped;
    row.target_in_camera_error_mean_mm = e_m.mean * units::kMmPerM;
    row.target_in_camera_error_max_mm = e_m.max * units::kMmPerM;
    row.target_in_camera_error_mean_deg = e_rad.mean * units::kDegPerRad;
    row.target_in_camera_error_max_deg = e_rad.max * units::kDegPerRad;
    row.corner_error_rms_median_px = rms.median;
    row.oracle = numbers_only(*o);
    row.rendered = numbers_only(r.table);
    result.datasets.push_back(row);
  }

  std::vector<double> all_m, all_rad;
  for (const RenderedDataset& r : rendered) {
    all_m.insert(all_m.end(), r.vision.error_m.begin(), r.vision.error_m.end());
    all_rad.insert(all_rad.end(), r.vision.error_rad.begin(), r.vision.error_rad.end());
  }
  const Statistics all_e_m = compute_statistics(all_m), all_e_rad = compute_statistics(all_rad);
  result.detection_translation_mean_mm = all_e_m.mean * units::kMmPerM;
  result.detection_translation_max_mm = all_e_m.max * units::kMmPerM;
  result.detection_rotation_mean_deg = all_e_rad.mean * units::kDegPerRad;
  result.detection_rotation_max_deg = all_e_rad.max * units::kDegPerRad;
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT(
    "E2R", "Hand-eye calibration with T_C_B from rendered and detected images, beside oracle mode",
    run_vision_handeye_rendered, report_vision_handeye_rendered);

}  // namespace camstick::experiments
