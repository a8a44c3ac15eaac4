// The Bullet scene: rays against the operator's capsules, the tank and the stick,
// checked against the bodies' closed-form geometry.
#include "sim/world/scene.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/se3.h"

namespace camstick::sim::world {
namespace {

StickFrames paper_stick() {
  StickFrames s;
  s.T_S_H1 = se3::from_rt(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), {0, 0.263, 0});
  s.T_S_H2 = se3::from_rt(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), {0, -0.263, 0});
  s.T_S_C = se3::from_rt(Eigen::Matrix3d::Identity(), {0, 0, -0.9});
  return s;
}

Pose stick_at(const Eigen::Vector3d& p_W) {
  Pose T = Pose::Identity();
  T.translation() = p_W;
  return T;
}

TEST(Scene, RayThroughTheOperatorsTorsoIsOccludedAndOneBesideItIsNot) {
  const WorldConfig config = default_world();
  Scene scene(config, paper_stick(), stick_at({-1.5, -1.5, -3.0}));
  const Pose T_W_S = stick_at({0.3, 0.2, 1.35});
  scene.set_stick_pose(T_W_S);
  const Scene::OperatorPose op = scene.operator_pose(T_W_S);
  const double r = config.operator_body.torso_radius_m;
  // A horizontal ray along y at hip height + 0.1 m, where no arm reaches (the arms run from
  // the shoulders down to the grips, at least an arm radius above this height).
  const double z = config.operator_body.hip_height_m + 0.1;
  const double y0 = op.hip_W.y() - 0.4, y1 = op.hip_W.y() + 1.0;
  for (const double dx : {0.0, 0.5 * r, r - 0.01}) {
    const auto hit = scene.first_hit({op.hip_W.x() + dx, y0, z}, {op.hip_W.x() + dx, y1, z});
    ASSERT_TRUE(hit.has_value()) << "dx " << dx;
    EXPECT_EQ(scene.world().name(*hit), "operator_torso");
  }
  // Beside the capsule by 1 cm: free (Bullet's capsule has no margin beyond its radius).
  EXPECT_TRUE(scene.clear_line({op.hip_W.x() + r + 0.01, y0, z}, {op.hip_W.x() + r + 0.01, y1, z}));
  EXPECT_TRUE(scene.clear_line({op.hip_W.x() - r - 0.01, y0, z}, {op.hip_W.x() - r - 0.01, y1, z}));
}

TEST(Scene, OperatorWalksWithTheStickAndTheArmsEndAtTheGrips) {
  const WorldConfig config = default_world();
  Scene scene(config, paper_stick(), stick_at({-1.5, -1.5, -3.0}));
  for (const double x : {-0.5, 0.0, 0.6}) {
    const Pose T_W_S = stick_at({x, -0.3, 1.35});
    scene.set_stick_pose(T_W_S);
    const Scene::OperatorPose op = scene.operator_pose(T_W_S);
    EXPECT_DOUBLE_EQ(op.hip_W.x(), x);
    ASSERT_EQ(op.arms_W.size(), 2u);
    // A ray through an arm's midpoint, perpendicular to it, is blocked by that arm.
    const Eigen::Vector3d mid = 0.5 * (op.arms_W[0].first + op.arms_W[0].second);
    const Eigen::Vector3d along = (op.arms_W[0].second - op.arms_W[0].first).normalized();
    const Eigen::Vector3d across = along.cross(Eigen::Vector3d::UnitZ()).normalized();
    const auto hit = scene.first_hit(mid - 0.3 * across, mid + 0.3 * across);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(scene.world().name(*hit), "operator_arm_left");
  }
}

TEST(Scene, TankWallBlocksAHorizontalRayBelowTheRimAndNotAboveIt) {
  const WorldConfig config = default_world();
  Scene scene(config, paper_stick(), stick_at({-1.5, -1.5, -3.0}));
  scene.set_stick_pose(stick_at({0.0, 0.0, 5.0}));  // the stick and the operator out of the way
  const double depth = config.tank.size_m.z(), rim_top = depth + config.tank.rim_height_m;
  // Along x through the tank's end walls at y = 0.
  EXPECT_FALSE(scene.clear_line({-2.0, 0.0, depth - 0.05}, {0.0, 0.0, depth - 0.05}));
  EXPECT_FALSE(scene.clear_line({-2.0, 0.0, depth + 0.01}, {0.0, 0.0, depth + 0.01}));  // the rim
  EXPECT_TRUE(scene.clear_line({-2.0, 0.0, rim_top + 0.01}, {0.0, 0.0, rim_top + 0.01}));
}

TEST(WorldConfig, UnknownBodyIsAnInputErrorNamingIt) {
  const YAML::Node node = YAML::Load("tank: {size_m: [2.2, 1, 0.8], center_W: [0, 0], wall_thickness_m: 0.02, "
                                     "rim_width_m: 0.05, rim_height_m: 0.03}\n"
                                     "table: {size_m: [1, 1, 1]}\n"
                                     "base_stations: [{name: a, position_W: [0, -2, 2.3], look_at_W: [0, 0, 1], "
                                     "fov_deg: [150, 110]}]\n");
  try {
    parse_world(node, "scene.yaml", "world");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown body 'world.table'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.yaml:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace camstick::sim::world
