// The board pose's consistency gate on V1's rendered views (experiments/vision_accuracy.cpp,
// clear water): the pose V1 found 10.6 mm / 1.86 deg off at 1.2 m and 45 deg off the
// corner's diagonal passed the 1 px reprojection gate; its covariance bound rejects it,
// and the frontal views at 0.5 m pass with their error inside their covariance.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/fusion/chi_square.h"
#include "core/geometry/look_at.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/vision/board_pose.h"
#include "core/vision/target_detector.h"
#include "experiments/vision_accuracy.h"
#include "experiments/vision_common.h"
#include "render/fisheye_renderer.h"
#include "render/scenario_scene.h"
#include "sim/random_streams.h"
#include "sim/scenario.h"

namespace camstick {
namespace {

const Eigen::Vector3d kAim_B(0.06, 0.06, 0.06);  // V1's aim point in B (m)

/// V1's clear-water setup, its view poses and its render seeds, rebuilt here: the
/// scenario, the exposure set on V1's probe view, the views of each (distance, angle)
/// cell drawn from V1's random stream in V1's cell order.
class V1Views {
 public:
  V1Views()
      : s_(sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/vision_accuracy.yaml")),
        scene_(render::make_render_scene(s_)),
        renderer_(s_.camera, scene_),
        detector_(scene_.target, s_.camera, experiments::detector_options_for(scene_)) {
    // V1's exposure: the brightest 0.5 % of the probe view's pixels at 80 % of full scale.
    const Pose probe =
        look_at(s_.T_W_B * (kAim_B + 0.6 * Eigen::Vector3d::Ones().normalized()), s_.T_W_B * kAim_B, 0.0);
    experiments::auto_exposure(renderer_, probe);
  }

  /// The views of V1's cell (distance_m, angle_deg), with V1's render seeds.
  std::vector<std::pair<Pose, std::uint32_t>> cell(double distance_m, double angle_deg) const {
    auto rng = sim::make_stream(s_.seed, "v1.views", 0);
    const Eigen::Vector3d u = Eigen::Vector3d::Ones().normalized();
    const Eigen::Vector3d e1 = u.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d e2 = u.cross(e1);
    const double hx = 0.5 * scene_.options.tank.size_m.x(), hy = 0.5 * scene_.options.tank.size_m.y();
    int id = 0;
    for (const double distance : {0.3, 0.5, 0.8, 1.2}) {
      for (const double angle_deg_cell : {0.0, 15.0, 30.0, 45.0}) {
        const double angle = angle_deg_cell * M_PI / 180.0;
        std::vector<std::pair<Pose, std::uint32_t>> out;
        for (int k = 0; k < 8; ++k) {
          const double phi = 2.0 * M_PI * (k + 0.5) / 8;
          const Eigen::Vector3d d = std::cos(angle) * u + std::sin(angle) * (std::cos(phi) * e1 + std::sin(phi) * e2);
          const Eigen::Vector3d p_B = kAim_B + distance * d;
          const Eigen::Vector3d p_W = s_.T_W_B * p_B;
          const double roll = 2.0 * M_PI * (sim::uniform01(rng) - 0.5);
          if (p_B.minCoeff() < 0.05 || std::abs(p_W.x()) > hx - 0.05 || std::abs(p_W.y()) > hy - 0.05 ||
              p_W.z() < 0.05 || p_W.z() > scene_.options.tank.water_level_m - 0.05) {
            continue;
          }
          out.emplace_back(look_at(p_W, s_.T_W_B * kAim_B, roll), static_cast<std::uint32_t>(id * 1000 + out.size()));
        }
        if (distance == distance_m && angle_deg_cell == angle_deg) return out;
        ++id;
      }
    }
    return {};
  }

  vision::FrameDetection detect(const Pose& T_W_C, std::uint32_t seed) {
    const render::ImageView view = renderer_.render(T_W_C, seed);
    cv::Mat gray;
    cv::cvtColor(cv::Mat(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra)), gray,
                 cv::COLOR_BGRA2GRAY);
    return detector_.detect({gray.cols, gray.rows, gray.data, gray.step});
  }

  Pose T_C_B(const Pose& T_W_C) const { return T_W_C.inverse() * s_.T_W_B; }
  const vision::TargetDetector& detector() const { return detector_; }

 private:
  sim::Scenario s_;
  render::RenderScene scene_;
  render::FisheyeRenderer renderer_;
  vision::TargetDetector detector_;
};

TEST(BoardPoseGate, RejectsThePoseTenMillimetresOffAtOnePointTwoMetresAndFortyFiveDegrees) {
  V1Views v1;
  const auto views = v1.cell(1.2, 45.0);
  ASSERT_EQ(views.size(), 1u);  // V1's cell has one view inside the tank
  const vision::FrameDetection f = v1.detect(views[0].first, views[0].second);
  EXPECT_EQ(f.board.rejection, "covariance_bound");
  EXPECT_FALSE(f.board.pose);
  // Without the gate: the pose V1 reported, off by about 10.6 mm / 1.86 deg with a fit
  // RMS under the 1 px reprojection gate; its covariance says 4.8 mm / 0.36 deg.
  vision::BoardPoseOptions ungated = v1.detector().options().board;
  ungated.max_translation_sigma_m = ungated.max_rotation_sigma_deg = 1e9;
  const vision::BoardPoseResult r =
      vision::estimate_board_pose(f.markers, v1.detector().target(), v1.detector().camera(), ungated);
  ASSERT_TRUE(r.pose) << r.rejection;
  EXPECT_LT(r.pose->rms_px, ungated.max_rms_px);
  const PoseError e = pose_error(v1.T_C_B(views[0].first), r.pose->T_C_B);
  EXPECT_GT(e.translation_m, 5e-3);
  EXPECT_GT(e.rotation_rad, 1.0 * M_PI / 180.0);
  EXPECT_FALSE(vision::within_covariance_bound(*r.pose, v1.detector().options().board));
}

// At 0.5 m, frontal (V1's cell 0.5 m / 0 deg, eight views), every pose passes the gate and
// its error lies inside its covariance: the pose NEES xi^T C^-1 xi of a consistent
// covariance is chi-square(6), below its 0.999 quantile (22.5) but once in a thousand.
TEST(BoardPoseGate, KeepsTheFrontalViewsAtHalfAMetreWithTheirErrorInsideTheCovariance) {
  V1Views v1;
  const auto views = v1.cell(0.5, 0.0);
  ASSERT_EQ(views.size(), 8u);
  const double bound = fusion::chi_square_quantile(0.999, 6.0);
  for (const auto& [T_W_C, seed] : views) {
    const vision::FrameDetection f = v1.detect(T_W_C, seed);
    ASSERT_TRUE(f.board.pose) << "seed " << seed << ": " << f.board.rejection;
    const Vector6d xi = se3::log(f.board.pose->T_C_B.inverse() * v1.T_C_B(T_W_C));
    EXPECT_LT(xi.dot(f.board.pose->covariance.ldlt().solve(xi)), bound) << "seed " << seed;
    EXPECT_TRUE(vision::within_covariance_bound(*f.board.pose, v1.detector().options().board));
  }
}

// The bound is on the principal standard deviations: a covariance just inside passes,
// one whose largest translation or rotation axis exceeds its bound does not.
TEST(BoardPoseGate, BoundsThePrincipalStandardDeviations) {
  const vision::BoardPoseOptions o;
  vision::BoardPose p;
  const double t = o.max_translation_sigma_m, r = o.max_rotation_sigma_deg * M_PI / 180.0;
  p.covariance.diagonal() << 0.99 * t * t, 0.5 * t * t, 0.1 * t * t, 0.99 * r * r, 0.2 * r * r, 0.1 * r * r;
  EXPECT_TRUE(vision::within_covariance_bound(p, o));
  // Equal variances with a strong correlation: the principal axis has 0.99 + 0.56 = 1.55 t^2,
  // above the bound t^2.
  p.covariance(0, 1) = p.covariance(1, 0) = 0.8 * 0.7 * t * t;
  p.covariance(1, 1) = 0.99 * t * t;
  EXPECT_FALSE(vision::within_covariance_bound(p, o));
  p.covariance.topLeftCorner<3, 3>() = 0.5 * t * t * Eigen::Matrix3d::Identity();
  p.covariance(5, 5) = 1.01 * r * r;
  EXPECT_FALSE(vision::within_covariance_bound(p, o));
}

}  // namespace
}  // namespace camstick
