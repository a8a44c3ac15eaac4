// U1's run step: a lawn-mower survey and a free 3D scan, each about 2000 images, with the
// ground-truth pose per image that the system delivers (causal filter and the offline
// smoother over it, perfect hand-eye, the IMUs when the scenario has them) scored against
// the simulator's truth; and the trajectory figures.
#include "experiments/underwater_datasets.h"

#include <fmt/format.h>

#include <cmath>

#include "core/eval/statistics.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/fusion_yaml.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/rts_smoother.h"
#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/system/spawn.h"
#include "core/units.h"
#include "core/version.h"
#include "experiments/figures.h"
#include "experiments/parallel.h"
#include "sim/imu/imu_config.h"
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

std::string plot_trajectory(const ReproduceOptions& options, const std::string& name, const sim::SimulatedDataset& d,
                            const fusion::FusionRun& run) {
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
  run_plot_script({std::string(CAMSTICK_SOURCE_DIR) + "/experiments/plots/trajectory_top_view.py", csv.string(),
                   (options.out_dir / png).string(),
                   fmt::format("U1: {} (camera per image, smoother; commit {})", name, git_commit())},
                  "figure " + png);
  return png;
}

}  // namespace

UnderwaterResult run_underwater(const ReproduceOptions& options) {
  UnderwaterResult result;
  // The fusion parameters of the paper scenario: same tracker, same filter tuning.
  const sim::Scenario square = load_scenario_for(options, "paper_square.yaml");
  result.square = scenario_facts(square);
  const fusion::FusionOptions fusion_options = square.fusion_options;
  // The two scenarios on the pool (ReproduceOptions::jobs), each filling its own slot.
  const std::vector<std::string> files = {"underwater_lawnmower.yaml", "underwater_free_scan.yaml"};
  result.scenario_files.resize(files.size());
  result.datasets.resize(files.size());
  std::vector<std::string> figures(files.size());
  parallel_for(files.size(), options.jobs, [&](size_t slot) {
    const sim::Scenario scenario = load_scenario_for(options, files[slot]);
    result.scenario_files[slot] = scenario.file;
    progress(options, "U1", fmt::format("{}: simulate, filter and smooth", scenario.name));
    const sim::SimulatedDataset d = sim::simulate(scenario, 1);
    std::vector<double> image_times;
    for (const ImageStamp& image : d.measured.images) image_times.push_back(image.t_s);
    // The ground truth of a recording: the smoother over the best filter its sensors allow.
    const std::string filter = sim::imu::imu_config(scenario).devices.empty() ? fusion::kBestFilter : "imu-eskf";
    const fusion::FusionInput input = fusion::fusion_input(d.measured, filter, fusion_options);
    const auto imu = d.measured.imu_stream();
    const fusion::FusionRun causal =
        fusion::run_estimator({filter, false}, input.stream, imu, image_times, d.T_H1_C, d.T_H2_C, input.options);
    const fusion::FusionRun smoothed =
        fusion::run_estimator({filter, true}, input.stream, imu, image_times, d.T_H1_C, d.T_H2_C, input.options);
    const PerImageErrors c = score(causal, d.truth_camera_at_images);
    const PerImageErrors s = score(smoothed, d.truth_camera_at_images);
    UnderwaterRow& row = result.datasets[slot];
    row.id = static_cast<int>(slot) + 1;
    row.scenario = scenario.name;
    row.filter = causal.filter;
    row.smoother = smoothed.filter;
    row.images = static_cast<long>(image_times.size());
    row.duration_s = d.duration_s;
    row.causal_mean_mm = c.translation_mm.mean;
    row.causal_max_mm = c.translation_mm.max;
    row.causal_mean_deg = c.rotation_deg.mean;
    row.smoother_mean_mm = s.translation_mm.mean;
    row.smoother_max_mm = s.translation_mm.max;
    row.smoother_mean_deg = s.rotation_deg.mean;
    row.invalid_images = c.invalid + s.invalid;
    if (options.figures) figures[slot] = plot_trajectory(options, scenario.name, d, smoothed);
  });
  for (const std::string& figure : figures) {
    if (!figure.empty()) result.figures.push_back(figure);
  }
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT(
    "U1", "Underwater datasets: ground truth per image along a lawn-mower survey and a free scan", run_underwater,
    report_underwater);

}  // namespace camstick::experiments
