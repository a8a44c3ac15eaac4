// Marker corners in rendered fisheye images: the detector reports them in the model's
// order (OpenCV's, core/vision/target_model.h), and the refinement on the marker edges
// brings them within 0.1 px of the projection of the true corners, for linear and for
// sRGB-encoded pixels; the detector's own sub-pixel corners are biased by tenths of a
// pixel at these L-shaped corners.
#include <gtest/gtest.h>

#include "tests/support/paper_target.h"

#include <opencv2/imgproc.hpp>

#include "core/io/yaml_map.h"
#include "core/vision/edge_refinement.h"
#include "core/vision/marker_detector.h"
#include "core/vision/target_yaml.h"
#include "render/fisheye_renderer.h"
#include "tests/render/view_poses.h"

namespace camstick {
namespace {

using testing::paper_target;

struct CornerStats {
  double raw_rms = 0.0, refined_rms = 0.0, raw_max = 0.0;
  int corners = 0;
};

CornerStats corner_errors(const std::string& encoding) {
  const FisheyeCamera camera;
  render::RenderScene scene;
  scene.target = paper_target();
  scene.T_W_B.translation() = Eigen::Vector3d(-1.1, -0.5, 0.0);
  scene.options.sun.irradiance = Eigen::Vector3d::Constant(3.0);
  scene.options.sensor.encoding = encoding;
  scene.options.sensor.noise_sigma = 0.004;
  render::FisheyeRenderer renderer(camera, scene);
  const vision::MarkerDetector detector(scene.target.dictionary);
  vision::EdgeRefinementOptions edges;
  edges.srgb_input = encoding == "srgb";
  CornerStats out;
  double raw_sq = 0.0, refined_sq = 0.0;
  cv::Mat gray;
  for (int i = 0; i < 3; ++i) {
    const Pose T_W_C = test::view_of_target(scene.T_W_B, 0.4 + 0.2 * i, 0.6 + 0.15 * i, 0.5, 0.9 * i + 0.3);
    const render::ImageView view = renderer.render(T_W_C, static_cast<std::uint32_t>(i));
    cv::cvtColor(cv::Mat(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra)), gray,
                 cv::COLOR_BGRA2GRAY);
    const vision::GrayImage image{gray.cols, gray.rows, gray.data, gray.step};
    const auto raw = detector.detect(image);
    EXPECT_EQ(raw.size(), 3u) << "view " << i;
    const auto refined = vision::refine_corners_on_edges(image, raw, camera, 6, edges);
    const Pose T_C_B = T_W_C.inverse() * scene.T_W_B;
    for (size_t m = 0; m < raw.size(); ++m) {
      const auto truth = scene.target.corners_B(*scene.target.find(raw[m].id));
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d expected = *camera.project(T_C_B * truth[k]);
        const double e_raw = (raw[m].corners_px[k] - expected).norm();
        raw_sq += e_raw * e_raw;
        out.raw_max = std::max(out.raw_max, e_raw);
        refined_sq += (refined[m].corners_px[k] - expected).squaredNorm();
        ++out.corners;
      }
    }
  }
  out.raw_rms = std::sqrt(raw_sq / out.corners);
  out.refined_rms = std::sqrt(refined_sq / out.corners);
  return out;
}

TEST(EdgeRefinement, CornersOnLinearPixelsAreWithinATenthOfAPixel) {
  const CornerStats s = corner_errors("linear");
  ASSERT_EQ(s.corners, 36);
  // Index k of a detected corner is the model's corner k: a swapped order would be off
  // by a marker's side (> 50 px), not by the detector's ~1 px.
  EXPECT_LT(s.raw_max, 2.0);
  EXPECT_LT(s.refined_rms, 0.1);
  EXPECT_LT(s.refined_rms, 0.5 * s.raw_rms) << "the refinement should beat cornerSubPix clearly";
}

TEST(EdgeRefinement, CornersOnSrgbPixelsAreWithinATenthOfAPixel) {
  const CornerStats s = corner_errors("srgb");
  ASSERT_EQ(s.corners, 36);
  EXPECT_LT(s.refined_rms, 0.1);
}

}  // namespace
}  // namespace camstick
