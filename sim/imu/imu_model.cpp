#include "sim/imu/imu_model.h"

#include <cmath>

#include "core/fusion/fusion_yaml.h"
#include "core/io/yaml_map.h"
#include "sim/random_streams.h"

namespace camstick::sim::imu {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

fusion::ImuNoise noise_of(const ImuParameters& p) {
  fusion::ImuNoise n;
  n.gyro_noise_density = p.gyro_noise_density;
  n.gyro_bias_walk = p.gyro_bias_walk;
  n.initial_gyro_bias_sigma = p.gyro_initial_bias_sigma;
  n.accel_noise_density = p.accel_noise_density;
  n.accel_bias_walk = p.accel_bias_walk;
  n.initial_accel_bias_sigma = p.accel_initial_bias_sigma;
  return n;
}

ImuParameters read_imu_parameters(io::YamlMap& m) {
  ImuParameters p;
  p.rate_hz = m.number_or("rate_hz", p.rate_hz, 1.0, 100000.0);
  // The noise keys are the fusion filter's (one reader), so a filter can be told the same.
  const fusion::ImuNoise n = fusion::read_imu_noise(m, noise_of(p));
  p.gyro_noise_density = n.gyro_noise_density;
  p.gyro_bias_walk = n.gyro_bias_walk;
  p.gyro_initial_bias_sigma = n.initial_gyro_bias_sigma;
  p.accel_noise_density = n.accel_noise_density;
  p.accel_bias_walk = n.accel_bias_walk;
  p.accel_initial_bias_sigma = n.initial_accel_bias_sigma;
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
