// The renderer's image is geometrically exact for OpenCV's fisheye model: the pixel at
// which a marker corner appears in the rendered geometry equals
// cv::fisheye::projectPoints of the true corner, over many random views and with and
// without lens distortion, at the paper's 1600 x 1200 camera (the property is in pixels
// of that camera, so the test renders at its size; 16 views per case keep it ~2 s).
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <cstdio>

#include "core/io/yaml_map.h"
#include "render/fisheye_renderer.h"
#include "render/geometry_probe.h"
#include "render/scenario_scene.h"
#include "sim/random_streams.h"
#include "sim/scenario.h"
#include "tests/render/view_poses.h"

namespace camstick {
namespace {

Eigen::Vector2d opencv_fisheye_projection(const FisheyeCamera& camera, const Pose& T_C_B, const Eigen::Vector3d& p_B) {
  cv::Mat R(3, 3, CV_64F), rvec;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R.at<double>(r, c) = T_C_B.linear()(r, c);
  }
  cv::Rodrigues(R, rvec);
  const cv::Vec3d tvec(T_C_B.translation().x(), T_C_B.translation().y(), T_C_B.translation().z());
  const cv::Matx33d K(camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
  const cv::Vec4d D(camera.distortion[0], camera.distortion[1], camera.distortion[2], camera.distortion[3]);
  std::vector<cv::Point3d> object{{p_B.x(), p_B.y(), p_B.z()}};
  std::vector<cv::Point2d> image;
  cv::fisheye::projectPoints(object, image, rvec, tvec, K, D);
  return {image[0].x, image[0].y};
}

struct CornerErrors {
  double max_px = 0.0;
  int checked = 0, corners = 0;
};

CornerErrors corner_errors(const FisheyeCamera& camera, int views, std::uint64_t seed, bool interpolated) {
  const sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_handeye.yaml");
  render::RenderScene scene = render::make_render_scene(scenario);
  render::FisheyeRenderer renderer(camera, scene);
  auto rng = sim::make_stream(seed, "test.views", 0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * sim::uniform01(rng); };
  CornerErrors out;
  for (int i = 0; i < views; ++i) {
    const double distance = uniform(0.25, 1.0);
    // Aim beside the target so that it appears anywhere up to ~60 deg off the axis.
    const Eigen::Vector3d aim(uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.3, 0.3));
    const Pose T_W_C = test::view_of_target(scene.T_W_B, distance, uniform(0.3, 1.27), uniform(0.3, 1.1),
                                            uniform(-M_PI, M_PI), distance * aim);
    const Pose T_C_B = T_W_C.inverse() * scene.T_W_B;
    const render::GeometryImage g = renderer.render_geometry(T_W_C, interpolated);
    for (const vision::MarkerPlacement& marker : scene.target.markers) {
      const int face = marker.face == vision::Face::xy ? 0 : marker.face == vision::Face::yz ? 1 : 2;
      const Eigen::Matrix3d R_B_F = vision::face_rotation(*marker.face);
      for (const Eigen::Vector3d& p_B : scene.target.corners_B(marker)) {
        ++out.corners;
        const auto in_image = camera.project(T_C_B * p_B);
        if (!in_image || in_image->x() < 4 || in_image->y() < 4 || in_image->x() > camera.width_px - 5 ||
            in_image->y() > camera.height_px - 5) {
          continue;
        }
        const auto rendered = render::locate_plate_point(g, face, (R_B_F.transpose() * p_B).head<2>());
        if (!rendered) continue;
        const Eigen::Vector2d expected = opencv_fisheye_projection(camera, T_C_B, p_B);
        out.max_px = std::max(out.max_px, (*rendered - expected).norm());
        ++out.checked;
      }
    }
  }
  return out;
}

FisheyeCamera paper_camera() {
  FisheyeCamera camera;  // the defaults are the paper's Basler 1600 x 1200, f = 655.6 px
  return camera;
}

TEST(FisheyeRendererGeometry, CornersMatchOpenCvFisheyeProjectionOverRandomViews) {
  // The spec: within 0.1 px. The float32 shader arithmetic (relative 6e-8 on ~1 m
  // quantities, about 1e-4 px) and the locator (< 0.01 px) leave a large margin.
  const CornerErrors e = corner_errors(paper_camera(), 16, 11, false);
  EXPECT_LT(e.max_px, 0.1);
  EXPECT_GE(e.checked, e.corners / 2) << "too few corners in view to test";
  std::printf("max corner error %.5f px over %d of %d corners\n", e.max_px, e.checked, e.corners);
}

TEST(FisheyeRendererGeometry, CornersMatchOpenCvFisheyeProjectionWithDistortion) {
  FisheyeCamera camera = paper_camera();
  camera.distortion = {0.03, -0.01, 0.002, -0.0002};  // monotonic up to 90 deg
  camera.validate("test");
  const CornerErrors e = corner_errors(camera, 16, 12, false);
  std::printf("max corner error %.5f px over %d of %d corners\n", e.max_px, e.checked, e.corners);
  EXPECT_LT(e.max_px, 0.1);
  EXPECT_GE(e.checked, e.corners / 2) << "too few corners in view to test";
}

}  // namespace
}  // namespace camstick
