#include "sim/imu/imu_model.h"

#include <cmath>

#include "core/fusion/fusion_yaml.h"
#include "core/io/yaml_map.h"
#include "sim/random_streams.h"

namespace camstick::sim::imu {

ImuParameters read_imu_parameters(io::YamlMap& m) {
  ImuParameters p;
  p.rate_hz = m.number_or("rate_hz", p.rate_hz, 1.0, 100000.0);
  // The noise keys are the fusion filter's (one reader), so a filter can be told the same.
  p.noise = fusion::read_imu_noise(m, p.noise);
  return p;
}

ImuModel::ImuModel(const ImuParameters& parameters, std::mt19937_64 rng) : p_(parameters), rng_(std::move(rng)) {
  gyro_bias_ = p_.noise.initial_gyro_bias_sigma * normal3();
  accel_bias_ = p_.noise.initial_accel_bias_sigma * normal3();
}

Eigen::Vector3d ImuModel::normal3() {
  Eigen::Vector3d n;
  for (int k = 0; k < 3; ++k) n[k] = standard_normal(rng_);
  return n;
}

ImuSample ImuModel::sample(const Kinematics& truth, double t_s, int device) {
  const double dt = 1.0 / p_.rate_hz;
  if (!first_) {
    gyro_bias_ += p_.noise.gyro_bias_walk * std::sqrt(dt) * normal3();
    accel_bias_ += p_.noise.accel_bias_walk * std::sqrt(dt) * normal3();
  }
  first_ = false;
  const double white = std::sqrt(p_.rate_hz);
  ImuSample s;
  s.t_s = t_s;
  s.device = device;
  s.gyro_rad_s = truth.omega_F + gyro_bias_ + p_.noise.gyro_noise_density * white * normal3();
  const Eigen::Vector3d g_W(0.0, 0.0, -kGravity_m_s2);
  s.accel_m_s2 = truth.T_W_F.linear().transpose() * (truth.a_W - g_W) + accel_bias_ +
                 p_.noise.accel_noise_density * white * normal3();
  return s;
}

}  // namespace camstick::sim::imu
