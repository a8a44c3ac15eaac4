#include "sim/world/scene.h"

namespace camstick::sim::world {
namespace {

Pose translation(const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.translation() = t;
  return T;
}

/// The controller's head: a cylinder along H's z, its top face at H's origin.
Pose controller_body_pose(const Pose& T_W_H, double length_m) {
  return T_W_H * translation({0.0, 0.0, -0.5 * length_m});
}

}  // namespace

Scene::Scene(const WorldConfig& config, const StickFrames& stick, const Pose& T_W_B) : config_(config), stick_(stick) {
  const TankConfig& tank = config.tank;
  const double lx = tank.size_m.x(), ly = tank.size_m.y(), depth = tank.size_m.z(), wall = tank.wall_thickness_m;
  const Eigen::Vector3d c(tank.center_W.x(), tank.center_W.y(), 0.0);
  world_.add_box("tank_floor", translation(c + Eigen::Vector3d(0, 0, -0.5 * wall)),
                 {0.5 * lx + wall, 0.5 * ly + wall, 0.5 * wall});
  for (const double side : {-1.0, 1.0}) {
    world_.add_box("tank_wall_x", translation(c + Eigen::Vector3d(side * (0.5 * lx + 0.5 * wall), 0, 0.5 * depth)),
                   {0.5 * wall, 0.5 * ly + wall, 0.5 * depth});
    world_.add_box("tank_wall_y", translation(c + Eigen::Vector3d(0, side * (0.5 * ly + 0.5 * wall), 0.5 * depth)),
                   {0.5 * lx + wall, 0.5 * wall, 0.5 * depth});
    if (tank.rim_width_m > 0.0 && tank.rim_height_m > 0.0) {
      const double rim = tank.rim_width_m, h = tank.rim_height_m;
      world_.add_box(
          "tank_rim_x",
          translation(c + Eigen::Vector3d(side * (0.5 * lx + wall + 0.5 * rim - 0.5 * wall), 0, depth + 0.5 * h)),
          {0.5 * (rim + wall), 0.5 * ly + wall + rim, 0.5 * h});
      world_.add_box(
          "tank_rim_y",
          translation(c + Eigen::Vector3d(0, side * (0.5 * ly + wall + 0.5 * rim - 0.5 * wall), depth + 0.5 * h)),
          {0.5 * lx + wall + rim, 0.5 * (rim + wall), 0.5 * h});
    }
  }
  // The target's three plates on the inside faces of its corner (B's xy, yz, zx planes).
  const double plate = config.target.plate_size_m, thick = config.target.plate_thickness_m;
  world_.add_box("target_plate_xy", T_W_B * translation({0.5 * plate, 0.5 * plate, -0.5 * thick}),
                 {0.5 * plate, 0.5 * plate, 0.5 * thick});
  world_.add_box("target_plate_yz", T_W_B * translation({-0.5 * thick, 0.5 * plate, 0.5 * plate}),
                 {0.5 * thick, 0.5 * plate, 0.5 * plate});
  world_.add_box("target_plate_zx", T_W_B * translation({0.5 * plate, -0.5 * thick, 0.5 * plate}),
                 {0.5 * plate, 0.5 * thick, 0.5 * plate});
  for (const BaseStationConfig& station : config.base_stations) {
    // The housing sits behind the emitter, so a ray ending at the emitter does not meet it.
    world_.add_box("base_station_" + station.name, station.T_W_L * translation({0, 0, -0.05}), {0.04, 0.04, 0.04});
  }

  const StickBodyConfig& body = config.stick;
  const Pose T_W_S = Pose::Identity();
  pole_ = world_.add_capsule("stick_pole", Eigen::Vector3d::Zero(), stick.T_S_C.translation(), body.pole_radius_m);
  crossbar_ = world_.add_capsule("stick_crossbar", stick.T_S_H1.translation(), stick.T_S_H2.translation(),
                                 body.crossbar_radius_m);
  controller_[0] =
      world_.add_cylinder("controller_1", controller_body_pose(T_W_S * stick.T_S_H1, body.controller_length_m),
                          body.controller_radius_m, body.controller_length_m);
  controller_[1] =
      world_.add_cylinder("controller_2", controller_body_pose(T_W_S * stick.T_S_H2, body.controller_length_m),
                          body.controller_radius_m, body.controller_length_m);
  housing_ = world_.add_cylinder("camera_housing", stick.T_S_C, body.housing_radius_m, body.housing_length_m);
  const OperatorPose op = operator_pose(T_W_S);
  torso_ = world_.add_capsule("operator_torso", op.hip_W, op.neck_W, config.operator_body.torso_radius_m);
  head_ = world_.add_capsule("operator_head", op.head_W, op.head_W + Eigen::Vector3d(0, 0, 1e-3),
                             config.operator_body.head_radius_m);
  for (size_t k = 0; k < op.arms_W.size(); ++k) {
    arms_.push_back(world_.add_capsule(k == 0 ? "operator_arm_left" : "operator_arm_right", op.arms_W[k].first,
                                       op.arms_W[k].second, config.operator_body.arm_radius_m));
  }
  for (size_t k = 0; k < config.covers.size(); ++k) {
    covers_.push_back(
        world_.add_capsule("operator_hand_cover", {0, 0, -100.0}, {0, 0, -100.0 + 1e-3}, config.covers[k].radius_m));
  }
  set_stick_pose(T_W_S);
}

Scene::OperatorPose Scene::operator_pose(const Pose& T_W_S) const {
  const OperatorConfig& c = config_.operator_body;
  const double x = T_W_S.translation().x();
  OperatorPose p;
  // The torso capsule ends a radius below the shoulders so the shoulders sit on its cap.
  p.hip_W = {x, c.walk_line_y_m, c.hip_height_m};
  p.neck_W = {x, c.walk_line_y_m, std::max(c.hip_height_m + 1e-3, c.shoulder_height_m - 0.5 * c.torso_radius_m)};
  p.head_W = {x, c.walk_line_y_m, c.shoulder_height_m + 0.08 + c.head_radius_m};
  // Facing the tank, the operator's left hand is at +x when facing -y.
  for (size_t k = 0; k < c.grips_S.size() && k < 2; ++k) {
    const double side = (k == 0 ? 1.0 : -1.0) * -c.facing_sign;
    const Eigen::Vector3d shoulder(x + side * 0.5 * c.shoulder_width_m, c.walk_line_y_m, c.shoulder_height_m);
    p.arms_W.emplace_back(shoulder, T_W_S * c.grips_S[k]);
  }
  if (c.grips_S.size() == 1) {
    const Eigen::Vector3d shoulder(x - 0.5 * c.shoulder_width_m * -c.facing_sign, c.walk_line_y_m, c.shoulder_height_m);
    p.arms_W.emplace_back(shoulder, T_W_S * c.grips_S[0]);
  }
  return p;
}

void Scene::set_stick_pose(const Pose& T_W_S, double t_s) {
  const double length = config_.stick.controller_length_m;
  world_.set_segment(pole_, T_W_S.translation(), T_W_S * stick_.T_S_C.translation());
  world_.set_segment(crossbar_, T_W_S * stick_.T_S_H1.translation(), T_W_S * stick_.T_S_H2.translation());
  world_.set_pose(controller_[0], controller_body_pose(T_W_S * stick_.T_S_H1, length));
  world_.set_pose(controller_[1], controller_body_pose(T_W_S * stick_.T_S_H2, length));
  world_.set_pose(housing_, T_W_S * stick_.T_S_C);
  const OperatorPose op = operator_pose(T_W_S);
  world_.set_segment(torso_, op.hip_W, op.neck_W);
  world_.set_segment(head_, op.head_W, op.head_W + Eigen::Vector3d(0, 0, 1e-3));
  for (size_t k = 0; k < arms_.size(); ++k) world_.set_segment(arms_[k], op.arms_W[k].first, op.arms_W[k].second);
  for (size_t k = 0; k < covers_.size(); ++k) {
    const CoverConfig& c = config_.covers[k];
    const bool on = t_s >= c.from_s && t_s < c.to_s;
    const Eigen::Vector3d at =
        on ? Eigen::Vector3d(T_W_S * (c.controller == 1 ? stick_.T_S_H1 : stick_.T_S_H2).translation())
           : Eigen::Vector3d(0.0, 0.0, -100.0);
    world_.set_segment(covers_[k], at, at + Eigen::Vector3d(0, 0, 1e-3));
  }
}

}  // namespace camstick::sim::world
