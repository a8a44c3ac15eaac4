#include "sim/motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/so3.h"
#include "tests/support/scenario_text.h"

namespace camstick::sim {
namespace {

Scenario load(const std::string& file) {
  return parse_scenario(testing::scenario_text(file), file);
}

TEST(Motion, SquareRunsAtThePapersSpeedOnItsEdges) {
  const Scenario s = load("paper_square.yaml");
  const auto motion = make_motion(s, 1);
  // speed_m_s is the mean speed, as the paper's 56.8 mm/s is. Over ten laps a partial
  // lap moves the mean by at most (corner slow-down 2.6 %) / 10; allow 0.5 %.
  EXPECT_NEAR(mean_speed(*motion, 10 * 4.0 / 0.0568), 0.0568, 0.005 * 0.0568);
  // The corners are slower, so the straight edges run a little faster, at one constant
  // speed (four collinear equally spaced control points): mid-edge equals quarter-edge.
  const double lap_s = 4.0 / 0.0568;
  const double v_mid = kinematics(*motion, lap_s / 8.0).v_W.norm();
  EXPECT_GT(v_mid, 0.0568);
  EXPECT_LT(v_mid, 1.05 * 0.0568);
  EXPECT_NEAR(kinematics(*motion, lap_s / 8.0 * 0.8).v_W.norm(), v_mid, 1e-9);
  // Edge about 1 m: the path spans [-0.5, 0.5] in x and y, up to the corner rounding.
  double x_min = 1e9, x_max = -1e9;
  for (double t = 0; t < 75; t += 0.05) {
    const double x = motion->T_W_S(t).translation().x();
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
  }
  EXPECT_NEAR(x_max - x_min, 1.0, 0.05);
}

TEST(Motion, VelocityAndAccelerationAreContinuousAcrossKnots) {
  for (const char* file : {"paper_square.yaml", "paper_handeye.yaml"}) {
    const Scenario s = load(file);
    const auto motion = make_motion(s, 1);
    // The square's knots are every 0.1 m / 0.0568 m/s = 1.76 s; probe a dense grid so
    // that knots are straddled. A C1-only path would jump by v^2/r ~ 0.03 m/s^2 at the
    // corners; continuity here is at the level of the 5-point stencil's error (1e-5).
    double max_jump = 0.0;
    for (double t = 0.01; t < 30.0; t += 0.0137) {
      const Kinematics a = kinematics(*motion, t - 1e-4), b = kinematics(*motion, t + 1e-4);
      max_jump = std::max(max_jump, (a.a_W - b.a_W).norm());
      EXPECT_LT((a.v_W - b.v_W).norm(), 1e-4) << file << " t=" << t;
    }
    EXPECT_LT(max_jump, 1e-3) << file;
  }
}

TEST(Motion, KinematicsIntegrateToThePoses) {
  const Scenario s = load("paper_square.yaml");
  const auto motion = make_motion(s, 1);
  const Pose T_S_C = s.stick.T_S_C;
  // Trapezoidal integration over 1 ms of v and omega must reproduce the pose change to
  // O(dt^3) ~ 1e-9 relative.
  for (double t = 1.0; t < 60.0; t += 3.1) {
    const double dt = 1e-3;
    const Kinematics k0 = kinematics(*motion, t, T_S_C), k1 = kinematics(*motion, t + dt, T_S_C);
    const Eigen::Vector3d dp = 0.5 * (k0.v_W + k1.v_W) * dt;
    EXPECT_LT((k1.T_W_F.translation() - k0.T_W_F.translation() - dp).norm(), 1e-10);
    const Eigen::Vector3d dphi = so3::log(k0.T_W_F.linear().transpose() * k1.T_W_F.linear());
    EXPECT_LT((dphi - 0.5 * (k0.omega_F + k1.omega_F) * dt).norm(), 1e-9);
    EXPECT_LT((k1.v_W - k0.v_W - 0.5 * (k0.a_W + k1.a_W) * dt).norm(), 1e-8);
  }
}

TEST(Motion, SquareRotatesAboutAllThreeAxes) {
  const Scenario s = load("paper_square.yaml");
  const auto motion = make_motion(s, 1);
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (double t = 0; t < 120; t += 0.1) peak = peak.cwiseMax(kinematics(*motion, t).omega_F.cwiseAbs());
  // Amplitudes 5, 5, 10 deg with periods 23, 29, 37 s: peak rates near 2 pi A / P.
  EXPECT_GT(peak.minCoeff(), 0.5 * 2 * M_PI * (5.0 * M_PI / 180) / 37.0);
}

TEST(Motion, HandEyeMotionKeepsTheTargetAtRangeWhileRotatingAboutThreeAxes) {
  const Scenario s = load("paper_handeye.yaml");
  const auto motion = make_motion(s, 1);
  const Eigen::Vector3d target_W = s.T_W_B * Eigen::Vector3d(0.06, 0.06, 0.06);
  Eigen::Vector3d min_rotation = Eigen::Vector3d::Constant(1e9), max_rotation = -min_rotation;
  const Eigen::Matrix3d R0 = (motion->T_W_S(0) * s.stick.T_S_C).linear();
  for (double t = 0; t < 140; t += 0.13) {
    const Pose T_W_C = motion->T_W_S(t) * s.stick.T_S_C;
    const Eigen::Vector3d p_C = T_W_C.inverse() * target_W;
    EXPECT_GE(p_C.norm(), 0.4 - 1e-9);
    EXPECT_LE(p_C.norm(), 0.8 + 1e-9);
    EXPECT_NEAR(p_C.normalized().z(), 1.0, 1e-9) << "the camera looks at the target";
    const Eigen::Vector3d phi = so3::log(R0.transpose() * T_W_C.linear());
    min_rotation = min_rotation.cwiseMin(phi);
    max_rotation = max_rotation.cwiseMax(phi);
  }
  // +-20 deg of azimuth, elevation and roll: each camera axis sweeps more than 20 deg.
  EXPECT_GT((max_rotation - min_rotation).minCoeff() * 180 / M_PI, 20.0);
}

}  // namespace
}  // namespace camstick::sim

namespace camstick::sim {
namespace {

TEST(Motion, UnderwaterSurveysStayInTheirBoxesAtTheirSpeed) {
  {
    const Scenario s = load("underwater_lawnmower.yaml");
    const auto motion = make_motion(s, 1);
    for (double t = 0; t < 400; t += 0.25) {
      const Eigen::Vector3d p = motion->T_W_S(t).translation();
      // A B-spline stays in the convex hull of its control points: the lanes' box.
      EXPECT_GE(p.x(), -0.8 - 1e-9);
      EXPECT_LE(p.x(), 0.8 + 1e-9);
      EXPECT_GE(p.y(), -0.3 - 1e-9);
      EXPECT_LE(p.y(), 0.3 + 1e-9);
      EXPECT_NEAR(p.z(), 1.25, 1e-9);
    }
    // One full there-and-back takes 2 x (5 lanes x 1.6 m + 4 x 0.15 m) / 0.0568 m/s = 303 s.
    EXPECT_NEAR(mean_speed(*motion, 2 * 8.6 / 0.0568), 0.0568, 0.005 * 0.0568);
  }
  {
    const Scenario s = load("underwater_free_scan.yaml");
    const auto a = make_motion(s, 1), b = make_motion(s, 2);
    for (double t = 0; t < 260; t += 0.5) {
      const Eigen::Vector3d p = a->T_W_S(t).translation() - Eigen::Vector3d(0, 0, 1.3);
      EXPECT_LE(std::abs(p.x()), 0.6 + 1e-12);
      EXPECT_LE(std::abs(p.y()), 0.25 + 1e-12);
      EXPECT_LE(std::abs(p.z()), 0.12 + 1e-12);
    }
    // The scan is drawn from the dataset seed: two datasets move differently.
    EXPECT_GT((a->T_W_S(50).translation() - b->T_W_S(50).translation()).norm(), 1e-3);
  }
}

TEST(Motion, GridKinematicsIsKinematicsAtTheGridStamps) {
  for (const char* file : {"paper_square.yaml", "paper_handeye.yaml"}) {
    const Scenario s = load(file);
    const auto motion = make_motion(s, 1);
    // Rates whose stencil step is kinematics()' 1 ms (m = 1, 4, 10 steps per period): the
    // two differ by rounding only. The stencil times differ by an ulp of t (< 1e-14 s below
    // 60 s), which moves a point by dp < 0.1 m/s * 1e-14 s + 2.2e-16 * 1 m ~ 1e-15 m; the
    // stencils' weights turn that into 1.5 dp / h in v, 5.3 dp / h^2 in a (and alike for
    // the rotation), bounded here with a factor of 10.
    const double dp = 1e-15, h = 1e-3;
    for (const double rate_hz : {1000.0, 250.0, 100.0}) {
      GridKinematics grid(*motion, rate_hz, s.stick.T_S_C);
      const long last = static_cast<long>(60.0 * rate_hz);
      // Consecutive stamps first (shared stencil points), then jumps (no sharing).
      for (long k = 0; k <= last; k += k < 3000 ? 1 : 37) {
        const double t = static_cast<double>(k) / rate_hz;
        const Kinematics a = grid.at(k), b = kinematics(*motion, t, s.stick.T_S_C);
        ASSERT_TRUE(a.T_W_F.isApprox(b.T_W_F, 1e-15)) << file << " " << rate_hz << " Hz, t=" << t;
        ASSERT_LT((a.v_W - b.v_W).norm(), 10 * 1.5 * dp / h) << file << " " << rate_hz << " Hz, t=" << t;
        ASSERT_LT((a.a_W - b.a_W).norm(), 10 * 5.3 * dp / (h * h)) << file << " " << rate_hz << " Hz, t=" << t;
        ASSERT_LT((a.omega_F - b.omega_F).norm(), 10 * 1.5 * dp / h) << file << " " << rate_hz << " Hz, t=" << t;
        ASSERT_LT((a.alpha_F - b.alpha_F).norm(), 10 * 2.8 * dp / (h * h)) << file << " " << rate_hz << " Hz, t=" << t;
      }
    }
    // 90 Hz (a tracking rate of the fusion_timing sweep): h = 1 / 1080 s, not 1 ms, so the
    // two differ by the stencils' truncation errors, each below kinematics()' stated 1e-9 m/s.
    GridKinematics grid(*motion, 90.0, s.stick.T_S_C);
    for (long k = 0; k <= 90 * 60; ++k) {
      const double t = static_cast<double>(k) / 90.0;
      const Kinematics a = grid.at(k), b = kinematics(*motion, t, s.stick.T_S_C);
      ASSERT_LT((a.v_W - b.v_W).norm(), 2e-9) << file << " 90 Hz, t=" << t;
    }
  }
}

}  // namespace
}  // namespace camstick::sim
