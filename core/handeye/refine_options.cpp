#include "core/handeye/refine_options.h"

#include <fmt/format.h>

#include "core/errors.h"

namespace camstick::handeye {

void read_refine_options(io::YamlMap& m, RecordingRefinementOptions& o) {
  o.vision_translation_sigma_m = m.number_or("vision_translation_sigma_m", o.vision_translation_sigma_m, 1e-9, 1.0);
  o.vision_rotation_sigma_deg = m.number_or("vision_rotation_sigma_deg", o.vision_rotation_sigma_deg, 1e-9, 90.0);
  o.max_tracking_gap_s = m.number_or("max_tracking_gap_s", o.max_tracking_gap_s, 1e-6, 10.0);
  o.max_motion_interval_s = m.number_or("max_motion_interval_s", o.max_motion_interval_s, 1e-3, 100.0);
  o.estimate_time_offset = m.boolean_or("estimate_time_offset", o.estimate_time_offset);
  o.max_time_offset_change_s = m.number_or("max_time_offset_change_s", o.max_time_offset_change_s, 1e-6, 1.0);
  o.time_offset_prior_sigma_s = m.number_or("time_offset_prior_sigma_s", o.time_offset_prior_sigma_s, 0.0, 1.0);
  o.use_imu = m.boolean_or("use_imu", o.use_imu);
  o.gyro_bias_segment_s = m.number_or("gyro_bias_segment_s", o.gyro_bias_segment_s, 0.1, 1e6);
  o.max_imu_interval_s = m.number_or("max_imu_interval_s", o.max_imu_interval_s, 1e-3, 100.0);
  if (m.has("robust_loss")) o.robust_loss = m.choice("robust_loss", {"huber", "cauchy", "none"});
  o.robust_scale = m.number_or("robust_scale", o.robust_scale, 1e-6, 1e6);
  o.gate_probability = m.number_or("gate_probability", o.gate_probability, 1e-6, 1.0 - 1e-12);
  o.max_iterations = static_cast<int>(m.integer_or("max_iterations", o.max_iterations, 1, 100000));
  m.finish();
  o.validate();
}

RecordingRefinementOptions read_refine_options(const YAML::Node& calibration_section, const std::string& file,
                                               const RecordingRefinementOptions& defaults) {
  RecordingRefinementOptions o = defaults;
  if (!calibration_section || !calibration_section.IsMap() || !calibration_section["refine"]) return o;
  const YAML::Node node = calibration_section["refine"];
  if (!node.IsMap()) {
    throw InputError(file + ": key 'calibration.refine' is not a mapping (expected 'key: value' refine options)");
  }
  io::YamlMap m(node, file, "calibration.refine");
  read_refine_options(m, o);
  return o;
}

void apply_fusion_noise(const fusion::FusionOptions& fusion, const std::string& name,
                        RecordingRefinementOptions& o) {
  const fusion::ControllerNoise& n = fusion.controller_noise;
  if (n.correlation_time_s > 0.0 && n.white_fraction > 0.0) {
    throw InputError(fmt::format(
        "{}: fusion.controller_noise.white_fraction = {} with correlation_time_s = {} (refine models the tracker's "
        "error as white or as a Gauss-Markov process without a white part; expected white_fraction 0)",
        name, n.white_fraction, n.correlation_time_s));
  }
  if (n.correlation_time_s > 0.0 && n.sample_covariance_scale != 1.0) {
    throw InputError(fmt::format(
        "{}: fusion.controller_noise.sample_covariance_scale = {} beside correlation_time_s = {} (the scale stands in "
        "for the correlation the time models; expected 1)",
        name, n.sample_covariance_scale, n.correlation_time_s));
  }
  o.tracker.translation_sigma_m = n.translation_sigma_m;
  o.tracker.rotation_sigma_rad = n.rotation_sigma_rad;
  o.tracker.correlation_time_s = n.correlation_time_s;
  o.tracker.variance_scale = n.correlation_time_s > 0.0 ? 1.0 : n.sample_covariance_scale;
  o.gyro.noise_density_rad_s_sqrt_hz = fusion.imu.gyro_noise_density;
  o.gyro.bias_walk_rad_s2_sqrt_hz = fusion.imu.gyro_bias_walk;
  o.gyro.initial_bias_sigma_rad_s = fusion.imu.initial_gyro_bias_sigma;
  o.validate();
}

}  // namespace camstick::handeye
