#pragma once
/// The target description as YAML, the `target:` section of a scenario and the file
/// that `camstick detect --refine-target` writes:
///   dictionary: DICT_4X4_50          # OpenCV predefined dictionary name
///   marker_size_m: 0.10              # black square edge, border included (m)
///   plate_size_m: 0.15               # each face plate's edge (m)
///   markers:                         # one entry per marker, either on a face ...
///     - {id: 0, face: xy, center_m: [0.075, 0.075]}   # centre in (x_F, y_F) (m)
///     # ... or measured: its pose in B (m), from a refinement
///     - {id: 1, T_B_M: {t: [x, y, z], q_xyzw: [qx, qy, qz, qw]}}
/// Reading is strict (io::YamlMap); the result is validated (TargetModel::validate).
#include <string>

#include "core/io/yaml_map.h"
#include "core/vision/target_model.h"

namespace camstick::vision {

/// Reads and validates the mapping (InputError naming file, line and key).
TargetModel read_target(io::YamlMap target_map);
/// The `target:` section of a scenario (a dataset's embedded scenario included): InputError
/// naming `file` when the section is absent or malformed.
TargetModel read_target_section(const YAML::Node& section, const std::string& file);
/// YAML text of the model with every marker as a measured T_B_M (and its face, when known).
std::string format_target_yaml(const TargetModel& target, const std::string& header_comment);

}  // namespace camstick::vision
