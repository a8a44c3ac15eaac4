#include "sim/world/world_config.h"
#include "core/units.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "core/errors.h"
#include "core/geometry/look_at.h"
#include "core/io/yaml_map.h"

namespace camstick::sim::world {
namespace {

constexpr double kDeg = units::kRadPerDeg;

BaseStationConfig make_station(const std::string& name, const Eigen::Vector3d& position_W,
                               const Eigen::Vector3d& look_at_W, double h_fov_deg, double v_fov_deg) {
  BaseStationConfig s;
  s.name = name;
  s.position_W = position_W;
  s.look_at_W = look_at_W;
  s.horizontal_fov_rad = h_fov_deg * kDeg;
  s.vertical_fov_rad = v_fov_deg * kDeg;
  s.T_W_L = look_at(position_W, look_at_W);
  return s;
}

void read_tank(io::YamlMap m, TankConfig& tank) {
  const auto size = m.numbers("size_m", 3, 0.1, 20.0);
  tank.size_m = Eigen::Vector3d(size[0], size[1], size[2]);
  const auto center = m.numbers("center_W", 2, -100.0, 100.0);
  tank.center_W = Eigen::Vector2d(center[0], center[1]);
  tank.wall_thickness_m = m.number("wall_thickness_m", 1e-3, 1.0);
  tank.rim_width_m = m.number("rim_width_m", 0.0, 1.0);
  tank.rim_height_m = m.number("rim_height_m", 0.0, 1.0);
  m.finish();
}

void read_stick(io::YamlMap m, StickBodyConfig& stick) {
  stick.pole_radius_m = m.number("pole_radius_m", 1e-3, 0.5);
  stick.crossbar_radius_m = m.number("crossbar_radius_m", 1e-3, 0.5);
  stick.controller_radius_m = m.number("controller_radius_m", 1e-3, 0.5);
  stick.controller_length_m = m.number("controller_length_m", 1e-3, 1.0);
  stick.housing_radius_m = m.number("housing_radius_m", 1e-3, 1.0);
  stick.housing_length_m = m.number("housing_length_m", 1e-3, 2.0);
  m.finish();
}

void read_target(io::YamlMap m, TargetBodyConfig& target) {
  target.plate_size_m = m.number("plate_size_m", 1e-3, 2.0);
  target.plate_thickness_m = m.number("plate_thickness_m", 1e-4, 0.5);
  m.finish();
}

void read_operator(io::YamlMap m, OperatorConfig& op) {
  op.walk_line_y_m = m.number("walk_line_y_m", -100.0, 100.0);
  op.facing_sign = m.choice("facing", {"-y", "+y"}) == "-y" ? -1.0 : 1.0;
  op.hip_height_m = m.number("hip_height_m", 0.1, 3.0);
  op.shoulder_height_m = m.number("shoulder_height_m", 0.2, 3.0);
  if (!(op.shoulder_height_m > op.hip_height_m)) {
    m.fail("shoulder_height_m", fmt::format("{}", op.shoulder_height_m), "above hip_height_m");
  }
  op.shoulder_width_m = m.number("shoulder_width_m", 0.0, 2.0);
  op.torso_radius_m = m.number("torso_radius_m", 0.01, 1.0);
  op.head_radius_m = m.number("head_radius_m", 0.01, 1.0);
  op.arm_radius_m = m.number("arm_radius_m", 0.005, 0.5);
  op.grips_S.clear();
  const YAML::Node grips = m.raw("grips_S");
  if (!grips.IsSequence() || grips.size() < 1 || grips.size() > 2) {
    m.fail("grips_S", "not a list of one or two points", "[[x, y, z], ...] in S (m)");
  }
  for (const auto& g : grips) {
    if (!g.IsSequence() || g.size() != 3) m.fail("grips_S", "an entry that is not [x, y, z]", "[x, y, z] (m)");
    op.grips_S.emplace_back(g[0].as<double>(), g[1].as<double>(), g[2].as<double>());
  }
  m.finish();
}

BaseStationConfig read_station(io::YamlMap& m) {
  const std::string name = m.string("name");
  const Eigen::Vector3d position = m.vector3("position_W");
  const Eigen::Vector3d target = m.vector3("look_at_W");
  const auto fov = m.numbers("fov_deg", 2, 1.0, 179.0);
  const Eigen::Vector3d view = target - position;
  if (view.norm() < 1e-6 || std::abs(view.normalized().z()) > 0.999) {
    m.fail("look_at_W", "a point straight above or below position_W (or on it)",
           "a view direction that is not vertical");
  }
  m.finish();
  return make_station(name, position, target, fov[0], fov[1]);
}

}  // namespace

WorldConfig default_world() {
  WorldConfig w;
  // 4.2 m apart on the far long side (y < 0) of the tank, the operator on the near side.
  w.base_stations.push_back(make_station("lighthouse_1", {-2.1, -1.6, 2.3}, {0.0, 0.0, 1.0}, 150.0, 110.0));
  w.base_stations.push_back(make_station("lighthouse_2", {2.1, -1.6, 2.3}, {0.0, 0.0, 1.0}, 150.0, 110.0));
  return w;
}

WorldConfig parse_world(const YAML::Node& node, const std::string& file, const std::string& prefix) {
  io::YamlMap m(node, file, prefix);
  static const std::set<std::string> kBodies = {"tank", "stick", "target", "operator", "base_stations", "covers"};
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (!kBodies.count(key)) {
      throw InputError(fmt::format("{}:{}: unknown body '{}.{}' (expected one of: {})", file,
                                   entry.first.Mark().line + 1, prefix, key, fmt::join(kBodies, ", ")));
    }
  }
  WorldConfig w;
  if (m.has("tank")) read_tank(m.map("tank"), w.tank);
  if (m.has("stick")) read_stick(m.map("stick"), w.stick);
  if (m.has("target")) read_target(m.map("target"), w.target);
  if (m.has("operator")) read_operator(m.map("operator"), w.operator_body);
  std::set<std::string> names;
  for (io::YamlMap& station : m.maps("base_stations")) {
    w.base_stations.push_back(read_station(station));
    if (!names.insert(w.base_stations.back().name).second) {
      throw InputError(fmt::format("{}: base station name '{}' appears twice in '{}.base_stations'", file,
                                   w.base_stations.back().name, prefix));
    }
  }
  if (m.has("covers")) {
    for (io::YamlMap& c : m.maps("covers")) {
      CoverConfig cover;
      cover.controller = static_cast<int>(c.integer("controller", 1, 2));
      cover.from_s = c.number("from_s", 0.0, 1e6);
      cover.to_s = c.number("to_s", cover.from_s, 1e6);
      cover.radius_m = c.number_or("radius_m", cover.radius_m, 0.01, 1.0);
      c.finish();
      w.covers.push_back(cover);
    }
  }
  if (w.base_stations.empty()) m.fail("base_stations", "an empty list", "at least one base station");
  m.finish();
  return w;
}

}  // namespace camstick::sim::world
