// U1's report step: the per-image errors of the filter and the smoother on the
// underwater datasets, and the trajectory figures.
#include <fmt/format.h>

#include "core/units.h"
#include "experiments/json_rows.h"
#include "experiments/paper_values.h"
#include "experiments/underwater_datasets.h"

namespace camstick::experiments {

CAMSTICK_JSON_ROW(UnderwaterRow, id, scenario, filter, smoother, images, duration_s, causal_mean_mm, causal_max_mm,
                  causal_mean_deg, smoother_mean_mm, smoother_max_mm, smoother_mean_deg, invalid_images)

ExperimentResult report_underwater(const UnderwaterResult& r) {
  const ScenarioFacts& square = r.square;
  ExperimentResult result;
  result.scenarios = r.scenario_files;
  result.figures = r.figures;
  nlohmann::json datasets = nlohmann::json::array();
  std::string rows;
  double causal_sum_mm = 0.0, smoothed_sum_mm = 0.0;
  for (const UnderwaterRow& d : r.datasets) {
    datasets.push_back(nlohmann::json(d));
    causal_sum_mm += d.causal_mean_mm;
    smoothed_sum_mm += d.smoother_mean_mm;
    rows += fmt::format("| {} | {} | {:.0f} | `{}` | {} / {} | {} | `{}` | {} / {} | {} | {} |\n", d.scenario, d.images,
                        d.duration_s, d.filter, fixed(d.causal_mean_mm), fixed(d.causal_max_mm),
                        fixed(d.causal_mean_deg, 3), d.smoother, fixed(d.smoother_mean_mm), fixed(d.smoother_max_mm),
                        fixed(d.smoother_mean_deg, 3), d.invalid_images);
  }
  result.json["datasets"] = datasets;
  result.json["paper"] = nlohmann::json::object();  // the paper gives images, not errors, for these
  result.json["scenario"] = scenario_json(square);
  Cited cite(result.json["cited"]);
  const bool tracker = square.tracker_noise_sigma_m && square.tracker_noise_sigma_rad;
  size_t worst = 0;
  for (size_t k = 1; k < r.datasets.size(); ++k) {
    if (r.datasets[k].causal_max_mm > r.datasets[worst].causal_max_mm) worst = k;
  }
  std::string md = fmt::format(
      "The paper's underwater datasets ({}): \"roughly {} images\" per illumination setting, along a "
      "lawn-mower pattern and a free 3D scan, each image with a synchronized ground-truth pose. The paper "
      "reports no accuracy for them (there is no reference under water); here the simulator's truth scores "
      "the pose per image that camstick delivers: the error-state filter at each image stamp (causal, as "
      "live; `imu-eskf` with the controllers' IMUs where the scenario has them, else `eskf`) and the RTS smoother "
      "over it (offline, the intended ground truth of a recording). Perfect hand-eye, the fusion parameters of "
      "paper_square.yaml, tracker noise {} per axis.\n\n",
      paper::ref(paper::Section::kUnderwaterDatasets), paper::kUnderwaterImagesPerSetting,
      tracker ? fmt::format("{:g} mm / {:g} deg", *square.tracker_noise_sigma_m * units::kMmPerM,
                            *square.tracker_noise_sigma_rad * units::kDegPerRad)
              : std::string("`" + square.tracker_noise_kind + "`"));
  md +=
      "| scenario | images | duration [s] | filter | mean / max [mm] | mean [deg] | smoother | mean / max [mm] | "
      "mean [deg] | invalid images |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n" +
      rows;
  md += fmt::format(
      "\nThe motions are our choices (the paper shows the lawn-mower trajectory in its {}a but "
      "gives no dimensions): see the scenario files. The causal filter's largest error is on `{}` "
      "({} mm). The smoother, using the future, divides the causal filter's mean error by {}.\n",
      paper::ref(paper::Figure::kUnderwaterExperiment), r.datasets.at(worst).scenario,
      fixed(r.datasets.at(worst).causal_max_mm),
      cite("causal_over_smoother", smoothed_sum_mm > 0 ? causal_sum_mm / smoothed_sum_mm : 0.0, 1));
  for (const std::string& png : result.figures) md += fmt::format("\n![{}]({})\n", png, png);
  result.markdown = md;
  return result;
}

}  // namespace camstick::experiments
