#pragma once
/// A MEMS IMU: gyroscope and accelerometer, each the truth plus a bias and white noise.
/// Parameters are the continuous-time densities of the Allan / Kalibr convention:
///   white noise:  sigma_d = noise_density * sqrt(rate_hz) per sample,
///   bias:         a random walk, b_k+1 = b_k + bias_walk * sqrt(1 / rate_hz) * n,
///                 started from N(0, initial_bias_sigma^2) per axis.
/// Units: gyro noise density rad/s/sqrt(Hz), gyro bias walk rad/s^2/sqrt(Hz) (rad/s per
/// sqrt(s)), accelerometer noise density m/s^2/sqrt(Hz), accelerometer bias walk
/// m/s^3/sqrt(Hz). The scenario's `imu:` section states them (with deg in the keys where
/// it says so); the defaults are those of a consumer MEMS part such as the Vive
/// controller's (BMI055-class data sheet values).
#include <random>

#include "core/fusion/imu_navigation.h"
#include "core/io/yaml_map.h"
#include "core/stream/imu_sample.h"
#include "sim/motion.h"

namespace camstick::sim::imu {

/// The simulated IMU: its rate and its noise, in the same struct a fusion filter assumes
/// (core/fusion/imu_navigation.h: densities, bias walks and initial bias sigmas in SI
/// units; its initial_velocity_sigma is the filter's and not used here), so that a filter
/// can be told the simulated values as they are.
struct ImuParameters {
  double rate_hz = 1000.0;  ///< Hz
  fusion::ImuNoise noise;
};

/// Reads {rate_hz, gyro_noise_density_deg_s_sqrt_hz, gyro_bias_walk_deg_s2_sqrt_hz,
/// gyro_initial_bias_deg_s, accel_noise_density_m_s2_sqrt_hz, accel_bias_walk_m_s3_sqrt_hz,
/// accel_initial_bias_m_s2} from `m` (the caller finishes it); every key has the default above.
ImuParameters read_imu_parameters(io::YamlMap& m);


/// One simulated IMU; sample() is called at increasing times k / rate_hz.
class ImuModel {
 public:
  /// `rng` seeds the IMU's own stream (noise and bias walk).
  ImuModel(const ImuParameters& parameters, std::mt19937_64 rng);
  /// The measured sample at the frame's true kinematics (kinematics() of sim/motion.h
  /// for the IMU frame), with the bias walked by one sample period.
  ImuSample sample(const Kinematics& truth, double t_s, int device);
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }
  const ImuParameters& parameters() const { return p_; }

 private:
  Eigen::Vector3d normal3();
  ImuParameters p_;
  std::mt19937_64 rng_;
  Eigen::Vector3d gyro_bias_, accel_bias_;
  bool first_ = true;
};

}  // namespace camstick::sim::imu
