#pragma once
/// The scene of the tracker simulation, as the scenario's `world:` section states it
/// (read strictly: a key that is not one of the bodies below is an InputError naming
/// it). All lengths in metres, angles in degrees in the file and radians here; the
/// world W has z up and its floor at z = 0 (the tank stands on the floor).
///   tank:      {size_m: [2.2, 1.0, 0.8], center_W: [x, y] (floor centre), wall_thickness_m, rim_width_m, rim_height_m}
///   stick:     {pole_radius_m, crossbar_radius_m, controller_radius_m, controller_length_m,
///               housing_radius_m, housing_length_m}   (the geometry of H1, H2, C comes from `stick:`)
///   target:    {plate_size_m, plate_thickness_m}     (at the scenario's T_W_B)
///   operator:  {walk_line_y_m, facing: -y|+y, shoulder_height_m, shoulder_width_m, torso_radius_m,
///               hip_height_m, head_radius_m, arm_radius_m, grips_S: [[x,y,z], [x,y,z]]}
///   base_stations: [{name, position_W: [x,y,z], look_at_W: [x,y,z], fov_deg: [150, 110]}, ...]
///   covers:    [{controller: 1|2, from_s, to_s, radius_m}, ...]  (optional: the operator's
///               free hand, a sphere over that controller's head during [from_s, to_s))
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/geometry/types.h"

namespace camstick::sim::world {

struct TankConfig {
  Eigen::Vector3d size_m{2.2, 1.0, 0.8};  ///< inner length (x), width (y), depth (z)
  Eigen::Vector2d center_W{0.0, 0.0};     ///< floor centre (x, y)
  double wall_thickness_m = 0.02;
  double rim_width_m = 0.05;   ///< the lip around the top, outward of the walls
  double rim_height_m = 0.03;
};

struct StickBodyConfig {
  double pole_radius_m = 0.015;
  double crossbar_radius_m = 0.012;
  double controller_radius_m = 0.05;   ///< the controller's head (ring) as a cylinder
  double controller_length_m = 0.10;   ///< along the controller's z axis, below its origin
  double housing_radius_m = 0.08;      ///< camera housing, a cylinder along the optical axis
  double housing_length_m = 0.25;
};

struct TargetBodyConfig {
  double plate_size_m = 0.15;
  double plate_thickness_m = 0.005;
};

/// The operator walks along the tank's long side (a line of constant y) following the
/// stick's x, upright, facing the tank, and holds the pole with both hands.
struct OperatorConfig {
  double walk_line_y_m = 1.05;  ///< torso clear of controller 1 at the square's near edge (m)
  double facing_sign = -1.0;  ///< the operator looks toward -y (facing: -y) or +y
  double hip_height_m = 0.95, shoulder_height_m = 1.45, shoulder_width_m = 0.40;
  double torso_radius_m = 0.17, head_radius_m = 0.11, arm_radius_m = 0.05;
  std::vector<Eigen::Vector3d> grips_S{{0.0, 0.0, -0.15}, {0.0, 0.0, -0.35}};  ///< hands on the pole, in S
};

struct BaseStationConfig {
  std::string name;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d look_at_W = Eigen::Vector3d::Zero();
  double horizontal_fov_rad = 0.0, vertical_fov_rad = 0.0;  ///< full opening angles
  Pose T_W_L = Pose::Identity();  ///< L: x right, y down, z along the optical axis (look_at)
};

/// A hand over a controller for a time interval (a scripted, geometric occlusion).
struct CoverConfig {
  int controller = 1;
  double from_s = 0.0, to_s = 0.0;  ///< s
  double radius_m = 0.09;
};

struct WorldConfig {
  TankConfig tank;
  StickBodyConfig stick;
  TargetBodyConfig target;
  OperatorConfig operator_body;
  std::vector<BaseStationConfig> base_stations;
  std::vector<CoverConfig> covers;
};

/// Parses the `world:` section (`node` the mapping, `file` and `prefix` for messages).
WorldConfig parse_world(const YAML::Node& node, const std::string& file, const std::string& prefix);

/// The paper's layout when a scenario has no `world:` section: the tank of the paper,
/// the two stations 2.3 m above the floor and 4.2 m apart on the far long side, looking
/// at the tank's centre 1 m above the floor, so the operator is behind the stick.
WorldConfig default_world();

}  // namespace camstick::sim::world
