// The paper's refinement of the markers' relative poses: images of a target built off its
// drawing (two face plates shifted by about a millimetre and turned by about half a
// degree) measure the as-built marker poses, far better than the drawing gives them.
#include <gtest/gtest.h>

#include "tests/support/paper_target.h"

#include <opencv2/imgproc.hpp>

#include <cstdio>

#include "core/errors.h"
#include "core/geometry/pose_ops.h"
#include "core/io/yaml_map.h"
#include "core/vision/target_detector.h"
#include "core/vision/target_refinement.h"
#include "core/vision/target_yaml.h"
#include "render/fisheye_renderer.h"
#include "tests/render/view_poses.h"

namespace camstick {
namespace {

using testing::paper_target;

Pose error_pose(double x, double y, double z, double roll_deg, double pitch_deg, double yaw_deg) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = (Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

TEST(TargetRefinement, MeasuresTheAsBuiltMarkerPoses) {
  const FisheyeCamera camera;
  render::RenderScene scene;
  scene.target = paper_target();
  scene.T_W_B.translation() = Eigen::Vector3d(-1.1, -0.5, 0.0);
  scene.options.sun.irradiance = Eigen::Vector3d::Constant(3.0);
  scene.options.sensor.noise_sigma = 0.004;
  scene.options.target_build_error[vision::Face::yz] = error_pose(0.0008, -0.0005, 0.0006, 0.4, -0.3, 0.2);
  scene.options.target_build_error[vision::Face::zx] = error_pose(-0.0006, 0.0004, -0.0007, -0.3, 0.5, -0.2);
  render::FisheyeRenderer renderer(camera, scene);
  // The detector uses the drawing, as a real one would before the refinement; its poses
  // only start the refinement, so the covariance gate (which the drawing's misfit of up
  // to 0.5 deg trips) is off, as camstick detect --refine-target does for its start poses.
  vision::TargetDetectorOptions start_options;
  start_options.board.max_translation_sigma_m = start_options.board.max_rotation_sigma_deg = 1e9;
  const vision::TargetDetector detector(scene.target, camera, start_options);
  std::vector<vision::RefinementImage> images;
  cv::Mat gray;
  for (int i = 0; i < 12; ++i) {
    const Pose T_W_C = test::view_of_target(scene.T_W_B, 0.4 + 0.03 * i, 0.45 + 0.07 * i, 0.35 + 0.04 * (i % 5),
                                            0.5 * i);
    const render::ImageView view = renderer.render(T_W_C, static_cast<std::uint32_t>(i));
    cv::cvtColor(cv::Mat(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra)), gray,
                 cv::COLOR_BGRA2GRAY);
    const vision::FrameDetection f = detector.detect({gray.cols, gray.rows, gray.data, gray.step});
    ASSERT_TRUE(f.board.pose) << "view " << i << ": " << f.board.rejection;
    images.push_back({f.markers, f.board.pose->T_C_B});
    EXPECT_EQ(f.markers.size(), 3u) << "view " << i;
  }
  const vision::TargetRefinement r = vision::refine_target(images, scene.target, camera);
  EXPECT_EQ(r.images_used, 12);
  EXPECT_LT(r.rms_px_after, 0.5 * r.rms_px_before) << "the drawing does not fit the built target";
  // Marker 0 (face xy, built as drawn) is the reference, so the refined poses are in the
  // true B; compare each with its as-built pose.
  const Pose T_B_M0 = r.target.find(0)->T_B_M;
  EXPECT_TRUE(T_B_M0.isApprox(scene.target.find(0)->T_B_M, 1e-12));
  for (const int id : {1, 2}) {
    const vision::MarkerPlacement& drawn = *scene.target.find(id);
    const Eigen::Vector3d c_F = vision::face_rotation(*drawn.face).transpose() * drawn.T_B_M.translation();
    Pose centre = Pose::Identity();
    centre.translation() = Eigen::Vector3d(c_F.x(), c_F.y(), 0.0);
    const Pose T_B_M_built = renderer.T_B_F(*drawn.face) * centre;
    const PoseError before = pose_error(T_B_M_built, drawn.T_B_M);
    const PoseError after = pose_error(T_B_M_built, r.target.find(id)->T_B_M);
    // Corners to ~0.04 px over 12 views of 12 corners at 0.4-0.75 m fix a marker's pose
    // to a few hundredths of a millimetre; 0.15 mm / 0.05 deg leaves room for the views'
    // shared, view-dependent part of the corner error. The drawing is off by ~1 mm / 0.5 deg.
    std::printf("marker %d: drawing off by %.3f mm / %.3f deg, refined off by %.4f mm / %.4f deg\n", id,
                before.translation_m * 1e3, before.rotation_rad * 180 / M_PI, after.translation_m * 1e3,
                after.rotation_rad * 180 / M_PI);
    EXPECT_LT(after.translation_m, 1.5e-4) << "marker " << id;
    EXPECT_LT(after.rotation_rad, 0.05 * M_PI / 180) << "marker " << id;
    EXPECT_GT(before.translation_m, 5.0 * after.translation_m) << "marker " << id;
    const Matrix6d& C = r.covariance.at(id);
    EXPECT_GT(C.trace(), 0.0);
    EXPECT_LT(std::sqrt(C.topLeftCorner<3, 3>().trace()), 1e-4) << "predicted translation sigma (m)";
  }
}

TEST(TargetRefinement, TooFewImagesWithTwoMarkersIsADegenerateInput) {
  const vision::TargetModel t = paper_target();
  vision::RefinementImage one_marker;
  one_marker.markers.push_back({0, {}});
  try {
    vision::refine_target({one_marker, one_marker}, t, FisheyeCamera{});
    FAIL() << "expected DegenerateInputError";
  } catch (const DegenerateInputError& e) {
    EXPECT_NE(std::string(e.what()).find("0 of 2 images show two or more target markers"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace camstick
