#include "sim/imu/imu_model.h"

#include <cmath>

#include "core/io/yaml_map.h"
#include "sim/random_streams.h"

namespace camstick::sim::imu {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

ImuParameters read_imu_parameters(io::YamlMap& m) {
  ImuParameters p;
  p.rate_hz = m.number_or("rate_hz", p.rate_hz, 1.0, 100000.0);
  p.gyro_noise_density = m.number_or("gyro_noise_density_deg_s_sqrt_hz", p.gyro_noise_density / kDeg, 0.0, 10.0) * kDeg;
  p.gyro_bias_walk = m.number_or("gyro_bias_walk_deg_s2_sqrt_hz", p.gyro_bias_walk / kDeg, 0.0, 10.0) * kDeg;
  p.gyro_initial_bias_sigma = m.number_or("gyro_initial_bias_deg_s", p.gyro_initial_bias_sigma / kDeg, 0.0, 100.0) * kDeg;
  p.accel_noise_density = m.number_or("accel_noise_density_m_s2_sqrt_hz", p.accel_noise_density, 0.0, 10.0);
  p.accel_bias_walk = m.number_or("accel_bias_walk_m_s3_sqrt_hz", p.accel_bias_walk, 0.0, 10.0);
  p.accel_initial_bias_sigma = m.number_or("accel_initial_bias_m_s2", p.accel_initial_bias_sigma, 0.0, 100.0);
  return p;
}

ImuModel::ImuModel(const ImuParameters& parameters, std::mt19937_64 rng) : p_(parameters), rng_(std::move(rng)) {
  gyro_bias_ = p_.gyro_initial_bias_sigma * normal3();
  accel_bias_ = p_.accel_initial_bias_sigma * normal3();
}

Eigen::Vector3d ImuModel::normal3() {
  Eigen::Vector3d n;
  for (int k = 0; k < 3; ++k) n[k] = standard_normal(rng_);
  return n;
}

ImuSample ImuModel::sample(const Kinematics& truth, double t_s, int device) {
  const double dt = 1.0 / p_.rate_hz;
  if (!first_) {
    gyro_bias_ += p_.gyro_bias_walk * std::sqrt(dt) * normal3();
    accel_bias_ += p_.accel_bias_walk * std::sqrt(dt) * normal3();
  }
  first_ = false;
  const double white = std::sqrt(p_.rate_hz);
  ImuSample s;
  s.t_s = t_s;
  s.device = device;
  s.gyro_rad_s = truth.omega_F + gyro_bias_ + p_.gyro_noise_density * white * normal3();
  const Eigen::Vector3d g_W(0.0, 0.0, -kGravity_m_s2);
  s.accel_m_s2 = truth.T_W_F.linear().transpose() * (truth.a_W - g_W) + accel_bias_ +
                 p_.accel_noise_density * white * normal3();
  return s;
}

}  // namespace camstick::sim::imu
