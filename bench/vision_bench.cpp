// Speed of the target pipeline on a rendered 1600 x 1200 fisheye image of the target at
// 0.5 m in air: ArUco detection alone, the corner refinement on the marker edges, the
// joint board pose (PnP + Gauss-Newton + covariance), and the whole per-frame pipeline;
// and the multi-image target refinement over 20 views.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "core/geometry/look_at.h"
#include "core/vision/target_detector.h"
#include "core/vision/target_refinement.h"
#include "render/fisheye_renderer.h"
#include "render/scenario_scene.h"
#include "sim/scenario.h"

namespace camstick {
namespace {

Pose view(const Pose& T_W_B, double distance_m, double azimuth_rad, double roll_rad) {
  const Eigen::Vector3d aim = T_W_B * Eigen::Vector3d(0.06, 0.06, 0.06);
  const Eigen::Vector3d dir(std::cos(0.6) * std::cos(azimuth_rad), std::cos(0.6) * std::sin(azimuth_rad),
                            std::sin(0.6));
  const Eigen::Vector3d eye = aim + T_W_B.linear() * (distance_m * dir);
  return look_at(eye, aim, roll_rad);
}

struct Fixture {
  sim::Scenario scenario;
  render::RenderScene scene;
  std::vector<cv::Mat> images;  ///< gray, 20 views at 0.4-0.7 m
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_handeye_rendered.yaml");
    x.scene = render::make_render_scene(x.scenario);
    render::FisheyeRenderer renderer(x.scenario.camera, x.scene);
    for (int i = 0; i < 20; ++i) {
      const render::ImageView v = renderer.render(view(x.scenario.T_W_B, 0.4 + 0.015 * i, 0.55 + 0.025 * i, 0.3 * i),
                                                  static_cast<std::uint32_t>(i));
      cv::Mat gray;
      cv::cvtColor(cv::Mat(v.height, v.width, CV_8UC4, const_cast<std::uint8_t*>(v.bgra)), gray, cv::COLOR_BGRA2GRAY);
      x.images.push_back(gray);
    }
    return x;
  }();
  return f;
}

vision::GrayImage gray_of(const cv::Mat& m) { return {m.cols, m.rows, m.data, m.step}; }

void BM_ArucoDetection(benchmark::State& state) {
  const Fixture& f = fixture();
  const vision::MarkerDetector detector(f.scene.target.dictionary);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(gray_of(f.images[i++ % f.images.size()])));
}
BENCHMARK(BM_ArucoDetection)->Unit(benchmark::kMillisecond);

void BM_EdgeRefinement(benchmark::State& state) {
  const Fixture& f = fixture();
  const vision::MarkerDetector detector(f.scene.target.dictionary);
  const auto observations = detector.detect(gray_of(f.images[0]));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        vision::refine_corners_on_edges(gray_of(f.images[0]), observations, f.scenario.camera, 6, {}));
  }
}
BENCHMARK(BM_EdgeRefinement)->Unit(benchmark::kMicrosecond);

void BM_BoardPose(benchmark::State& state) {
  const Fixture& f = fixture();
  const vision::MarkerDetector detector(f.scene.target.dictionary);
  const auto observations = vision::refine_corners_on_edges(gray_of(f.images[0]), detector.detect(gray_of(f.images[0])),
                                                            f.scenario.camera, 6, {});
  for (auto _ : state) {
    benchmark::DoNotOptimize(vision::estimate_board_pose(observations, f.scene.target, f.scenario.camera, {}));
  }
}
BENCHMARK(BM_BoardPose)->Unit(benchmark::kMicrosecond);

void BM_TargetPipelinePerFrame(benchmark::State& state) {
  const Fixture& f = fixture();
  const vision::TargetDetector detector(f.scene.target, f.scenario.camera);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(gray_of(f.images[i++ % f.images.size()])));
}
BENCHMARK(BM_TargetPipelinePerFrame)->Unit(benchmark::kMillisecond);

void BM_TargetRefinement20Views(benchmark::State& state) {
  const Fixture& f = fixture();
  const vision::TargetDetector detector(f.scene.target, f.scenario.camera);
  std::vector<vision::RefinementImage> images;
  for (const cv::Mat& m : f.images) {
    const vision::FrameDetection d = detector.detect(gray_of(m));
    if (d.board.pose) images.push_back({d.markers, d.board.pose->T_C_B});
  }
  for (auto _ : state) benchmark::DoNotOptimize(vision::refine_target(images, f.scene.target, f.scenario.camera));
}
BENCHMARK(BM_TargetRefinement20Views)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace camstick
