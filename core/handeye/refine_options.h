#pragma once
/// The `refine:` mapping inside a scenario's `calibration:` section (read by
/// `camstick refine` from the scenario a simulated dataset embeds; every key optional,
/// defaults of RecordingRefinementOptions; strict: an unknown key or a bad value is an
/// InputError with file, line and key):
///   calibration:
///     refine:
///       vision_translation_sigma_m: 0.001   # a target observation without a covariance
///       vision_rotation_sigma_deg: 0.1
///       max_tracking_gap_s: 0.02
///       max_motion_interval_s: 0.5        # neighbours a camera velocity comes from
///       estimate_time_offset: true
///       max_time_offset_change_s: 0.05
///       time_offset_prior_sigma_s: 0      # 0: no prior
///       use_imu: true
///       gyro_bias_segment_s: 1
///       max_imu_interval_s: 1
///       robust_loss: huber                # huber | cauchy | none
///       robust_scale: 4.2
///       gate_probability: 0.9999
///       max_iterations: 50
/// The tracker's error model and the gyroscope's noise are not here: they are the
/// fusion's (`fusion: controller_noise` and `fusion: imu`, tracker_error_model()).
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/fusion/options.h"
#include "core/handeye/recording_refinement.h"
#include "core/io/yaml_map.h"

namespace camstick::handeye {

/// Reads the mapping into `options` (keys absent keep their value; finish() included).
void read_refine_options(io::YamlMap& section, RecordingRefinementOptions& options);

/// The `refine` key of a `calibration:` section (null, or a section without it: `defaults`).
RecordingRefinementOptions read_refine_options(const YAML::Node& calibration_section, const std::string& file,
                                               const RecordingRefinementOptions& defaults = {});

/// The tracker error model and gyro noise of the fusion options (`name` names their
/// source in messages). InputError when the error model is one refine does not have: a
/// Gauss-Markov error with a white part (white_fraction > 0), or a sample covariance
/// scale beside a correlation time.
void apply_fusion_noise(const fusion::FusionOptions& fusion, const std::string& name,
                        RecordingRefinementOptions& options);

}  // namespace camstick::handeye
