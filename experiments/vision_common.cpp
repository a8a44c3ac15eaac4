#include "experiments/vision_common.h"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "core/errors.h"
#include "core/geometry/pose_ops.h"
#include "experiments/common.h"
#include "render/dataset_render.h"
#include "render/scenario_scene.h"
#include "sim/random_streams.h"

namespace camstick::experiments {

std::vector<vision::MarkerObservation> used_markers(const vision::FrameDetection& frame) {
  std::vector<vision::MarkerObservation> out;
  if (!frame.board.pose) return out;
  for (const vision::MarkerObservation& o : frame.markers) {
    const auto& ids = frame.board.pose->marker_ids;
    if (std::find(ids.begin(), ids.end(), o.id) != ids.end()) out.push_back(o);
  }
  return out;
}

vision::TargetDetectorOptions detector_options_for(const render::RenderScene& scene) {
  vision::TargetDetectorOptions o;
  o.edges.srgb_input = scene.options.sensor.encoding == "srgb";
  return o;
}

RenderedVision render_and_detect(const sim::SimulatedDataset& dataset, const sim::Scenario& scenario,
                                 const vision::TargetDetectorOptions& detector_options,
                                 const ReproduceOptions& options, const std::string& experiment_id) {
  const render::RenderScene scene = render::make_render_scene(scenario);
  const FisheyeCamera& camera = scenario.camera;
  std::vector<Pose> poses;
  for (const StampedPose& s : dataset.truth_camera_at_images) poses.push_back(s.pose);
  render::require_target_in_view(camera, scene, poses, fmt::format("{} (dataset {})", scenario.file, dataset.index));
  const vision::TargetDetector detector(scene.target, camera, detector_options);
  RenderedVision out;
  out.measured = dataset.measured;
  out.measured.target_in_camera.clear();
  out.images = static_cast<long>(poses.size());
  cv::Mat gray;
  render::render_views(camera, scene, poses, dataset.seed, [&](size_t i, const render::ImageView& view) {
    const cv::Mat bgra(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra));
    cv::cvtColor(bgra, gray, cv::COLOR_BGRA2GRAY);
    const vision::FrameDetection frame = detector.detect({gray.cols, gray.rows, gray.data, gray.step});
    if ((i + 1) % 200 == 0) {
      progress(options, experiment_id, fmt::format("dataset {}: {}/{} images rendered and detected", dataset.index,
                                                   i + 1, poses.size()));
    }
    if (!frame.board.pose) {
      ++out.skipped[frame.board.rejection];
      return;
    }
    const Pose& T_C_B_true = dataset.truth_target_in_camera[i].pose;
    out.measured.target_in_camera.push_back({dataset.measured.images[i].t_s, frame.board.pose->T_C_B});
    const PoseError e = pose_error(T_C_B_true, frame.board.pose->T_C_B);
    out.error_m.push_back(e.translation_m);
    out.error_rad.push_back(e.rotation_rad);
    out.corner_rms_px.push_back(vision::corner_rms_px(used_markers(frame), scene.target, camera, T_C_B_true));
    ++out.detected;
  });
  return out;
}

}  // namespace camstick::experiments
