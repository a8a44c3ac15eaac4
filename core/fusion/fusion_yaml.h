#pragma once
/// Strict reading of a `fusion:` section (a scenario's, or a file of its own) into
/// FusionOptions. Keys (all optional; defaults as in options.h; units in the names):
///   controller_noise: {translation_sigma_m, rotation_sigma_deg}
///   initial_sigma: {velocity_m_s, angular_velocity_deg_s, acceleration_m_s2}
///   timeout_s, reinitialize_after_s, average_max_skew_s, history_size
///   max_position_sigma_m, max_rotation_sigma_deg   (validity bound of an estimate)
///   agreement_window_s, max_speed_m_s, max_angular_speed_deg_s   (plausibility rules)
///   paper_ukf: {alpha, beta, kappa, process_noise_per_s: [15 numbers]}
///   eskf: {jerk_psd_m2_s5, angular_acceleration_psd_rad2_s3, gate_probability}
/// An unknown key or a bad value is an InputError "FILE:LINE: key 'fusion.x' ...".
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/fusion/options.h"

namespace camstick::fusion {

/// Options from `node` (a mapping, or null for the defaults); `file` and `prefix` (the
/// dotted key of the section, e.g. "fusion") name the place in messages.
FusionOptions read_fusion_options(const YAML::Node& node, const std::string& file,
                                  const std::string& prefix = "fusion");

}  // namespace camstick::fusion
