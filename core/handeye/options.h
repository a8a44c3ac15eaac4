#pragma once
/// The `calibration:` section of a scenario (or of a dataset's embedded scenario), read
/// strictly: every key is checked for type and range and an unknown key is an
/// InputError with file, line and key. All keys are optional (defaults of
/// CalibrationOptions):
///   calibration:
///     solver: park            # solver.h names
///     set_count: 20           # N sets ...
///     set_size: 50            # ... of M samples
///     set_selection: interleaved   # interleaved | contiguous | random
///     selection_seed: 1
///     max_tracking_gap_s: 0.02
///     pair_selection: all     # all | consecutive
///     min_samples: 3
///     min_pair_rotation_deg: 1.0
///     min_rotation_deg: 5.0
///     min_axis_spread_deg: 5.0
///     joint_refinement:
///       enabled: true
///       robust_loss: huber    # huber | cauchy | none
///       robust_scale: 5.12
///       tracker_translation_sigma_m: 0.001
///       tracker_rotation_sigma_deg: 0.1
///       vision_translation_sigma_m: 0.001
///       vision_rotation_sigma_deg: 0.1
///       max_iterations: 100
///     refine: {...}           # camstick refine's options (refine_options.h)
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/handeye/procedure.h"
#include "core/io/yaml_map.h"

namespace camstick::handeye {

/// Reads the options from the mapping (finish() included) and validates them.
CalibrationOptions read_calibration_options(io::YamlMap& section);

/// The same from a raw node that may be null (then the defaults); `file` and `prefix`
/// name it in messages.
CalibrationOptions read_calibration_options(const YAML::Node& node, const std::string& file,
                                            const std::string& prefix = "calibration");

}  // namespace camstick::handeye
