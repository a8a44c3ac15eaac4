// E2R's report step: detection, E2's table and E5's chain in the oracle and the rendered
// mode side by side, and why the modes differ.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/io/counts_text.h"
#include "core/units.h"
#include "core/version.h"
#include "experiments/paper_values.h"
#include "experiments/vision_handeye_rendered.h"

namespace camstick::experiments {
namespace {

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

const char* kStems[] = {"handeye_single", "handeye_combined", "handeye_joint",    "camera1_single", "camera1_combined",
                        "camera1_joint",  "camera2_single",   "camera2_combined", "camera2_joint"};

/// The tables of both modes per dataset, their sums and the paper's means.
struct RenderedTables {
  nlohmann::json datasets, paper_json;
  std::string detection_rows, table_rows_mm, table_rows_deg, chain_rows;
  std::map<std::string, double> sums;
};

RenderedTables tables_of(const RenderedHandEyeResult& res) {
  const ScenarioFacts& scenario = res.scenario;
  const int count = scenario.dataset_count;
  nlohmann::json datasets = nlohmann::json::array();
  std::string detection_rows, table_rows_mm, table_rows_deg, chain_rows;
  std::map<std::string, double> sums;
  for (const RenderedHandEyeRow& r : res.datasets) {
    const int index = r.id;
    const HandEyeTable& o = r.oracle;
    const int calibrated_on = r.calibrated_on;
    const ChainErrors& chain_r = r.chain_rendered;
    const ChainErrors& chain_o = r.chain_oracle;

    nlohmann::json row;
    row["id"] = index;
    row["images"] = r.images;
    row["detected"] = r.detected;
    row["skipped"] = r.skipped;
    row["target_in_camera_error_mean_mm"] = r.target_in_camera_error_mean_mm;
    row["target_in_camera_error_max_mm"] = r.target_in_camera_error_max_mm;
    row["target_in_camera_error_mean_deg"] = r.target_in_camera_error_mean_deg;
    row["target_in_camera_error_max_deg"] = r.target_in_camera_error_max_deg;
    row["corner_error_rms_median_px"] = r.corner_error_rms_median_px;
    row["rendered_samples"] = r.rendered.samples;
    row["oracle_samples"] = o.samples;
    std::string cells_mm, cells_deg;
    for (const char* stem : kStems) {
      for (const auto& [mode, table] : {std::pair{"oracle", &o}, std::pair{"rendered", &r.rendered}}) {
        const double mm = value_m(*table, stem) * units::kMmPerM, deg = value_rad(*table, stem) * units::kDegPerRad;
        row[fmt::format("{}_{}_mm", mode, stem)] = mm;
        row[fmt::format("{}_{}_deg", mode, stem)] = deg;
        sums[fmt::format("{}_{}_mm", mode, stem)] += mm / count;
        sums[fmt::format("{}_{}_deg", mode, stem)] += deg / count;
      }
    }
    for (const auto& [mode, c] : {std::pair{"oracle", &chain_o}, std::pair{"rendered", &chain_r}}) {
      const std::pair<const char*, double> values[] = {
          {"target_chain_mm", c->target_m * units::kMmPerM},
          {"target_chain_deg", c->target_rad * units::kDegPerRad},
          {"optical_vs_camera1_mm", c->optical_vs_m[0] * units::kMmPerM},
          {"optical_vs_camera1_deg", c->optical_vs_rad[0] * units::kDegPerRad},
          {"optical_vs_camera2_mm", c->optical_vs_m[1] * units::kMmPerM},
          {"optical_vs_camera2_deg", c->optical_vs_rad[1] * units::kDegPerRad},
          {"optical_vs_truth_mm", c->optical_truth_m * units::kMmPerM},
          {"optical_vs_truth_deg", c->optical_truth_rad * units::kDegPerRad}};
      for (const auto& [key, v] : values) {
        row[fmt::format("{}_{}", mode, key)] = v;
        sums[fmt::format("{}_{}", mode, key)] += v / count;
      }
    }
    datasets.push_back(row);
    detection_rows +=
        fmt::format("| {} | {} | {} | {} | {} / {} | {} / {} | {} |\n", index, r.images, r.detected,
                    io::counts_text(r.skipped), fixed(r.target_in_camera_error_mean_mm, 3),
                    fixed(r.target_in_camera_error_max_mm, 3), fixed(r.target_in_camera_error_mean_deg, 4),
                    fixed(r.target_in_camera_error_max_deg, 4), fixed(r.corner_error_rms_median_px, 3));
    const auto cell = [&](const char* stem, bool mm) {
      const double a = mm ? value_m(o, stem) * units::kMmPerM : value_rad(o, stem) * units::kDegPerRad;
      const double b =
          mm ? value_m(r.rendered, stem) * units::kMmPerM : value_rad(r.rendered, stem) * units::kDegPerRad;
      return fmt::format("{} / {}", fixed(a, mm ? 2 : 3), fixed(b, mm ? 2 : 3));
    };
    table_rows_mm +=
        fmt::format("| {} | {} / {} | {} | {} | {} | {} | {} | {} | {} |\n", index, o.samples, r.rendered.samples,
                    cell("handeye_single", true), cell("handeye_combined", true), cell("camera1_single", true),
                    cell("camera1_combined", true), cell("camera1_joint", true), cell("camera2_single", true),
                    cell("camera2_combined", true));
    table_rows_deg +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", index, cell("handeye_single", false),
                    cell("handeye_combined", false), cell("camera1_single", false), cell("camera1_combined", false),
                    cell("camera1_joint", false), cell("camera2_single", false), cell("camera2_combined", false));
    chain_rows +=
        fmt::format("| {} | {} | {} / {} | {} / {} | {} / {} | {} / {} |\n", index, calibrated_on,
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
  return {std::move(datasets),      std::move(paper_json),     std::move(detection_rows),
          std::move(table_rows_mm), std::move(table_rows_deg), std::move(chain_rows),
          std::move(sums)};
}

/// The section's prose and tables from the tables; the numbers it cites into `json`.
std::string rendered_markdown(const RenderedHandEyeResult& res, const RenderedTables& t, nlohmann::json& json) {
  const ScenarioFacts& scenario = res.scenario;
  const int count = scenario.dataset_count;
  const std::string &detection_rows = t.detection_rows, &table_rows_mm = t.table_rows_mm,
                    &table_rows_deg = t.table_rows_deg, &chain_rows = t.chain_rows;
  const nlohmann::json &datasets = t.datasets, &paper_json = t.paper_json;
  std::map<std::string, double> sums = t.sums;  // mean() of a key the run has not is 0, as before
  const auto mean = [&](const std::string& key) { return sums[key]; };
  const auto pair_cell = [&](const std::string& stem, bool mm) {
    const std::string unit = mm ? "mm" : "deg";
    return fmt::format("**{} / {}**", fixed(mean("oracle_" + stem + "_" + unit), mm ? 2 : 3),
                       fixed(mean("rendered_" + stem + "_" + unit), mm ? 2 : 3));
  };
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
      scenario.name, res.oracle_name, count, fmt::join(scenario.durations_s, "/"), scenario.seed,
      scenario.image_width_px, scenario.image_height_px, res.supersampling, res.supersampling, res.sensor_noise_sigma,
      res.procedure.solver, res.procedure.set_count, res.procedure.set_size);
  md +=
      "Detection (T_C_B error against the truth, mean / max; corner error = RMS distance of the detected "
      "corners from the projection of the true ones):\n\n| dataset | images | with pose | without pose (reason) | "
      "T_C_B error [mm] | T_C_B error [deg] | corner error median [px] |\n|---|---|---|---|---|---|---|\n" +
      detection_rows + "\n";
  md +=
      "E2 in both modes, oracle / rendered (mm):\n\n| dataset | samples | TF single | TF combined | C1 single | "
      "C1 combined | C1 joint | C2 single | C2 combined |\n|---|---|---|---|---|---|---|---|---|\n" +
      table_rows_mm;
  md += fmt::format("| **mean** | | {} | {} | {} | {} | {} | {} | {} |\n\n", pair_cell("handeye_single", true),
                    pair_cell("handeye_combined", true), pair_cell("camera1_single", true),
                    pair_cell("camera1_combined", true), pair_cell("camera1_joint", true),
                    pair_cell("camera2_single", true), pair_cell("camera2_combined", true));
  md +=
      "Oracle / rendered (deg):\n\n| dataset | TF single | TF combined | C1 single | C1 combined | C1 joint | "
      "C2 single | C2 combined |\n|---|---|---|---|---|---|---|---|\n" +
      table_rows_deg;
  md += fmt::format("| **mean** | {} | {} | {} | {} | {} | {} | {} |\n\n", pair_cell("handeye_single", false),
                    pair_cell("handeye_combined", false), pair_cell("camera1_single", false),
                    pair_cell("camera1_combined", false), pair_cell("camera1_joint", false),
                    pair_cell("camera2_single", false), pair_cell("camera2_combined", false));
  md += fmt::format(
      "The paper (simulated, oracle-like noise on T_C_B): eps_TF {} -> {} mm, eps_C1 {} -> {} mm, eps_C2 {} -> {} mm "
      "(single -> optimised, mean of its five datasets).\n\n",
      fixed(paper_json.at("oracle_handeye_single_mm").get<double>()),
      fixed(paper_json.at("oracle_handeye_combined_mm").get<double>()),
      fixed(paper_json.at("oracle_camera1_single_mm").get<double>()),
      fixed(paper_json.at("oracle_camera1_combined_mm").get<double>()),
      fixed(paper_json.at("oracle_camera2_single_mm").get<double>()),
      fixed(paper_json.at("oracle_camera2_combined_mm").get<double>()));
  md +=
      "E5's chain in both modes, oracle / rendered, mean translation error (mm): T_W_B from all chain poses "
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
      tf_difference_mm =
          std::max(tf_difference_mm, std::abs(row.at(fmt::format("oracle_{}_mm", stem)).get<double>() -
                                              row.at(fmt::format("rendered_{}_mm", stem)).get<double>()));
    }
  }
  const double c_single_o = 0.5 * (mean("oracle_camera1_single_mm") + mean("oracle_camera2_single_mm"));
  const double c_single_r = 0.5 * (mean("rendered_camera1_single_mm") + mean("rendered_camera2_single_mm"));
  // The oracle's T_C_B noise (paper_handeye.yaml's vision section) as a mean norm: E|x| of an
  // isotropic 3-D Gaussian is 2 sqrt(2/pi) sigma.
  const double maxwell_mean = 2.0 * std::sqrt(2.0 / M_PI);
  const double oracle_norm_mm = maxwell_mean * res.oracle_vision_sigma_m * units::kMmPerM;
  const double oracle_norm_deg = maxwell_mean * res.oracle_vision_sigma_rad * units::kDegPerRad;
  Cited cite(json["cited"]);
  json["oracle_vision_noise_mm"] = res.oracle_vision_sigma_m * units::kMmPerM;
  json["oracle_vision_noise_deg"] = res.oracle_vision_sigma_rad * units::kDegPerRad;
  const double factor_oracle = mean("oracle_camera1_combined_mm") > 0
                                   ? mean("oracle_camera1_single_mm") / mean("oracle_camera1_combined_mm")
                                   : 0.0;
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
      fixed(res.detection_translation_mean_mm, 3), fixed(res.detection_rotation_mean_deg, 4),
      fixed(res.detection_translation_max_mm, 3), fixed(res.detection_rotation_max_deg, 3),
      cite("oracle_over_detected_translation",
           res.detection_translation_mean_mm > 0 ? oracle_norm_mm / res.detection_translation_mean_mm : 0.0, 0),
      res.detection_translation_mean_mm < oracle_norm_mm ? "below" : "above",
      res.oracle_vision_sigma_m * units::kMmPerM, res.oracle_vision_sigma_rad * units::kDegPerRad,
      cite("oracle_norm_mm", oracle_norm_mm, 1), cite("oracle_norm_deg", oracle_norm_deg, 2),
      res.detection_translation_mean_mm < oracle_norm_mm ? "better than" : "worse than", fixed(c_single_o),
      fixed(c_single_r), factor_oracle, factor_rendered, cite("tf_mode_difference_mm", tf_difference_mm, 3),
      fixed(mean("oracle_optical_vs_truth_mm")), fixed(mean("rendered_optical_vs_truth_mm")),
      fixed(mean("oracle_optical_vs_camera1_mm")), fixed(mean("rendered_optical_vs_camera1_mm")));
  json["cited"]["camera_single_oracle_mm"] = c_single_o;
  json["cited"]["camera_single_rendered_mm"] = c_single_r;
  md += fmt::format("Commit `{}`.\n", git_commit());
  return md;
}

}  // namespace

ExperimentResult report_vision_handeye_rendered(const RenderedHandEyeResult& res) {
  const ScenarioFacts& scenario = res.scenario;
  ExperimentResult result;
  result.scenarios = {res.oracle_file, scenario.file};
  const RenderedTables tables = tables_of(res);
  result.json["datasets"] = tables.datasets;
  result.json["paper"] = tables.paper_json;
  result.json["mean"] = tables.sums;
  result.json["scenario"] = scenario_json(scenario);
  result.json["render"] = {{"supersampling", res.supersampling}, {"sensor_noise_sigma", res.sensor_noise_sigma}};
  result.json["calibration"] = {{"set_count", res.procedure.set_count}, {"set_size", res.procedure.set_size}};
  result.json["detection_mean"] = {{"translation_mean_mm", res.detection_translation_mean_mm},
                                   {"translation_max_mm", res.detection_translation_max_mm},
                                   {"rotation_mean_deg", res.detection_rotation_mean_deg},
                                   {"rotation_max_deg", res.detection_rotation_max_deg}};
  result.markdown = rendered_markdown(res, tables, result.json);
  return result;
}

}  // namespace camstick::experiments
