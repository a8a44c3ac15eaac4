// Sweep angles against closed forms, and the three visibility tests (field of view,
// facing, occlusion) of the lighthouse model.
#include "sim/lighthouse/sweep_model.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/look_at.h"
#include "sim/random_streams.h"

namespace camstick::sim::lighthouse {
namespace {

world::WorldConfig one_station_above(double pitch_deg) {
  world::WorldConfig w = world::default_world();
  w.base_stations.resize(1);
  world::BaseStationConfig& s = w.base_stations[0];
  s.name = "above";
  s.position_W = {0.0, 0.0, 2.3};
  // Pitched down by pitch_deg toward +y.
  const double p = pitch_deg * M_PI / 180.0;
  s.look_at_W = s.position_W + Eigen::Vector3d(0.0, std::cos(p), -std::sin(p));
  s.T_W_L = look_at(s.position_W, s.look_at_W);
  return w;
}

Pose at(const Eigen::Vector3d& p) {
  Pose T = Pose::Identity();
  T.translation() = p;
  return T;
}

struct Fixture {
  world::Scene scene;
  explicit Fixture(const world::WorldConfig& w) : scene(w, {}, at({-1.5, -1.5, -3.0})) {
    scene.set_stick_pose(at({3.0, 3.0, 0.5}));  // stick and operator far from the rays
  }
};

Constellation one_diode_up() {
  Constellation c;
  c.diodes.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()});
  return c;
}

TEST(SweepModel, DiodeStraightBelowAStationHasTheClosedFormAngles) {
  // Optical axis pitched 45 deg down: the point straight below is 90 - 45 = 45 deg below
  // the axis in the vertical sweep and on the axis (0) in the horizontal one.
  for (const double pitch : {40.0, 45.0, 60.0}) {
    Fixture f(one_station_above(pitch));
    SweepOptions options;
    options.timing_jitter_s = 0.0;
    std::mt19937_64 rng(1);
    std::vector<SweepHit> hits;
    const Pose T_W_H = at({0.0, 0.0, 1.0});
    sweep(f.scene, 0, 0, 0.0, T_W_H, 1, one_diode_up(), options, rng, hits);
    sweep(f.scene, 0, 1, 0.0, T_W_H, 1, one_diode_up(), options, rng, hits);
    ASSERT_EQ(hits.size(), 2u) << pitch;
    EXPECT_NEAR(hits[0].angle_rad, 0.0, 1e-12);
    EXPECT_NEAR(hits[1].angle_rad, (90.0 - pitch) * M_PI / 180.0, 1e-12);
  }
}

TEST(SweepModel, OffAxisPointHasTheClosedFormHorizontalAngle) {
  Fixture f(one_station_above(45.0));
  const world::BaseStationConfig& s = f.scene.config().base_stations[0];
  // A point d along the optical axis and e along L's x: horizontal angle atan(e / d), vertical 0.
  const double d = 1.2, e = 0.4;
  const Eigen::Vector3d p_W = s.T_W_L * Eigen::Vector3d(e, 0.0, d);
  const SweepAngles a = sweep_angles(s.T_W_L.inverse() * p_W);
  EXPECT_NEAR(a.horizontal_rad, std::atan(e / d), 1e-12);
  EXPECT_NEAR(a.vertical_rad, 0.0, 1e-12);
}

TEST(SweepModel, JitterIsTheRotorAngleOfTheTimingError) {
  Fixture f(one_station_above(45.0));
  SweepOptions options;
  options.timing_jitter_s = 1e-6;
  std::mt19937_64 rng(7);
  const Pose T_W_H = at({0.0, 0.0, 1.0});
  const double truth = M_PI / 4;
  const int n = 4000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    std::vector<SweepHit> hits;
    sweep(f.scene, 0, 1, 0.0, T_W_H, 1, one_diode_up(), options, rng, hits);
    ASSERT_EQ(hits.size(), 1u);
    const double e = hits[0].angle_rad - truth;
    sum += e;
    sum2 += e * e;
  }
  const double sigma = 2 * M_PI * 60.0 * 1e-6;
  // Mean within 4 standard errors; the sample std within 4 of its standard error (sigma / sqrt(2n)).
  EXPECT_NEAR(sum / n, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 4 * sigma / std::sqrt(2.0 * n));
}

TEST(SweepModel, DiodeFacingAwayOutsideTheFieldOfViewOrBehindTheOperatorIsNotSeen) {
  Fixture f(one_station_above(45.0));
  const world::BaseStationConfig& s = f.scene.config().base_stations[0];
  const double max_incidence = 80.0 * M_PI / 180.0;
  const Eigen::Vector3d below(0.0, 0.0, 1.0);
  EXPECT_EQ(diode_visibility(f.scene, s, below, Eigen::Vector3d::UnitZ(), max_incidence, std::nullopt),
            Visibility::kSeen);
  EXPECT_EQ(diode_visibility(f.scene, s, below, -Eigen::Vector3d::UnitZ(), max_incidence, std::nullopt),
            Visibility::kFacingAway);
  // Behind the station (y < 0, it looks toward +y) is outside its field of view.
  EXPECT_EQ(diode_visibility(f.scene, s, {0.0, -1.5, 1.0}, Eigen::Vector3d::UnitZ(), max_incidence, std::nullopt),
            Visibility::kOutsideFieldOfView);
  // The operator's head between the diode and the station.
  const Pose T_W_S = at({0.0, 0.0, 1.35});
  f.scene.set_stick_pose(T_W_S);
  const Eigen::Vector3d head = f.scene.operator_pose(T_W_S).head_W;
  const Eigen::Vector3d diode = head - 0.5 * (s.position_W - head);  // the station, the head and the diode in line
  EXPECT_EQ(diode_visibility(f.scene, s, diode, (s.position_W - diode).normalized(), max_incidence, std::nullopt),
            Visibility::kOccluded);
}

TEST(Constellation, FewerThanFourDiodesIsAnInputErrorNamingTheController) {
  const YAML::Node node = YAML::Load("diodes: [[0, 0, 0, 0, 0, 1], [0.05, 0, 0, 1, 0, 0], [0, 0.05, 0, 0, 1, 0]]");
  try {
    parse_constellation(node, "s.yaml", "tracker_noise.constellation", "controller 1");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("controller 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3 diode"), std::string::npos) << e.what();
  }
  EXPECT_EQ(vive_controller_constellation().diodes.size(), 24u);
}

}  // namespace
}  // namespace camstick::sim::lighthouse
