#include "render/render_options.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/io/yaml_map.h"

namespace camstick::render {
namespace {

Eigen::Vector3d rgb(io::YamlMap& m, const std::string& key, const Eigen::Vector3d& fallback, double max) {
  if (!m.has(key)) return fallback;
  const auto v = m.numbers(key, 3, 0.0, max);
  return {v[0], v[1], v[2]};
}

void read_water(io::YamlMap m, WaterOptions& water) {
  water = water_preset(m.string_or("preset", "air"), m.where("preset"));
  water.attenuation_per_m = rgb(m, "attenuation_per_m", water.attenuation_per_m, 100.0);
  water.scattering_per_m = rgb(m, "scattering_per_m", water.scattering_per_m, 100.0);
  water.downwelling_per_m = rgb(m, "downwelling_per_m", water.downwelling_per_m, 100.0);
  water.phase_g = m.number_or("phase_g", water.phase_g, -0.99, 0.99);
  for (int c = 0; c < 3; ++c) {
    if (water.scattering_per_m[c] > water.attenuation_per_m[c] + 1e-12) {
      m.fail("scattering_per_m", fmt::format("{} in channel {}", water.scattering_per_m[c], c),
             fmt::format("at most the attenuation {} (c = absorption + scattering)", water.attenuation_per_m[c]));
    }
  }
  m.finish();
}

}  // namespace

WaterOptions water_preset(const std::string& name, const std::string& context) {
  WaterOptions w;
  w.preset = name;
  if (name == "air") return w;
  if (name == "clear") {
    // Clear fresh water: pure-water absorption at about 650, 550 and 450 nm
    // (0.35, 0.05, 0.01 1/m; Pope and Fry 1997) plus weak particle scattering.
    w.scattering_per_m = Eigen::Vector3d::Constant(0.05);
    w.attenuation_per_m = Eigen::Vector3d(0.35, 0.05, 0.01) + w.scattering_per_m;
    w.downwelling_per_m = w.attenuation_per_m;
    w.phase_g = 0.9;
    return w;
  }
  if (name == "dyed_scattering") {
    // The paper's tank: dye for a sea-water-like attenuation (red lost first, green
    // kept best) and Maaloxan as a strong, forward-peaked scatterer. The paper gives no
    // coefficients; these are a choice of the order of coastal water (Jerlov 1C-3C).
    w.scattering_per_m = Eigen::Vector3d(0.70, 0.75, 0.80);
    w.attenuation_per_m = Eigen::Vector3d(1.60, 0.90, 1.10);
    w.downwelling_per_m = Eigen::Vector3d(1.30, 0.60, 0.80);
    w.phase_g = 0.85;
    return w;
  }
  throw InputError(fmt::format("{} is '{}' (expected one of air, clear, dyed_scattering)", context, name));
}

RenderOptions read_render_options(const YAML::Node& node, const std::string& file) {
  RenderOptions o;
  if (!node || node.IsNull()) return o;
  io::YamlMap m(node, file, "render");
  o.supersampling = static_cast<int>(m.integer_or("supersampling", o.supersampling, 1, 8));
  if (m.has("water")) read_water(m.map("water"), o.water);
  if (m.has("sun")) {
    io::YamlMap sun = m.map("sun");
    o.sun.enabled = sun.boolean_or("enabled", true);
    o.sun.irradiance = rgb(sun, "irradiance", o.sun.irradiance, 1e6);
    sun.finish();
  } else if (m.has("lights")) {
    o.sun.enabled = false;  // a scene with its own lights and no `sun:` is lit by them alone
  }
  if (m.has("lights")) {
    for (io::YamlMap light : m.maps("lights")) {
      LightOptions l;
      l.T_C_L = light.pose("T_C_L");
      l.intensity = rgb(light, "intensity", l.intensity, 1e6);
      l.beam_half_angle_deg = light.number_or("beam_half_angle_deg", l.beam_half_angle_deg, 1.0, 89.0);
      light.finish();
      o.lights.push_back(l);
    }
    if (o.lights.size() > static_cast<size_t>(kMaxLights)) {
      m.fail("lights", fmt::format("a list of {} lights", o.lights.size()), fmt::format("at most {}", kMaxLights));
    }
  }
  if (m.has("seabed")) {
    io::YamlMap seabed = m.map("seabed");
    o.seabed.enabled = seabed.boolean_or("enabled", true);
    o.seabed.feature_size_m = seabed.number_or("feature_size_m", o.seabed.feature_size_m, 0.005, 1.0);
    o.seabed.seed = static_cast<std::uint64_t>(seabed.integer_or("seed", 1, 0));
    seabed.finish();
  }
  if (m.has("sensor")) {
    io::YamlMap sensor = m.map("sensor");
    o.sensor.exposure = sensor.number_or("exposure", o.sensor.exposure, 1e-6, 1e6);
    o.sensor.noise_sigma = sensor.number_or("noise_sigma", o.sensor.noise_sigma, 0.0, 1.0);
    o.sensor.blur_sigma_px = sensor.number_or("blur_sigma_px", o.sensor.blur_sigma_px, 0.0, 50.0);
    if (sensor.has("encoding")) o.sensor.encoding = sensor.choice("encoding", {"srgb", "linear"});
    sensor.finish();
  }
  if (m.has("tank")) {
    io::YamlMap tank = m.map("tank");
    if (tank.has("size_m")) {
      const auto s = tank.numbers("size_m", 3, 0.01, 1000.0);
      o.tank.size_m = {s[0], s[1], s[2]};
    }
    o.tank.water_level_m = tank.number_or("water_level_m", o.tank.size_m.z(), 0.0, o.tank.size_m.z());
    tank.finish();
  } else {
    o.tank.water_level_m = o.tank.size_m.z();
  }
  if (m.has("target_build_error")) {
    io::YamlMap errors = m.map("target_build_error");
    for (auto [name, face] :
         {std::pair{"xy", vision::Face::xy}, std::pair{"yz", vision::Face::yz}, std::pair{"zx", vision::Face::zx}}) {
      if (errors.has(name)) o.target_build_error[face] = errors.pose(name);
    }
    errors.finish();
  }
  m.finish();
  o.validate(file);
  return o;
}

void RenderOptions::validate(const std::string& context) const {
  const auto fail = [&](const std::string& field, const std::string& what) {
    throw InputError(fmt::format("{}: render.{} {}", context, field, what));
  };
  if (supersampling < 1 || supersampling > 8)
    fail("supersampling", fmt::format("is {} (expected 1..8)", supersampling));
  if (!(tank.size_m.minCoeff() > 0.0)) fail("tank.size_m", "has a non-positive extent (expected > 0)");
  if (!(tank.water_level_m >= 0.0 && tank.water_level_m <= tank.size_m.z())) {
    fail("tank.water_level_m", fmt::format("is {} (expected in [0, depth {}])", tank.water_level_m, tank.size_m.z()));
  }
  if (static_cast<int>(lights.size()) > kMaxLights)
    fail("lights", fmt::format("has {} entries (expected at most {})", lights.size(), kMaxLights));
  if (!(sensor.exposure > 0.0)) fail("sensor.exposure", fmt::format("is {} (expected > 0)", sensor.exposure));
  if (sensor.encoding != "srgb" && sensor.encoding != "linear") {
    fail("sensor.encoding", fmt::format("is '{}' (expected srgb or linear)", sensor.encoding));
  }
}

}  // namespace camstick::render
