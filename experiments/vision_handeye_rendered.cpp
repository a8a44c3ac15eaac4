// E2R: the hand-eye experiment in rendered mode. The paper_handeye datasets are simulated
// again from paper_handeye_rendered.yaml (same seed, motion and tracker noise; vision
// profile `rendered`), their images rendered in air and the target detected in them, and
// E2's table (experiments/handeye_experiment.h) is computed on the detected T_C_B, beside
// E2's oracle table. The chain of E5 (T_W_B from all chain poses with the next dataset's
// calibration, optical against tracked camera poses) is computed in both modes alike.
#include <fmt/format.h>

#include <cmath>
#include <mutex>

#include "core/units.h"
#include "core/eval/statistics.h"
#include "core/geometry/pose_ops.h"
#include "core/handeye/combination.h"
#include "core/handeye/options.h"
#include "core/handeye/sample.h"
#include "core/stream/trajectory_lookup.h"
#include "core/version.h"
#include "experiments/common.h"
#include "experiments/handeye_experiment.h"
#include "experiments/paper_values.h"
#include "core/io/yaml_map.h"
#include "sim/noise.h"
#include "experiments/vision_common.h"
#include "render/scenario_scene.h"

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

/// E5's chain on one dataset with calibration X (mean errors, m and rad).
struct Chain {
  double target_m = 0, target_rad = 0;
  double optical_vs_m[2] = {0, 0}, optical_vs_rad[2] = {0, 0};
  double optical_truth_m = 0, optical_truth_rad = 0;
  long samples = 0;
};

Chain chain_errors(const Dataset& measured, const sim::SimulatedDataset& d, const HandEyeTable& calibration,
                   const handeye::SampleOptions& sample_options) {
  const Pose X[2] = {calibration.calibration->controllers[0].combined.T,
                     calibration.calibration->controllers[1].combined.T};
  const handeye::SampleSet samples = handeye::build_samples(measured, sample_options);
  std::vector<Pose> chain;
  for (const handeye::HandEyeSample& s : samples.samples) {
    chain.push_back(s.T_W_H1 * X[0] * s.T_C_B);
    chain.push_back(s.T_W_H2 * X[1] * s.T_C_B);
  }
  Chain out;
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

struct Mode {
  HandEyeTable table;
  Chain chain;
};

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
  const handeye::CalibrationOptions configured = handeye::read_calibration_options(scenario.calibration, scenario.source);
  const long usable = static_cast<long>(handeye::build_samples(r.vision.measured, configured.samples).samples.size());
  r.table = run_handeye_table(r.vision.measured, truth_of(r.simulated), fit_options_to_samples(configured, usable));
  return r;
}

double value_m(const HandEyeTable& t, const char* stem) {
  const std::string s = stem;
  if (s == "handeye_single") return t.handeye_single_m;
  if (s == "handeye_combined") return t.handeye_combined_m;
  if (s == "handeye_joint") return t.handeye_joint_m;
  const int c = s.rfind("camera1", 0) == 0 ? 0 : 1;
  if (s.find("single") != std::string::npos) return t.camera_single_m[c];
  if (s.find("combined") != std::string::npos) return t.camera_combined_m[c];
  return t.camera_joint_m[c];
}

double value_rad(const HandEyeTable& t, const char* stem) {
  const std::string s = stem;
  if (s == "handeye_single") return t.handeye_single_rad;
  if (s == "handeye_combined") return t.handeye_combined_rad;
  if (s == "handeye_joint") return t.handeye_joint_rad;
  const int c = s.rfind("camera1", 0) == 0 ? 0 : 1;
  if (s.find("single") != std::string::npos) return t.camera_single_rad[c];
  if (s.find("combined") != std::string::npos) return t.camera_combined_rad[c];
  return t.camera_joint_rad[c];
}

const char* kStems[] = {"handeye_single", "handeye_combined", "handeye_joint",   "camera1_single", "camera1_combined",
                        "camera1_joint",  "camera2_single",   "camera2_combined", "camera2_joint"};

ExperimentResult run_vision_handeye_rendered(const ReproduceOptions& options) {
  const sim::Scenario oracle_scenario = load_scenario_for(options, "paper_handeye.yaml");
  const sim::Scenario scenario = load_scenario_for(options, "paper_handeye_rendered.yaml");
  const handeye::CalibrationOptions configured = handeye::read_calibration_options(scenario.calibration, scenario.source);
  const handeye::CalibrationOptions oracle_configured =
      handeye::read_calibration_options(oracle_scenario.calibration, oracle_scenario.source);
  ExperimentResult result;
  result.scenarios = {oracle_scenario.file, scenario.file};
  const int count = scenario.dataset_count;

  std::vector<RenderedDataset> rendered;
  std::vector<sim::SimulatedDataset> oracle;
  for (int index = 1; index <= count; ++index) {
    progress(options, "E2R", fmt::format("dataset {}/{}: simulate, render, detect, calibrate", index, count));
    rendered.push_back(rendered_dataset(options, scenario, index));
    oracle.push_back(sim::simulate(oracle_scenario, index));
  }

  nlohmann::json datasets = nlohmann::json::array();
  std::string detection_rows, table_rows_mm, table_rows_deg, chain_rows;
  std::map<std::string, double> sums;
  for (int index = 1; index <= count; ++index) {
    const RenderedDataset& r = rendered[static_cast<size_t>(index - 1)];
    const HandEyeTable& o = paper_handeye_table(options, index);
    const int calibrated_on = index % count + 1;
    const Chain chain_r = chain_errors(r.vision.measured, r.simulated, rendered[static_cast<size_t>(calibrated_on - 1)].table,
                                       configured.samples);
    const Chain chain_o = chain_errors(oracle[static_cast<size_t>(index - 1)].measured, oracle[static_cast<size_t>(index - 1)],
                                       paper_handeye_table(options, calibrated_on), oracle_configured.samples);
    const Statistics e_m = compute_statistics(r.vision.error_m), e_rad = compute_statistics(r.vision.error_rad);
    const Statistics rms = compute_statistics(r.vision.corner_rms_px);

    nlohmann::json row;
    row["id"] = index;
    row["images"] = r.vision.images;
    row["detected"] = r.vision.detected;
    row["skipped"] = r.vision.skipped;
    row["target_in_camera_error_mean_mm"] = e_m.mean * units::kMmPerM;
    row["target_in_camera_error_max_mm"] = e_m.max * units::kMmPerM;
    row["target_in_camera_error_mean_deg"] = e_rad.mean * units::kDegPerRad;
    row["target_in_camera_error_max_deg"] = e_rad.max * units::kDegPerRad;
    row["corner_error_rms_median_px"] = rms.median;
    row["rendered_samples"] = r.table.samples;
    row["oracle_samples"] = o.samples;
    std::string cells_mm, cells_deg;
    for (const char* stem : kStems) {
      for (const auto& [mode, table] : {std::pair{"oracle", &o}, std::pair{"rendered", &r.table}}) {
        const double mm = value_m(*table, stem) * units::kMmPerM, deg = value_rad(*table, stem) * units::kDegPerRad;
        row[fmt::format("{}_{}_mm", mode, stem)] = mm;
        row[fmt::format("{}_{}_deg", mode, stem)] = deg;
        sums[fmt::format("{}_{}_mm", mode, stem)] += mm / count;
        sums[fmt::format("{}_{}_deg", mode, stem)] += deg / count;
      }
    }
    for (const auto& [mode, c] : {std::pair{"oracle", &chain_o}, std::pair{"rendered", &chain_r}}) {
      const std::pair<const char*, double> values[] = {
          {"target_chain_mm", c->target_m * units::kMmPerM},        {"target_chain_deg", c->target_rad * units::kDegPerRad},
          {"optical_vs_camera1_mm", c->optical_vs_m[0] * units::kMmPerM}, {"optical_vs_camera1_deg", c->optical_vs_rad[0] * units::kDegPerRad},
          {"optical_vs_camera2_mm", c->optical_vs_m[1] * units::kMmPerM}, {"optical_vs_camera2_deg", c->optical_vs_rad[1] * units::kDegPerRad},
          {"optical_vs_truth_mm", c->optical_truth_m * units::kMmPerM},   {"optical_vs_truth_deg", c->optical_truth_rad * units::kDegPerRad}};
      for (const auto& [key, v] : values) {
        row[fmt::format("{}_{}", mode, key)] = v;
        sums[fmt::format("{}_{}", mode, key)] += v / count;
      }
    }
    datasets.push_back(row);
    std::string skipped;
    for (const auto& [reason, n] : r.vision.skipped) skipped += fmt::format("{} {}; ", reason, n);
    detection_rows += fmt::format("| {} | {} | {} | {} | {} / {} | {} / {} | {} |\n", index, r.vision.images,
                                  r.vision.detected, skipped.empty() ? "none" : skipped, fixed(e_m.mean * units::kMmPerM, 3),
                                  fixed(e_m.max * units::kMmPerM, 3), fixed(e_rad.mean * units::kDegPerRad, 4), fixed(e_rad.max * units::kDegPerRad, 4),
                                  fixed(rms.median, 3));
    const auto cell = [&](const char* stem, bool mm) {
      const double a = mm ? value_m(o, stem) * units::kMmPerM : value_rad(o, stem) * units::kDegPerRad;
      const double b = mm ? value_m(r.table, stem) * units::kMmPerM : value_rad(r.table, stem) * units::kDegPerRad;
      return fmt::format("{} / {}", fixed(a, mm ? 2 : 3), fixed(b, mm ? 2 : 3));
    };
    table_rows_mm += fmt::format("| {} | {} / {} | {} | {} | {} | {} | {} | {} | {} |\n", index, o.samples, r.table.samples,
                                 cell("handeye_single", true), cell("handeye_combined", true),
                                 cell("camera1_single", true), cell("camera1_combined", true), cell("camera1_joint", true),
                                 cell("camera2_single", true), cell("camera2_combined", true));
    table_rows_deg += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", index, cell("handeye_single", false),
                                  cell("handeye_combined", false), cell("camera1_single", false),
                                  cell("camera1_combined", false), cell("camera1_joint", false),
                                  cell("camera2_single", false), cell("camera2_combined", false));
    chain_rows += fmt::format("| {} | {} | {} / {} | {} / {} | {} / {} | {} / {} |\n", index, calibrated_on,
                              fixed(chain_o.target_m * units::kMmPerM), fixed(chain_r.target_m * units::kMmPerM),
                              fixed(chain_o.optical_vs_m[0] * units::kMmPerM), fixed(chain_r.optical_vs_m[0] * units::kMmPerM),
                              fixed(chain_o.optical_vs_m[1] * units::kMmPerM), fixed(chain_r.optical_vs_m[1] * units::kMmPerM),
                              fixed(chain_o.optical_truth_m * units::kMmPerM), fixed(chain_r.optical_truth_m * units::kMmPerM));
  }

  nlohmann::json paper_json;
  const std::pair<const char*, double paper::HandEyeRow::*> paper_columns[] = {
      {"handeye_single", &paper::HandEyeRow::tf_single}, {"handeye_combined", &paper::HandEyeRow::tf_op},
      {"camera1_single", &paper::HandEyeRow::c1_single}, {"camera1_combined", &paper::HandEyeRow::c1_op},
      {"camera2_single", &paper::HandEyeRow::c2_single}, {"camera2_combined", &paper::HandEyeRow::c2_op}};
  for (const auto& [stem, column] : paper_columns) {
    double mm = 0, deg = 0;
    for (int i = 0; i < 5; ++i) {
      mm += paper::kSimHandEyeMm[i].*column / 5.0;
      deg += paper::kSimHandEyeDeg[i].*column / 5.0;
    }
    for (const char* mode : {"oracle", "rendered"}) {
      paper_json[fmt::format("{}_{}_mm", mode, stem)] = mm;
      paper_json[fmt::format("{}_{}_deg", mode, stem)] = deg;
    }
  }
  result.json["datasets"] = datasets;
  result.json["paper"] = paper_json;
  result.json["mean"] = sums;

  const auto mean = [&](const std::string& key) { return sums[key]; };
  const auto pair_cell = [&](const std::string& stem, bool mm) {
    const std::string unit = mm ? "mm" : "deg";
    return fmt::format("**{} / {}**", fixed(mean("oracle_" + stem + "_" + unit), mm ? 2 : 3),
                       fixed(mean("rendered_" + stem + "_" + unit), mm ? 2 : 3));
  };
  std::vector<double> all_m, all_rad;
  for (const RenderedDataset& r : rendered) {
    all_m.insert(all_m.end(), r.vision.error_m.begin(), r.vision.error_m.end());
    all_rad.insert(all_rad.end(), r.vision.error_rad.begin(), r.vision.error_rad.end());
  }
  const Statistics all_e_m = compute_statistics(all_m), all_e_rad = compute_statistics(all_rad);
  result.json["scenario"] = scenario_json(scenario);
  result.json["render"] = {{"supersampling", render::make_render_scene(scenario).options.supersampling},
                           {"sensor_noise_sigma", render::make_render_scene(scenario).options.sensor.noise_sigma}};
  result.json["calibration"] = {{"set_count", configured.set_count}, {"set_size", configured.set_size}};
  result.json["detection_mean"] = {{"translation_mean_mm", all_e_m.mean * units::kMmPerM},
                                   {"translation_max_mm", all_e_m.max * units::kMmPerM},
                                   {"rotation_mean_deg", all_e_rad.mean * units::kDegPerRad},
                                   {"rotation_max_deg", all_e_rad.max * units::kDegPerRad}};
  std::string md;
  md += fmt::format(
      "Scenario `{}` beside `{}` (E2's oracle mode): the same {} datasets of {} s (seed {}, the same motion and "
      "tracker noise, the simulator's streams being per source), but T_C_B measured in images: rendered in air "
      "under room light at {} x {} px through the paper's fisheye (render/, per-pixel exact fisheye rays, {} x {} "
      "samples per pixel on the markers, sensor noise {} of full scale), the target found by the production "
      "pipeline (core/vision: ArUco, corners on the marker edges, the joint board pose of all markers by "
      "Gauss-Newton on the reprojection error). Calibration as in E2 (`{}`, {} x {}, combination, joint "
      "refinement; the rendered scenario weights the vision term by the measured detection error, see its "
      "`calibration:` section). Speeds are in the benchmarks (bench/render_bench.cpp, bench/vision_bench.cpp), "
      "not here: a report is a function of scenario, seed and code.\n\n",
      scenario.name, oracle_scenario.name, count, fmt::join(scenario.durations_s, "/"), scenario.seed,
      scenario.camera.width_px, scenario.camera.height_px, render::make_render_scene(scenario).options.supersampling,
      render::make_render_scene(scenario).options.supersampling,
      render::make_render_scene(scenario).options.sensor.noise_sigma, configured.solver, configured.set_count,
      configured.set_size);
  md += "Detection (T_C_B error against the truth, mean / max; corner error = RMS distance of the detected "
        "corners from the projection of the true ones):\n\n| dataset | images | with pose | without pose (reason) | "
        "T_C_B error [mm] | T_C_B error [deg] | corner error median [px] |\n|---|---|---|---|---|---|---|\n" +
        detection_rows + "\n";
  md += "E2 in both modes, oracle / rendered (mm):\n\n| dataset | samples | TF single | TF combined | C1 single | "
        "C1 combined | C1 joint | C2 single | C2 combined |\n|---|---|---|---|---|---|---|---|---|\n" +
        table_rows_mm;
  md += fmt::format("| **mean** | | {} | {} | {} | {} | {} | {} | {} |\n\n", pair_cell("handeye_single", true),
                    pair_cell("handeye_combined", true), pair_cell("camera1_single", true),
                    pair_cell("camera1_combined", true), pair_cell("camera1_joint", true),
                    pair_cell("camera2_single", true), pair_cell("camera2_combined", true));
  md += "Oracle / rendered (deg):\n\n| dataset | TF single | TF combined | C1 single | C1 combined | C1 joint | "
        "C2 single | C2 combined |\n|---|---|---|---|---|---|---|---|\n" +
        table_rows_deg;
  md += fmt::format("| **mean** | {} | {} | {} | {} | {} | {} | {} |\n\n", pair_cell("handeye_single", false),
                    pair_cell("handeye_combined", false), pair_cell("camera1_single", false),
                    pair_cell("camera1_combined", false), pair_cell("camera1_joint", false),
                    pair_cell("camera2_single", false), pair_cell("camera2_combined", false));
  md += fmt::format(
      "The paper (simulated, oracle-like noise on T_C_B): eps_TF {} -> {} mm, eps_C1 {} -> {} mm, eps_C2 {} -> {} mm "
      "(single -> optimised, mean of its five datasets).\n\n",
      fixed(paper_json["oracle_handeye_single_mm"].get<double>()),
      fixed(paper_json["oracle_handeye_combined_mm"].get<double>()),
      fixed(paper_json["oracle_camera1_single_mm"].get<double>()),
      fixed(paper_json["oracle_camera1_combined_mm"].get<double>()),
      fixed(paper_json["oracle_camera2_single_mm"].get<double>()),
      fixed(paper_json["oracle_camera2_combined_mm"].get<double>()));
  md += "E5's chain in both modes, oracle / rendered, mean translation error (mm): T_W_B from all chain poses "
        "with the next dataset's combined calibration, the optical camera pose T_W_B T_C_B^-1 against the "
        "tracked ones, and against the truth:\n\n| dataset | calibrated on | T_W_B vs truth | optical vs camera 1 | "
        "optical vs camera 2 | optical vs truth |\n|---|---|---|---|---|---|\n" +
        chain_rows;
  md += fmt::format("| **mean** | | **{} / {}** | **{} / {}** | **{} / {}** | **{} / {}** |\n\n",
                    fixed(mean("oracle_target_chain_mm")), fixed(mean("rendered_target_chain_mm")),
                    fixed(mean("oracle_optical_vs_camera1_mm")), fixed(mean("rendered_optical_vs_camera1_mm")),
                    fixed(mean("oracle_optical_vs_camera2_mm")), fixed(mean("rendered_optical_vs_camera2_mm")),
                    fixed(mean("oracle_optical_vs_truth_mm")), fixed(mean("rendered_optical_vs_truth_mm")));
  double tf_difference_mm = 0.0;
  for (const auto& row : datasets) {
    for (const char* stem : {"handeye_single", "handeye_combined"}) {
      tf_difference_mm = std::max(tf_difference_mm, std::abs(row[fmt::format("oracle_{}_mm", stem)].get<double>() -
                                                             row[fmt::format("rendered_{}_mm", stem)].get<double>()));
    }
  }
  const double c_single_o = 0.5 * (mean("oracle_camera1_single_mm") + mean("oracle_camera2_single_mm"));
  const double c_single_r = 0.5 * (mean("rendered_camera1_single_mm") + mean("rendered_camera2_single_mm"));
  // The oracle's T_C_B noise (paper_handeye.yaml's vision section) as a mean norm: E|x| of an
  // isotropic 3-D Gaussian is 2 sqrt(2/pi) sigma.
  io::YamlMap oracle_vision_map(oracle_scenario.vision.params, oracle_scenario.vision.file, oracle_scenario.vision.prefix);
  const sim::GaussianPoseNoise oracle_vision = sim::read_gaussian_pose_noise(oracle_vision_map);
  const double maxwell_mean = 2.0 * std::sqrt(2.0 / M_PI);
  const double oracle_norm_mm = maxwell_mean * oracle_vision.translation_sigma_m * units::kMmPerM;
  const double oracle_norm_deg = maxwell_mean * oracle_vision.rotation_sigma_rad * units::kDegPerRad;
  Cited cite(result.json["cited"]);
  result.json["oracle_vision_noise_mm"] = oracle_vision.translation_sigma_m * units::kMmPerM;
  result.json["oracle_vision_noise_deg"] = oracle_vision.rotation_sigma_rad * units::kDegPerRad;
  const double factor_oracle =
      mean("oracle_camera1_combined_mm") > 0 ? mean("oracle_camera1_single_mm") / mean("oracle_camera1_combined_mm") : 0.0;
  const double factor_rendered = mean("rendered_camera1_combined_mm") > 0
                                     ? mean("rendered_camera1_single_mm") / mean("rendered_camera1_combined_mm")
                                     : 0.0;
  cite("combination_factor_oracle_c1", factor_oracle, 1);
  cite("combination_factor_rendered_c1", factor_rendered, 1);
  md += fmt::format(
      "**Why the modes differ.** The detected T_C_B is off by {} mm / {} deg on average (max {} mm / {} deg), "
      "{} times {} the oracle's {:g} mm / {:g} deg per axis (mean norms {} mm / {} deg): the markers' corners, "
      "found to hundredths of a pixel on their edges (the median corner error column), fix the pose {} the "
      "paper's assumed marker noise. A single calibration goes from {} mm (oracle) to {} mm (rendered) on eps_C, "
      "and the combination gains {:.1f}x (oracle) and {:.1f}x (rendered) on eps_C1. eps_TF differs between the "
      "modes by at most {} mm on any dataset: X_1k and X_2k come from the same images, so the T_C_B error cancels "
      "in T_C1_C2 = X_1k^-1 T_H1_H2 X_2k (E2's reading of the column) and eps_TF measures the tracker, whose noise "
      "both modes share. The detected error is not Gaussian and not independent between images: it depends on the "
      "view (distance and obliquity, see V1), which the smooth calibration motion changes slowly, so neighbouring "
      "images share part of it; the oracle's noise is white. In E5's chain the optical pose inherits the T_C_B "
      "error, its rotation times the range: optical vs truth goes from {} mm (oracle) to {} mm (rendered), optical "
      "vs camera 1 from {} mm to {} mm, the rest being the tracked side (controller noise through the lever).\n\n",
      fixed(all_e_m.mean * units::kMmPerM, 3), fixed(all_e_rad.mean * units::kDegPerRad, 4),
      fixed(all_e_m.max * units::kMmPerM, 3), fixed(all_e_rad.max * units::kDegPerRad, 3),
      cite("oracle_over_detected_translation", all_e_m.mean > 0 ? oracle_norm_mm / (all_e_m.mean * units::kMmPerM) : 0.0, 0),
      all_e_m.mean * units::kMmPerM < oracle_norm_mm ? "below" : "above",
      oracle_vision.translation_sigma_m * units::kMmPerM, oracle_vision.rotation_sigma_rad * units::kDegPerRad,
      cite("oracle_norm_mm", oracle_norm_mm, 1), cite("oracle_norm_deg", oracle_norm_deg, 2),
      all_e_m.mean * units::kMmPerM < oracle_norm_mm ? "better than" : "worse than", fixed(c_single_o),
      fixed(c_single_r), factor_oracle, factor_rendered, cite("tf_mode_difference_mm", tf_difference_mm, 3),
      fixed(mean("oracle_optical_vs_truth_mm")), fixed(mean("rendered_optical_vs_truth_mm")),
      fixed(mean("oracle_optical_vs_camera1_mm")), fixed(mean("rendered_optical_vs_camera1_mm")));
  result.json["cited"]["camera_single_oracle_mm"] = c_single_o;
  result.json["cited"]["camera_single_rendered_mm"] = c_single_r;
  md += fmt::format("Commit {}.\n", git_commit());
  result.markdown = md;
  return result;
}

}  // namespace

CAMSTICK_REGISTER_EXPERIMENT("E2R", "Hand-eye calibration with T_C_B from rendered and detected images, beside oracle mode",
                             run_vision_handeye_rendered);

}  // namespace camstick::experiments
