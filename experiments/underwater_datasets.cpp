// U1: the paper's underwater datasets (Sec. 6.1, Fig. 10): a lawn-mower survey and a
// free 3D scan, each about 2000 images, with the ground-truth pose per image that the
// system delivers (causal filter and the offline smoother, perfect hand-eye) against
// the simulator's truth; and the lawn-mower trajectory figure.
#include <fmt/format.h>

#include <cmath>

#include "core/units.h"
#include "core/eval/statistics.h"
#include "core/fusion/fusion_yaml.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/rts_smoother.h"
#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/system/spawn.h"
#include "core/version.h"
#include "experiments/common.h"
#include "experiments/paper_values.h"
#include "sim/noise.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {


struct PerImageErrors {
  Statistics translation_mm, rotation_deg;
  long valid = 0, invalid = 0;
};

PerImageErrors score(const fusion::FusionRun& run, const Trajectory& truth_at_images) {
  std::vector<double> t_mm, r_deg;
  PerImageErrors out;
  for (size_t i = 0; i < run.estimates.size(); ++i) {
    if (!run.estimates[i].valid) {
      ++out.invalid;
      continue;
    }
    ++out.valid;
    const PoseError e = pose_error(truth_at_images[i].pose, run.estimates[i].T_W_C);
    t_mm.push_back(e.translation_m * units::kMmPerM);
    r_deg.push_back(e.rotation_rad * units::kDegPerRad);
  }
  out.translation_mm = compute_statistics(t_mm);
  out.rotation_deg = compute_statistics(r_deg);
  return out;
}

std::string plot_trajectory(const ReproduceOptions& options, const std::string& name,
                            const sim::SimulatedDataset& d, const fusion::FusionRun& run) {
  const std::string png = fmt::format("u1_{}_trajectory.png", name);
  const auto csv = options.out_dir / fmt::format("u1_{}_trajectory.csv", name);
  std::string text = "t_s,x_true,y_true,z_true,x_est,y_est,z_est,error_mm\n";
  for (size_t i = 0; i < run.estimates.size(); ++i) {
    if (!run.estimates[i].valid) continue;
    const Eigen::Vector3d p = d.truth_camera_at_images[i].pose.translation();
    const Eigen::Vector3d q = run.estimates[i].T_W_C.translation();
    fmt::format_to(std::back_inserter(text), "{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.4f}\n",
                   run.estimates[i].t_s, p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), (p - q).norm() * units::kMmPerM);
  }
  io::write_file_atomically(csv, text);
  const system::SpawnResult plot = system::run_process(
      system::python_interpreter(CAMSTICK_PYTHON),
      {std::string(CAMSTICK_SOURCE_DIR) + "/experiments/plots/trajectory_top_view.py", csv.string(),
       (options.out_dir / png).string(),
       fmt::format("U1: {} (camera per image, smoother; commit {})", name, git_commit())});
  if (!plot.exited_ok()) throw std::runtime_error("figure " + png + " failed (" + plot.describe() + ")");
  return png;
}

ExperimentResult run_underwater(const ReproduceOptions& options) {
  ExperimentResult result;
  // The fusion parameters of the paper scenario: same tracker, same filter tuning.
  const sim::Scenario square = load_scenario_for(options, "paper_square.yaml");
  const fusion::FusionOptions fusion_options = fusion::read_fusion_options(square.fusion, square.source);
  nlohmann::json datasets = nlohmann::json::array();
  std::string rows;
  int id = 0;
  double causal_sum_mm = 0.0, smoothed_sum_mm = 0.0;
  for (const char* file : {"underwater_lawnmower.yaml", "underwater_free_scan.yaml"}) {
    const sim::Scenario scenario = load_scenario_for(options, file);
    result.scenarios.push_back(scenario.file);
    progress(options, "U1", fmt::format("{}: simulate, filter and smooth", scenario.name));
    const sim::SimulatedDataset d = sim::simulate(scenario, 1);
    std::vector<double> image_times;
    for (const ImageStamp& image : d.measured.images) image_times.push_back(image.t_s);
    const auto stream = d.measured.pose_stream();
    const fusion::FusionRun causal = fusion::fuse(stream, image_times, d.T_H1_C, d.T_H2_C, fusion_options, "eskf");
    const fusion::FusionRun smoothed = fusion::smooth(stream, image_times, d.T_H1_C, d.T_H2_C, fusion_options);
    const PerImageErrors c = score(causal, d.truth_camera_at_images);
    const PerImageErrors s = score(smoothed, d.truth_camera_at_images);
    nlohmann::json row;
    row["id"] = ++id;
    row["scenario"] = scenario.name;
    row["images"] = static_cast<long>(image_times.size());
    row["duration_s"] = d.duration_s;
    row["eskf_mean_mm"] = c.translation_mm.mean;
    row["eskf_max_mm"] = c.translation_mm.max;
    row["eskf_mean_deg"] = c.rotation_deg.mean;
    row["smoother_mean_mm"] = s.translation_mm.mean;
    row["smoother_max_mm"] = s.translation_mm.max;
    row["smoother_mean_deg"] = s.rotation_deg.mean;
    row["invalid_images"] = c.invalid + s.invalid;
    datasets.push_back(row);
    causal_sum_mm += c.translation_mm.mean;
    smoothed_sum_mm += s.translation_mm.mean;
    rows += fmt::format("| {} | {} | {:.0f} | {} / {} | {} | {} / {} | {} | {} |\n", scenario.name, image_times.size(),
                        d.duration_s, fixed(c.translation_mm.mean), fixed(c.translation_mm.max),
                        fixed(c.rotation_deg.mean, 3), fixed(s.translation_mm.mean), fixed(s.translation_mm.max),
                        fixed(s.rotation_deg.mean, 3), c.invalid + s.invalid);
    if (options.figures) result.figures.push_back(plot_trajectory(options, scenario.name, d, smoothed));
  }
  result.json["datasets"] = datasets;
  result.json["paper"] = nlohmann::json::object();  // the paper gives images, not errors, for these
  result.json["scenario"] = scenario_json(square);
  Cited cite(result.json["cited"]);
  const auto tracker = sim::make_tracker_noise(square)->gaussian();
  size_t worst = 0;
  for (size_t k = 1; k < datasets.size(); ++k) {
    if (datasets[k]["eskf_max_mm"].get<double>() > datasets[worst]["eskf_max_mm"].get<double>()) worst = k;
  }
  std::string md = fmt::format(
      "The paper's underwater datasets ({}): \"roughly {} images\" per illumination setting, along a "
      "lawn-mower pattern and a free 3D scan, each image with a synchronized ground-truth pose. The paper "
      "reports no accuracy for them (there is no reference under water); here the simulator's truth scores "
      "the pose per image that camstick delivers: the error-state filter at each image stamp (causal, as "
      "live) and the RTS smoother (offline, the intended ground truth of a recording). Perfect hand-eye, the "
      "fusion parameters of paper_square.yaml, tracker noise {} per axis.\n\n",
      paper::ref(paper::Section::kUnderwaterDatasets), paper::kUnderwaterImagesPerSetting,
      tracker ? fmt::format("{:g} mm / {:g} deg", tracker->translation_sigma_m * units::kMmPerM,
                            tracker->rotation_sigma_rad * units::kDegPerRad)
              : std::string("`" + square.tracker_noise.kind + "`"));
  md += "| scenario | images | duration [s] | eskf mean / max [mm] | eskf mean [deg] | smoother mean / max [mm] | smoother mean [deg] | invalid images |\n"
        "|---|---|---|---|---|---|---|---|\n" + rows;
  md += fmt::format("\nThe motions are our choices (the paper shows the lawn-mower trajectory in its {}a but "
                    "gives no dimensions): see the scenario files. The causal filter's largest error is on `{}` "
                    "({} mm). The smoother, using the future, divides the causal filter's mean error by {}.\n",
                    paper::ref(paper::Figure::kUnderwaterExperiment), datasets[worst]["scenario"].get<std::string>(),
                    fixed(datasets[worst]["eskf_max_mm"].get<double>()),
                    cite("causal_over_smoother", smoothed_sum_mm > 0 ? causal_sum_mm / smoothed_sum_mm : 0.0, 1));
  for (const std::string& png : result.figures) md += fmt::format("\n![{}]({})\n", png, png);
  result.markdown = md;
  return result;
}

}  // namespace

CAMSTICK_REGISTER_EXPERIMENT("U1", "Underwater datasets: ground truth per image along a lawn-mower survey and a free scan",
                             run_underwater);

}  // namespace camstick::experiments
