#include "core/fusion/fusion_yaml.h"
#include "core/units.h"

#include <cmath>

#include "core/errors.h"
#include "core/io/yaml_map.h"

namespace camstick::fusion {
namespace {

constexpr double kDeg = units::kRadPerDeg;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

ImuNoise read_imu_noise(io::YamlMap& m, const ImuNoise& defaults) {
  ImuNoise n = defaults;
  n.gyro_noise_density = m.number_or("gyro_noise_density_deg_s_sqrt_hz", n.gyro_noise_density / kDeg, 0.0, 10.0) * kDeg;
  n.gyro_bias_walk = m.number_or("gyro_bias_walk_deg_s2_sqrt_hz", n.gyro_bias_walk / kDeg, 0.0, 10.0) * kDeg;
  n.initial_gyro_bias_sigma =
      m.number_or("gyro_initial_bias_deg_s", n.initial_gyro_bias_sigma / kDeg, 0.0, 100.0) * kDeg;
  n.accel_noise_density = m.number_or("accel_noise_density_m_s2_sqrt_hz", n.accel_noise_density, 0.0, 10.0);
  n.accel_bias_walk = m.number_or("accel_bias_walk_m_s3_sqrt_hz", n.accel_bias_walk, 0.0, 10.0);
  n.initial_accel_bias_sigma = m.number_or("accel_initial_bias_m_s2", n.initial_accel_bias_sigma, 0.0, 100.0);
  return n;
}

FusionOptions read_fusion_options(const YAML::Node& node, const std::string& file, const std::string& prefix) {
  FusionOptions o;
  if (!node || node.IsNull()) return o;
  if (!node.IsMap()) throw InputError(file + ": key '" + prefix + "' is not a mapping (expected the fusion options)");
  io::YamlMap m(node, file, prefix);
  if (m.has("controller_noise")) {
    io::YamlMap c = m.map("controller_noise");
    o.controller_noise.translation_sigma_m =
        c.number_or("translation_sigma_m", o.controller_noise.translation_sigma_m, 1e-9, 1.0);
    o.controller_noise.rotation_sigma_rad =
        c.number_or("rotation_sigma_deg", o.controller_noise.rotation_sigma_rad / kDeg, 1e-9, 90.0) * kDeg;
    o.controller_noise.sample_covariance_scale =
        c.number_or("sample_covariance_scale", o.controller_noise.sample_covariance_scale, 1.0, 1e6);
    o.controller_noise.correlation_time_s =
        c.number_or("correlation_time_s", o.controller_noise.correlation_time_s, 0.0, 3600.0);
    o.controller_noise.white_fraction = c.number_or("white_fraction", o.controller_noise.white_fraction, 0.0, 0.999);
    c.finish();
  }
  if (m.has("initial_sigma")) {
    io::YamlMap s = m.map("initial_sigma");
    o.initial_sigma.velocity_m_s = s.number_or("velocity_m_s", o.initial_sigma.velocity_m_s, 1e-9, 100.0);
    o.initial_sigma.angular_velocity_rad_s =
        s.number_or("angular_velocity_deg_s", o.initial_sigma.angular_velocity_rad_s / kDeg, 1e-9, 1e5) * kDeg;
    o.initial_sigma.acceleration_m_s2 = s.number_or("acceleration_m_s2", o.initial_sigma.acceleration_m_s2, 1e-9, 1e4);
    s.finish();
  }
  o.timeout_s = m.number_or("timeout_s", o.timeout_s, 1e-6, 1e6);
  o.reinitialize_after_s = m.number_or("reinitialize_after_s", o.reinitialize_after_s, 1e-6, 1e6);
  o.average_max_skew_s = m.number_or("average_max_skew_s", o.average_max_skew_s, 0.0, 10.0);
  o.history_size = m.integer_or("history_size", o.history_size, 0, 1000000);
  o.smoother_segment_stamps = m.integer_or("smoother_segment_stamps", o.smoother_segment_stamps, 0, 1000000000);
  // The plausibility rules (plausibility.h, filter_driver.h): the validity bound, the
  // agreement window of a (re)start, the fastest motion of the stick.
  o.max_position_sigma_m = m.number_or("max_position_sigma_m", o.max_position_sigma_m, 1e-9, 1e3);
  o.max_rotation_sigma_rad = m.number_or("max_rotation_sigma_deg", o.max_rotation_sigma_rad / kDeg, 1e-9, 180.0) * kDeg;
  o.agreement_window_s = m.number_or("agreement_window_s", o.agreement_window_s, 0.0, 10.0);
  o.max_speed_m_s = m.number_or("max_speed_m_s", o.max_speed_m_s, 1e-6, 1e3);
  o.max_angular_speed_rad_s =
      m.number_or("max_angular_speed_deg_s", o.max_angular_speed_rad_s / kDeg, 1e-6, 1e6) * kDeg;
  if (m.has("paper_ukf")) {
    io::YamlMap u = m.map("paper_ukf");
    o.paper_ukf.alpha = u.number_or("alpha", o.paper_ukf.alpha, 1e-9, 1.0);
    o.paper_ukf.beta = u.number_or("beta", o.paper_ukf.beta, 0.0, kInf);
    o.paper_ukf.kappa = u.number_or("kappa", o.paper_ukf.kappa, -14.999999, kInf);
    if (u.has("process_noise_per_s")) {
      const auto q = u.numbers("process_noise_per_s", 15, 0.0, kInf);
      for (int i = 0; i < 15; ++i) o.paper_ukf.process_noise_per_s[i] = q[i];
    }
    u.finish();
  }
  if (m.has("eskf")) {
    io::YamlMap e = m.map("eskf");
    o.eskf.jerk_psd_m2_s5 = e.number_or("jerk_psd_m2_s5", o.eskf.jerk_psd_m2_s5, 1e-300, kInf);
    o.eskf.angular_acceleration_psd_rad2_s3 =
        e.number_or("angular_acceleration_psd_rad2_s3", o.eskf.angular_acceleration_psd_rad2_s3, 1e-300, kInf);
    o.eskf.gate_probability = e.number_or("gate_probability", o.eskf.gate_probability, 1e-9, 1.0);
    e.finish();
  }
  if (m.has("imu")) {
    io::YamlMap i = m.map("imu");
    o.imu = read_imu_noise(i, o.imu);
    o.imu.initial_velocity_sigma = i.number_or("initial_velocity_m_s", o.imu.initial_velocity_sigma, 1e-9, 100.0);
    i.finish();
  }
  m.finish();
  o.validate();
  return o;
}

YAML::Node fusion_options_yaml(const FusionOptions& o) {
  YAML::Node n(YAML::NodeType::Map);
  const ControllerNoise& c = o.controller_noise;
  n["controller_noise"]["translation_sigma_m"] = c.translation_sigma_m;
  n["controller_noise"]["rotation_sigma_deg"] = c.rotation_sigma_rad / kDeg;
  n["controller_noise"]["sample_covariance_scale"] = c.sample_covariance_scale;
  n["controller_noise"]["correlation_time_s"] = c.correlation_time_s;
  n["controller_noise"]["white_fraction"] = c.white_fraction;
  n["initial_sigma"]["velocity_m_s"] = o.initial_sigma.velocity_m_s;
  n["initial_sigma"]["angular_velocity_deg_s"] = o.initial_sigma.angular_velocity_rad_s / kDeg;
  n["initial_sigma"]["acceleration_m_s2"] = o.initial_sigma.acceleration_m_s2;
  n["timeout_s"] = o.timeout_s;
  n["reinitialize_after_s"] = o.reinitialize_after_s;
  n["average_max_skew_s"] = o.average_max_skew_s;
  n["history_size"] = o.history_size;
  n["smoother_segment_stamps"] = o.smoother_segment_stamps;
  n["max_position_sigma_m"] = o.max_position_sigma_m;
  n["max_rotation_sigma_deg"] = o.max_rotation_sigma_rad / kDeg;
  n["agreement_window_s"] = o.agreement_window_s;
  n["max_speed_m_s"] = o.max_speed_m_s;
  n["max_angular_speed_deg_s"] = o.max_angular_speed_rad_s / kDeg;
  n["paper_ukf"]["alpha"] = o.paper_ukf.alpha;
  n["paper_ukf"]["beta"] = o.paper_ukf.beta;
  n["paper_ukf"]["kappa"] = o.paper_ukf.kappa;
  for (const double q : o.paper_ukf.process_noise_per_s) n["paper_ukf"]["process_noise_per_s"].push_back(q);
  n["paper_ukf"]["process_noise_per_s"].SetStyle(YAML::EmitterStyle::Flow);
  n["eskf"]["jerk_psd_m2_s5"] = o.eskf.jerk_psd_m2_s5;
  n["eskf"]["angular_acceleration_psd_rad2_s3"] = o.eskf.angular_acceleration_psd_rad2_s3;
  n["eskf"]["gate_probability"] = o.eskf.gate_probability;
  const ImuNoise& i = o.imu;
  n["imu"]["gyro_noise_density_deg_s_sqrt_hz"] = i.gyro_noise_density / kDeg;
  n["imu"]["gyro_bias_walk_deg_s2_sqrt_hz"] = i.gyro_bias_walk / kDeg;
  n["imu"]["gyro_initial_bias_deg_s"] = i.initial_gyro_bias_sigma / kDeg;
  n["imu"]["accel_noise_density_m_s2_sqrt_hz"] = i.accel_noise_density;
  n["imu"]["accel_bias_walk_m_s3_sqrt_hz"] = i.accel_bias_walk;
  n["imu"]["accel_initial_bias_m_s2"] = i.initial_accel_bias_sigma;
  n["imu"]["initial_velocity_m_s"] = i.initial_velocity_sigma;
  return n;
}

}  // namespace camstick::fusion
