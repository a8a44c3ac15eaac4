#include "sim/scenario.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/fusion/fusion_yaml.h"
#include "core/handeye/options.h"
#include "core/io/atomic_file.h"
#include "core/io/camera_yaml.h"
#include "core/io/yaml_map.h"
#include "sim/motion.h"
#include "sim/noise.h"
#include "sim/world/world_config.h"

namespace camstick::sim {
namespace {

Section read_section(io::YamlMap& top, const std::string& key, const std::string& kind_key,
                     const std::set<std::string>& kinds) {
  io::YamlMap section = top.map(key);
  Section out;
  // An empty list of kinds leaves the check to the registry that builds the section.
  out.kind = kinds.empty() ? section.string(kind_key) : section.choice(kind_key, kinds);
  out.params = section.node();
  out.file = section.file();
  out.prefix = section.prefix();
  return out;
}

}  // namespace

std::uint64_t dataset_seed(std::uint64_t seed, int index) {
  // splitmix64 of (seed, index): neighbouring seeds and indices give unrelated streams.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Scenario parse_scenario(const std::string& text, const std::string& source_name) {
  return parse_scenario_node(io::load_yaml_text(text, source_name), source_name, text);
}

Scenario parse_scenario_node(const YAML::Node& root, const std::string& source_name, const std::string& text) {
  io::YamlMap top(root, source_name);
  Scenario s;
  s.file = source_name;
  s.source = source_name;
  s.source_text = text;
  s.name = top.string("name");
  s.description = top.string_or("description", "");
  s.seed = static_cast<std::uint64_t>(top.integer("seed", 0));

  io::YamlMap datasets = top.map("datasets");
  s.dataset_count = static_cast<int>(datasets.integer("count", 1, 1000));
  s.durations_s = datasets.numbers("durations_s", -1, 0.1, 1e6);
  if (s.durations_s.size() == 1) s.durations_s.assign(s.dataset_count, s.durations_s.front());
  if (static_cast<int>(s.durations_s.size()) != s.dataset_count) {
    datasets.fail("durations_s", fmt::format("a list of {} durations", s.durations_s.size()),
                  fmt::format("one duration for all or one per dataset ({})", s.dataset_count));
  }
  datasets.finish();

  io::YamlMap rates = top.map("rates");
  s.rates.tracking_hz = rates.number("tracking_hz", 1.0, 10000.0);
  s.rates.camera_hz = rates.number("camera_hz", 0.01, 1000.0);
  s.rates.camera_jitter_s = rates.number_or("camera_jitter_s", 0.0, 0.0, 1.0);
  s.rates.camera_time_offset_s = rates.number_or("camera_time_offset_s", 0.0, -1.0, 1.0);
  rates.finish();

  io::YamlMap stick = top.map("stick");
  s.stick.T_S_H1 = stick.pose("T_S_H1");
  s.stick.T_S_H2 = stick.pose("T_S_H2");
  s.stick.T_S_C = stick.pose("T_S_C");
  stick.finish();

  s.motion = read_section(top, "motion", "type", {"square", "handeye", "lawnmower", "free_scan", "static"});
  s.tracker_noise = read_section(top, "tracker_noise", "profile", {});
  s.vision = read_section(top, "vision", "profile", {"none", "oracle", "rendered"});
  s.T_W_B = top.pose("T_W_B");
  s.camera = io::read_camera(top.map("camera"));

  for (auto [key, slot] :
       {std::pair{"calibration", &s.calibration}, std::pair{"fusion", &s.fusion}, std::pair{"render", &s.render},
        std::pair{"target", &s.target}, std::pair{"world", &s.world}, std::pair{"imu", &s.imu}}) {
    if (top.has(key)) *slot = top.raw(key);
  }
  top.finish();
  s.calibration_options = handeye::read_calibration_options(s.calibration, s.source);
  s.fusion_options = fusion::read_fusion_options(s.fusion, s.source);
  // Fail fast: build what the sections describe once, so that a bad motion or noise
  // section is reported at load time, not minutes into a run.
  make_motion(s, dataset_seed(s.seed, 1));
  make_tracker_noise(s);
  if (s.world && !s.world.IsNull()) world::parse_world(s.world, s.file, "world");
  return s;
}

Scenario load_scenario(const std::string& path) { return parse_scenario(io::read_file(path), path); }

}  // namespace camstick::sim
