// The joint board pose: exact on exact corners, its covariance consistent with the
// scatter of the estimate under known corner noise (chi-square), frames without enough
// markers counted by reason, an outlier marker dropped; and on rendered images the
// issue's bound, within 1 mm / 0.1 deg of the truth at 0.5 m in clear water.
#include <gtest/gtest.h>

#include "tests/support/paper_target.h"

#include <opencv2/imgproc.hpp>

#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/io/yaml_map.h"
#include "core/vision/board_pose.h"
#include "core/vision/target_detector.h"
#include "core/vision/target_yaml.h"
#include "render/fisheye_renderer.h"
#include "sim/random_streams.h"
#include "tests/render/view_poses.h"

namespace camstick {
namespace {

using testing::paper_target;

Pose T_C_B_at(double distance_m, double roll_rad) {
  return test::view_of_target(Pose::Identity(), distance_m, M_PI / 4, 0.6, roll_rad).inverse();
}

std::vector<vision::MarkerObservation> project(const vision::TargetModel& t, const FisheyeCamera& camera,
                                               const Pose& T_C_B, double sigma_px, std::mt19937_64* rng) {
  std::vector<vision::MarkerObservation> out;
  for (const auto& m : t.markers) {
    vision::MarkerObservation o;
    o.id = m.id;
    const auto corners = t.corners_B(m);
    for (int k = 0; k < 4; ++k) {
      o.corners_px[k] = *camera.project(T_C_B * corners[k]);
      if (rng) o.corners_px[k] += sigma_px * Eigen::Vector2d(sim::standard_normal(*rng), sim::standard_normal(*rng));
    }
    out.push_back(o);
  }
  return out;
}

TEST(BoardPose, ExactCornersGiveTheExactPose) {
  const FisheyeCamera camera;
  const vision::TargetModel t = paper_target();
  for (const double d : {0.3, 0.6, 1.2}) {
    const Pose T_C_B = T_C_B_at(d, 0.4);
    const auto result = vision::estimate_board_pose(project(t, camera, T_C_B, 0, nullptr), t, camera, {});
    ASSERT_TRUE(result.pose) << result.rejection;
    const PoseError e = pose_error(T_C_B, result.pose->T_C_B);
    EXPECT_LT(e.translation_m, 1e-9);
    EXPECT_LT(e.rotation_rad, 1e-9);
    EXPECT_EQ(result.pose->marker_ids.size(), 3u);
  }
}

TEST(BoardPose, CovarianceMatchesTheScatterUnderKnownCornerNoise) {
  // Gaussian corner noise of sigma per coordinate, 12 corners: the estimate's error
  // xi = Log(T_true^-1 T_est) is N(0, sigma^2 (J^T J)^-1) to first order, so with the
  // covariance rescaled to the known sigma, xi^T Sigma^-1 xi is chi-square(6): mean 6,
  // variance 12, and over 300 trials the mean is within 4 sqrt(12 / 300) = 0.8 of 6.
  // With the fit's own residual variance s^2 (18 dof) instead, the statistic is
  // 6 F(6, 18): mean 6 * 18 / 16 = 6.75, variance 36 * 2 * 18^2 * 22 / (6 * 16^2 * 14) =
  // 23.9, so within 4 sqrt(23.9 / 300) = 1.1 of 6.75.
  const FisheyeCamera camera;
  const vision::TargetModel t = paper_target();
  vision::BoardPoseOptions options;
  options.corner_sigma_floor_px = 0.0;
  // No covariance gate: at 0.2 px and 0.8 m some poses exceed its bound, and a sample
  // cut by its own covariance would not show the covariance's scatter.
  options.max_translation_sigma_m = options.max_rotation_sigma_deg = 1e9;
  auto rng = sim::make_stream(3, "test.corner_noise", 0);
  const double sigma_px = 0.2;
  double sum_known = 0.0, sum_fit = 0.0;
  const int trials = 300;
  for (int i = 0; i < trials; ++i) {
    const Pose T_C_B = T_C_B_at(0.5 + 0.3 * sim::uniform01(rng), 6.28 * sim::uniform01(rng));
    const auto result = vision::estimate_board_pose(project(t, camera, T_C_B, sigma_px, &rng), t, camera, options);
    ASSERT_TRUE(result.pose) << result.rejection;
    const Vector6d xi = se3::log(T_C_B.inverse() * result.pose->T_C_B);
    const double s2 = result.pose->rms_px * result.pose->rms_px * 12.0 / 18.0;  // SSR / (24 - 6)
    const Matrix6d known = result.pose->covariance * (sigma_px * sigma_px / s2);
    sum_known += xi.dot(known.ldlt().solve(xi));
    sum_fit += xi.dot(result.pose->covariance.ldlt().solve(xi));
  }
  EXPECT_NEAR(sum_known / trials, 6.0, 4.0 * std::sqrt(12.0 / trials));
  EXPECT_NEAR(sum_fit / trials, 6.75, 4.0 * std::sqrt(23.9 / trials));
}

TEST(BoardPose, FramesWithoutEnoughMarkersAreRejectedByReason) {
  const FisheyeCamera camera;
  const vision::TargetModel t = paper_target();
  const auto all = project(t, camera, T_C_B_at(0.5, 0.0), 0, nullptr);
  EXPECT_EQ(vision::estimate_board_pose({}, t, camera, {}).rejection, "no_markers");
  vision::MarkerObservation stranger = all[0];
  stranger.id = 9;  // a marker of the dictionary that is not on the target
  EXPECT_EQ(vision::estimate_board_pose({stranger}, t, camera, {}).rejection, "no_markers");
  EXPECT_EQ(vision::estimate_board_pose({all[1]}, t, camera, {}).rejection, "too_few_markers");
  vision::BoardPoseOptions one;
  one.min_markers = 1;
  const auto single = vision::estimate_board_pose({all[1]}, t, camera, one);
  ASSERT_TRUE(single.pose) << "one marker by IPPE: " << single.rejection;
  EXPECT_LT(pose_error(T_C_B_at(0.5, 0.0), single.pose->T_C_B).translation_m, 1e-9);
}

TEST(BoardPose, AMarkerWithBadCornersIsDroppedAndThePoseKept) {
  const FisheyeCamera camera;
  const vision::TargetModel t = paper_target();
  const Pose T_C_B = T_C_B_at(0.6, 1.0);
  auto observations = project(t, camera, T_C_B, 0, nullptr);
  observations[2].corners_px[0] += Eigen::Vector2d(3.0, -2.0);
  observations[2].corners_px[3] += Eigen::Vector2d(-2.0, 2.0);
  const auto result = vision::estimate_board_pose(observations, t, camera, {});
  ASSERT_TRUE(result.pose) << result.rejection;
  EXPECT_EQ(result.pose->dropped_ids, std::vector<int>{observations[2].id});
  EXPECT_LT(pose_error(T_C_B, result.pose->T_C_B).translation_m, 1e-9);
}

TEST(BoardPose, RenderedClearWaterAtHalfAMetreIsWithinOneMillimetreAndATenthOfADegree) {
  // The bound, at the paper's 1600 x 1200 camera (the pixel scale is what sets the
  // accuracy). Six views around the corner's diagonal at 0.5 m.
  const FisheyeCamera camera;
  render::RenderScene scene;
  scene.target = paper_target();
  scene.T_W_B.translation() = Eigen::Vector3d(-1.1, -0.5, 0.0);
  scene.options.water = render::water_preset("clear", "test");
  scene.options.sun.irradiance = Eigen::Vector3d::Constant(3.0);
  scene.options.sensor.noise_sigma = 0.004;
  render::FisheyeRenderer renderer(camera, scene);
  const vision::TargetDetector detector(scene.target, camera);
  cv::Mat gray;
  for (int i = 0; i < 6; ++i) {
    const Pose T_W_C = test::view_of_target(scene.T_W_B, 0.5, 0.55 + 0.1 * i, 0.45 + 0.05 * i, 1.1 * i);
    const render::ImageView view = renderer.render(T_W_C, static_cast<std::uint32_t>(i));
    cv::cvtColor(cv::Mat(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra)), gray,
                 cv::COLOR_BGRA2GRAY);
    const vision::FrameDetection f = detector.detect({gray.cols, gray.rows, gray.data, gray.step});
    ASSERT_TRUE(f.board.pose) << "view " << i << ": " << f.board.rejection;
    EXPECT_EQ(f.board.pose->marker_ids.size(), 3u);
    const PoseError e = pose_error(T_W_C.inverse() * scene.T_W_B, f.board.pose->T_C_B);
    EXPECT_LT(e.translation_m, 1e-3) << "view " << i;
    EXPECT_LT(e.rotation_rad, 0.1 * M_PI / 180.0) << "view " << i;
  }
}

}  // namespace
}  // namespace camstick
