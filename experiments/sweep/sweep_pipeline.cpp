#include "experiments/sweep/sweep_pipeline.h"

#include <algorithm>
#include <numeric>

#include "core/fusion/offline_fusion.h"
#include "core/geometry/pose_ops.h"
#include "core/handeye/options.h"
#include "experiments/vision_common.h"
#include "render/scenario_scene.h"
#include "sim/simulator.h"

namespace camstick::experiments::sweep {
namespace {

/// The oracle's T_C_B against the truth: each delivered pose belongs to the image with
/// the same stamp (the simulator copies it).
void score_oracle(const sim::SimulatedDataset& d, RunOutcome& out) {
  size_t image = 0;
  for (const StampedPose& observed : d.measured.target_in_camera) {
    while (image < d.measured.images.size() && d.measured.images[image].t_s < observed.t_s) ++image;
    if (image == d.measured.images.size() || d.measured.images[image].t_s != observed.t_s) continue;
    const PoseError e = pose_error(d.truth_target_in_camera[image].pose, observed.pose);
    out.target_error_m.push_back(e.translation_m);
    out.target_error_rad.push_back(e.rotation_rad);
  }
}

/// E1 and E3 at the stamps both controllers share.
void score_controllers(const Dataset& measured, const Pose& X_1, const Pose& X_2, RunOutcome& out) {
  const Trajectory& a = measured.controller_1;
  const Trajectory& b = measured.controller_2;
  for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i].t_s < b[j].t_s) {
      ++i;
    } else if (b[j].t_s < a[i].t_s) {
      ++j;
    } else {
      out.controller_distance_m.push_back((a[i].pose.translation() - b[j].pose.translation()).norm());
      out.camera_agreement_m.push_back(((a[i].pose * X_1).translation() - (b[j].pose * X_2).translation()).norm());
      ++i;
      ++j;
    }
  }
}

void fuse(const sim::SimulatedDataset& d, const Dataset& measured, const sim::Scenario& scenario, const Pipeline& p,
          RunOutcome& out) {
  Pose X_1 = d.T_H1_C, X_2 = d.T_H2_C;
  if (p.fuse_calibration == "estimated") {
    const auto& c = *out.handeye->calibration;
    X_1 = c.X(1);
    X_2 = c.X(2);
  }
  std::vector<PoseSample> stream = measured.pose_stream();
  fusion::FusionOptions options = scenario.fusion_options;
  if (p.controllers == 1) {
    // Controller 1 alone: no other controller exists to confirm a start (filter_driver.h),
    // as for any one-device stream; the continuity and gate checks still apply.
    std::erase_if(stream, [](const PoseSample& s) { return s.device != 1; });
    options.single_device = true;
  }
  std::vector<double> stamps;
  for (const StampedPose& s : d.truth_camera) stamps.push_back(s.t_s);
  out.fusion = evaluate_run(fusion::fuse(stream, stamps, X_1, X_2, options, p.filter), d.truth_camera);
  // At the images: queried at the images' stamps (which carry the scenario's time offset
  // and jitter) and scored against the camera at the true exposure times.
  std::vector<size_t> order(measured.images.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return measured.images[a].t_s < measured.images[b].t_s; });
  std::vector<double> image_stamps;
  Trajectory truth;
  for (size_t i : order) {
    image_stamps.push_back(measured.images[i].t_s);
    truth.push_back(d.truth_camera_at_images[i]);
  }
  out.fusion_at_images = evaluate_run(fusion::fuse(stream, image_stamps, X_1, X_2, options, p.filter), truth);
}

}  // namespace

RunOutcome run_point(const SweepDefinition& sweep, const SweepPoint& point, std::uint64_t seed) {
  const sim::Scenario scenario = point_scenario(sweep, point, seed);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const Pipeline& p = point.pipeline;
  RunOutcome out;
  out.images = static_cast<long>(d.measured.images.size());
  Dataset measured = d.measured;
  if (p.vision == "rendered") {
    const render::RenderScene scene = render::make_render_scene(scenario);
    ReproduceOptions quiet;
    quiet.progress = false;
    RenderedVision vision = render_and_detect(d, scenario, detector_options_for(scene), quiet, "sweep");
    out.target_poses = vision.detected;
    out.target_error_m = std::move(vision.error_m);
    out.target_error_rad = std::move(vision.error_rad);
    out.corner_rms_px = std::move(vision.corner_rms_px);
    measured = std::move(vision.measured);
  } else {
    out.target_poses = static_cast<long>(d.measured.target_in_camera.size());
    score_oracle(d, out);
  }
  if (p.calibrate) {
    DatasetTruth truth;
    truth.T_H1_C = d.T_H1_C;
    truth.T_H2_C = d.T_H2_C;
    truth.T_W_B = d.T_W_B;
    const handeye::CalibrationOptions configured = scenario.calibration_options;
    const long usable = static_cast<long>(handeye::build_samples(measured, configured.samples).samples.size());
    out.handeye = run_handeye_table(measured, truth, fit_options_to_samples(configured, usable));
  }
  if (p.fuse) fuse(d, measured, scenario, p, out);
  const bool estimated = out.handeye && out.handeye->calibration;
  score_controllers(measured, estimated ? out.handeye->calibration->X(1) : d.T_H1_C,
                    estimated ? out.handeye->calibration->X(2) : d.T_H2_C, out);
  return out;
}

}  // namespace camstick::experiments::sweep
