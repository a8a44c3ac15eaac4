#pragma once
/// A scenario: the YAML file that describes a simulated run completely (stick geometry,
/// motion, rates, noise profiles, seed, datasets and durations, camera, target). A run
/// is a function of (scenario, seed, code version) and nothing else. Loading is strict:
/// an unknown key, a missing key or an out-of-range value is an InputError with file,
/// line and key. Sections owned by later stages (calibration, fusion, render, water)
/// are kept as raw YAML and parsed strictly by their owners.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "core/fusion/options.h"
#include "core/geometry/types.h"
#include "core/handeye/procedure.h"

namespace camstick::sim {

/// Poses of the controllers and the camera in the stick body frame S (m).
struct StickGeometry {
  Pose T_S_H1 = Pose::Identity();
  Pose T_S_H2 = Pose::Identity();
  Pose T_S_C = Pose::Identity();
};

struct Rates {
  double tracking_hz = 250.0;    ///< controller pose rate (Hz)
  double camera_hz = 7.7;        ///< image rate (Hz)
  double camera_jitter_s = 0.0;  ///< std of the image timestamp jitter (s)
  /// Offset of the image stamps from the true exposure times (s): stamp = true + offset.
  double camera_time_offset_s = 0.0;
};

/// A section parsed by its owner: its name (e.g. motion type or noise profile) and the
/// strict reader over its remaining keys.
struct Section {
  std::string kind;    ///< `type:` or `profile:` value
  YAML::Node params;   ///< the whole mapping (including the kind key)
  std::string file;    ///< scenario file, for messages
  std::string prefix;  ///< dotted key of the mapping, for messages
};

struct Scenario {
  std::string file;  ///< path it was loaded from
  /// The name in messages about its sections: the file, or "FILE --set k=v ..." when
  /// overridden (line numbers then count in the overridden text, which dataset.yaml keeps).
  std::string source;
  std::string source_text;  ///< the YAML as read, copied into dataset.yaml
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  int dataset_count = 1;
  std::vector<double> durations_s;  ///< one per dataset (s)
  Rates rates;
  StickGeometry stick;
  Section motion;                 ///< see sim/motion.h for the types
  Section tracker_noise;          ///< see sim/noise.h for the profiles
  Section vision;                 ///< T_C_B source: none | oracle | rendered
  Pose T_W_B = Pose::Identity();  ///< calibration target in the world (m)
  FisheyeCamera camera;
  YAML::Node calibration;  ///< hand-eye options (core/handeye), may be null
  YAML::Node fusion;       ///< filter options (core/fusion), may be null
  /// The two sections read once, at load, by their owners' readers (defaults when absent):
  /// what every experiment and the HIL take.
  handeye::CalibrationOptions calibration_options;
  fusion::FusionOptions fusion_options;
  YAML::Node render;  ///< renderer options (render/), may be null
  YAML::Node target;  ///< target geometry (markers, dictionary), may be null
  YAML::Node world;   ///< Bullet scene of the tracker (sim/world/world_config.h), may be null
  YAML::Node imu;     ///< simulated IMUs (sim/imu/imu_config.h), may be null
};

/// Loads and validates a scenario file (InputError on any bad input).
Scenario load_scenario(const std::string& path);
/// Parses scenario text; `source_name` is used in messages.
Scenario parse_scenario(const std::string& text, const std::string& source_name);
/// The same from a parsed document (its marks give the line numbers of messages; an
/// overridden document keeps the original lines of every key it did not change);
/// `text` is kept as source_text.
Scenario parse_scenario_node(const YAML::Node& root, const std::string& source_name, const std::string& text);

/// Seed of dataset `index` (1-based) of a scenario with `seed`: independent streams per
/// dataset, stable under changes to the number of datasets.
std::uint64_t dataset_seed(std::uint64_t seed, int index);

}  // namespace camstick::sim
