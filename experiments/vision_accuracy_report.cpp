// V1's report step: the tables of the vision pipeline's error over distance, viewing
// angle and turbidity, the example images, and the trends read from the tables.
#include <fmt/format.h>

#include "core/io/counts_text.h"
#include "core/version.h"
#include "experiments/json_rows.h"
#include "experiments/paper_values.h"
#include "experiments/vision_accuracy.h"

namespace camstick::experiments {

// The fields every cell has (a cell of each part adds its own).
CAMSTICK_JSON_ROW(VisionCell, id, part, water, distance_m, exposure, views, detected, skipped, translation_mean_mm,
                  translation_max_mm, rotation_mean_deg, rotation_max_deg, corner_rms_mean_px)
namespace {

/// A cell's row: its fields, what follows from them, and the fields of its part.
nlohmann::json cell_json(const VisionCell& c) {
  nlohmann::json row = c;
  row["detection_rate"] = c.views > 0 ? static_cast<double>(c.detected) / c.views : 0.0;
  row["with_pose_percent"] = c.views > 0 ? 100.0 * static_cast<double>(c.detected) / c.views : 0.0;
  row["rejected"] = c.views - c.detected;
  if (c.part == "distance_angle") {
    row["view_angle_deg"] = c.view_angle_deg;
  } else {
    row["scattering_scale"] = c.scattering_scale;
    row["scattering_green_per_m"] = c.scattering_green_per_m;
    row["attenuation_green_per_m"] = c.attenuation_green_per_m;
  }
  return row;
}

/// "none" or "reason n; ..." for the views without a pose.
std::string rejections(const VisionCell& c) { return io::counts_text(c.skipped); }

std::string cell_cells(const VisionCell& c) {
  if (c.views == 0) return "| 0 | - | - | - | - | - |";
  if (c.detected == 0) return fmt::format("| {} | 0 % | {} | - | - | - |", c.views, rejections(c));
  return fmt::format("| {} | {:.0f} % | {} | {} / {} | {} / {} | {} |", c.views, 100.0 * c.detected / c.views,
                     rejections(c), fixed(c.translation_mean_mm, 3), fixed(c.translation_max_mm, 3),
                     fixed(c.rotation_mean_deg, 4), fixed(c.rotation_max_deg, 4), fixed(c.corner_rms_mean_px, 3));
}

/// "grows" when the values increase at every step, "falls" when they decrease at every
/// step, "does not grow monotonically" otherwise; the steps as "a -> b -> c".
std::string trend(const std::vector<double>& values, int decimals) {
  bool up = values.size() > 1, down = values.size() > 1;
  std::string steps;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) {
      up = up && values[i] > values[i - 1];
      down = down && values[i] < values[i - 1];
    }
    steps += (i ? " -> " : "") + fixed(values[i], decimals);
  }
  return fmt::format("{} ({})", up ? "grows" : down ? "falls" : "does not grow monotonically", steps);
}

/// The trend sentences of V1, computed from its rows: along distance at each angle, along
/// the angle at each distance, along the scattering at each distance; and where the
/// views without a pose are.
std::string reading_the_tables(const nlohmann::json& rows, nlohmann::json& cited) {
  std::map<double, std::map<double, const nlohmann::json*>> by_angle, by_distance, by_scale;
  for (const auto& row : rows) {
    if (row["detected"].get<long>() == 0) continue;
    if (row["part"] == "distance_angle") {
      by_angle[row["view_angle_deg"].get<double>()][row["distance_m"].get<double>()] = &row;
      by_distance[row["distance_m"].get<double>()][row["view_angle_deg"].get<double>()] = &row;
    } else {
      by_scale[row["distance_m"].get<double>()][row["scattering_scale"].get<double>()] = &row;
    }
  }
  const auto series = [](const std::map<double, const nlohmann::json*>& cells, const char* key) {
    std::vector<double> v;
    for (const auto& [x, row] : cells) v.push_back((*row)[key].get<double>());
    return v;
  };
  const auto axis = [](const std::map<double, const nlohmann::json*>& cells, const char* unit) {
    std::vector<std::string> v;
    for (const auto& [x, row] : cells) v.push_back(fmt::format("{:g}{}", x, unit));
    return fmt::format("{}", fmt::join(v, ", "));
  };
  std::string md = "**Reading the tables** (computed from them; mean errors over the views with a pose).";
  md += " In clear water, over distance:";
  for (const auto& [angle, cells] : by_angle) {
    if (cells.size() < 2) continue;
    md += fmt::format(" at {:g} deg ({}) the translation error {} and the rotation error {};", angle, axis(cells, " m"),
                      trend(series(cells, "translation_mean_mm"), 3), trend(series(cells, "rotation_mean_deg"), 4));
  }
  md += " over the viewing angle:";
  for (const auto& [distance, cells] : by_distance) {
    if (cells.size() < 2) continue;
    md += fmt::format(" at {:g} m ({}) the translation error {} and the rotation error {};", distance,
                      axis(cells, " deg"), trend(series(cells, "translation_mean_mm"), 3),
                      trend(series(cells, "rotation_mean_deg"), 4));
  }
  md += " with turbidity:";
  for (const auto& [distance, cells] : by_scale) {
    if (cells.size() < 2) continue;
    md += fmt::format(" at {:g} m (b scale {}) the translation error {};", distance, axis(cells, ""),
                      trend(series(cells, "translation_mean_mm"), 3));
  }
  if (md.back() == ';') md.back() = '.';
  // Where detection or the pose gates fail: the first scattering scale with views without a
  // pose, per distance, and the clear-water cells that lost views.
  long rejected_clear = 0, rejected_turbid = 0;
  std::map<double, double> first_loss;
  for (const auto& row : rows) {
    const long rejected = row["rejected"].get<long>();
    if (row["part"] == "distance_angle") {
      rejected_clear += rejected;
    } else {
      rejected_turbid += rejected;
      const double d = row["distance_m"].get<double>();
      if (rejected > 0 && !first_loss.count(d)) first_loss[d] = row["scattering_scale"].get<double>();
    }
  }
  cited["views_without_pose_clear"] = rejected_clear;
  cited["views_without_pose_turbid"] = rejected_turbid;
  md += fmt::format(
      " Views without a pose (each counted by its reason in the tables): {} in clear water, {} in the "
      "dyed water",
      rejected_clear, rejected_turbid);
  for (const auto& [d, scale] : first_loss) md += fmt::format("; at {:g} m the first from b scale {:g} on", d, scale);
  md += ".";
  // The worst accepted pose: what the pose gates let through.
  const nlohmann::json* worst = nullptr;
  for (const auto& row : rows) {
    if (row["detected"].get<long>() > 0 &&
        (!worst || row["translation_max_mm"].get<double>() > (*worst)["translation_max_mm"].get<double>())) {
      worst = &row;
    }
  }
  if (worst) {
    md += fmt::format(
        " The largest error of an accepted pose is {} mm / {} deg ({} water, {:g} m{}).",
        fixed((*worst)["translation_max_mm"].get<double>(), 3), fixed((*worst)["rotation_max_deg"].get<double>(), 4),
        (*worst)["water"].get<std::string>(), (*worst)["distance_m"].get<double>(),
        worst->contains("view_angle_deg") ? fmt::format(", {:g} deg", (*worst)["view_angle_deg"].get<double>())
                                          : fmt::format(", b scale {:g}", (*worst)["scattering_scale"].get<double>()));
  }
  return md + "\n\n";
}

}  // namespace

ExperimentResult report_vision_accuracy(const VisionAccuracyResult& r) {
  const ScenarioFacts& clear = r.clear;
  ExperimentResult result;
  result.scenarios = r.scenario_files;
  result.figures = r.figures;
  nlohmann::json rows = nlohmann::json::array();
  std::string table_a, table_b;
  for (const VisionCell& c : r.cells) {
    rows.push_back(cell_json(c));
    if (c.part == "distance_angle") {
      table_a += fmt::format("| {:g} | {:g} {}\n", c.distance_m, c.view_angle_deg, cell_cells(c));
    } else {
      table_b += fmt::format("| {:g} | {} / {} | {} | {:g} {}\n", c.scattering_scale, fixed(c.scattering_green_per_m),
                             fixed(c.attenuation_green_per_m), fixed(c.exposure), c.distance_m, cell_cells(c));
    }
  }
  result.json["datasets"] = rows;
  result.json["paper"] = nlohmann::json::object();  // the paper has no such table
  result.json["scenario"] = scenario_json(clear);
  result.json["method"] = {{"probe_distance_m", r.probe_distance_m},
                           {"turbidity_view_angle_deg", r.turbidity_view_angle_deg},
                           {"exposure_top_fraction", r.exposure_top_fraction},
                           {"exposure_target_level", r.exposure_target_level},
                           {"example_width_px", r.example_width_px},
                           {"min_markers", r.min_markers},
                           {"clear_exposure", r.clear_exposure}};

  std::string images_md;
  if (!result.figures.empty()) {
    images_md = fmt::format(
                    "Example images ({:g} m on the corner's diagonal, exposed as in (b), without sensor "
                    "noise, sRGB for viewing, {} px wide): in air ",
                    r.probe_distance_m, r.example_width_px) +
                "(`" + result.figures.at(0) + "`), clear water (`" + result.figures.at(1) +
                "`), and the dyed, "
                "scattering water under the lamps above (`" +
                result.figures.at(2) +
                "`), the co-moving lights "
                "alone (`" +
                result.figures.at(3) + "`) and both (`" + result.figures.at(4) +
                "`), as in the "
                "paper's " +
                paper::ref(paper::Figure::kUnderwaterDataset) + ".\n\n";
  }

  std::string md;
  md += fmt::format(
      "Scenarios `{}` (clear water, lamps above) and `{}` (the paper's dyed and scattering water, lamps above "
      "and two co-moving lights). Images rendered at {} x {} px through the paper's fisheye from known camera "
      "poses aimed at the middle of the target's corner, with random roll; T_C_B measured by the production "
      "pipeline (ArUco, corners on the marker edges, joint board pose of all markers, min {} markers). "
      "Error = detected against true T_C_B (translation norm, rotation angle; mean / max over the views with "
      "a pose); corner error = RMS distance of the detected corners from the projection of the true ones. "
      "The paper has no such table; it states that the markers are hard to use in its turbid water, which "
      "is why it tracks from above the water.\n\n",
      clear.name, r.turbid_name, clear.image_width_px, clear.image_height_px, r.min_markers);
  md +=
      "(a) Over distance and viewing angle (angle between the view direction and the corner's diagonal; "
      "views outside the tank or behind a face are left out), clear water, exposure " +
      fixed(r.clear_exposure) +
      " (set as in (b)):\n\n| distance [m] | angle [deg] | "
      "views | with pose | without pose (reason) | translation [mm] | rotation [deg] | corner error [px] |\n"
      "|---|---|---|---|---|---|---|---|\n" +
      table_a + "\n";
  md +=
      "(b) Over turbidity: the dyed water's scattering coefficient b scaled (x1 = the `dyed_scattering` "
      "preset), absorption kept, so c = a + b; views " +
      fmt::format("{:g}", r.turbidity_view_angle_deg) +
      " deg off the diagonal; exposure set per water so that the brightest " +
      fmt::format("{:g} % of a probe view ({:g} m) sit at {:g} %", 100.0 * r.exposure_top_fraction, r.probe_distance_m,
                  100.0 * r.exposure_target_level) +
      " of full scale:\n\n| b scale | b / c green [1/m] | "
      "exposure | distance [m] | views | with pose | without pose (reason) | translation [mm] | rotation [deg] | "
      "corner error [px] |\n|---|---|---|---|---|---|---|---|---|---|\n" +
      table_b + "\n";
  md += images_md;
  md += reading_the_tables(rows, result.json["cited"]);
  md += fmt::format("Commit `{}`.\n", git_commit());
  result.markdown = md;
  return result;
}

}  // namespace camstick::experiments
