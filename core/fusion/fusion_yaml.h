#pragma once
/// Strict reading of a `fusion:` section (a scenario's, or a file of its own) into
/// FusionOptions. Keys (all optional; defaults as in options.h; units in the names):
///   controller_noise: {translation_sigma_m, rotation_sigma_deg, sample_covariance_scale,
///                      correlation_time_s, white_fraction}   (the last two for eskf-gm)
///   initial_sigma: {velocity_m_s, angular_velocity_deg_s, acceleration_m_s2}
///   timeout_s, reinitialize_after_s, average_max_skew_s, history_size, smoother_segment_stamps
///   max_position_sigma_m, max_rotation_sigma_deg   (validity bound of an estimate)
///   agreement_window_s, max_speed_m_s, max_angular_speed_deg_s   (plausibility rules)
///   paper_ukf: {alpha, beta, kappa, process_noise_per_s: [15 numbers]}
///   eskf: {jerk_psd_m2_s5, angular_acceleration_psd_rad2_s3, gate_probability}
///   imu: {gyro_noise_density_deg_s_sqrt_hz, gyro_bias_walk_deg_s2_sqrt_hz,
///         gyro_initial_bias_deg_s, accel_noise_density_m_s2_sqrt_hz,
///         accel_bias_walk_m_s3_sqrt_hz, accel_initial_bias_m_s2, initial_velocity_m_s}
///         (the IMU noise imu-eskf and imu-eskf-gm assume; the first six are the keys of a scenario's
///         `imu:` section, so a filter can be given the simulated IMU's own values)
/// An unknown key or a bad value is an InputError "FILE:LINE: key 'fusion.x' ...".
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/fusion/options.h"
#include "core/io/yaml_map.h"

namespace camstick::fusion {

/// Options from `node` (a mapping, or null for the defaults); `file` and `prefix` (the
/// dotted key of the section, e.g. "fusion") name the place in messages.
FusionOptions read_fusion_options(const YAML::Node& node, const std::string& file,
                                  const std::string& prefix = "fusion");

/// The `fusion:` mapping of `options`, every key above (doubles to 17 digits; the `_deg`
/// keys converted): read_fusion_options reads it back to the same options but for the last
/// bit of an angle. The one writer of the section (the HIL writes the node's through it).
YAML::Node fusion_options_yaml(const FusionOptions& options);

/// The six IMU noise keys above from `m` (defaults: `defaults`; the caller finishes `m`):
/// the one reader of these keys, which the simulator's IMU section uses too.
ImuNoise read_imu_noise(io::YamlMap& m, const ImuNoise& defaults = {});

}  // namespace camstick::fusion
