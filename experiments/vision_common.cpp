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
  if (render::count_target_in_view(camera, scene, poses) == 0) {
    throw InputError(fmt::format("{}: the target (T_W_B) is in view in none of the {} images of dataset {} "
                                 "(expected the camera to see at least one marker; check T_W_B and the motion)",
                                 scenario.file, poses.size(), dataset.index));
  }
  render::FisheyeRenderer renderer(camera, scene);
  const vision::TargetDetector detector(scene.target, camera, detector_options);
  RenderedVision out;
  out.measured = dataset.measured;
  out.measured.target_in_camera.clear();
  out.images = static_cast<long>(poses.size());
  cv::Mat gray;
  for (size_t i = 0; i < poses.size(); ++i) {
    const auto seed = static_cast<std::uint32_t>(sim::stream_seed(dataset.seed, "render.noise", static_cast<int>(i)));
    const render::ImageView view = renderer.render(poses[i], seed);
    const cv::Mat bgra(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra));
    cv::cvtColor(bgra, gray, cv::COLOR_BGRA2GRAY);
    const vision::FrameDetection frame = detector.detect({gray.cols, gray.rows, gray.data, gray.step});
    if (!frame.board.pose) {
      ++out.skipped[frame.board.rejection];
      continue;
    }
    const Pose& T_C_B_true = dataset.truth_target_in_camera[i].pose;
    out.measured.target_in_camera.push_back({dataset.measured.images[i].t_s, frame.board.pose->T_C_B});
    const PoseError e = pose_error(T_C_B_true, frame.board.pose->T_C_B);
    out.error_m.push_back(e.translation_m);
    out.error_rad.push_back(e.rotation_rad);
    out.corner_rms_px.push_back(vision::corner_rms_px(used_markers(frame), scene.target, camera, T_C_B_true));
    ++out.detected;
    if ((i + 1) % 200 == 0) {
      progress(options, experiment_id, fmt::format("dataset {}: {}/{} images rendered and detected", dataset.index,
                                                   i + 1, poses.size()));
    }
  }
  return out;
}

}  // namespace camstick::experiments
