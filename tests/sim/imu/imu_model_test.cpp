// The simulated IMU's noise and bias statistics against its parameters (sample moments
// with tolerances of a few of their own standard errors).
#include "sim/imu/imu_model.h"

#include <gtest/gtest.h>

#include "sim/random_streams.h"

namespace camstick::sim::imu {
namespace {

TEST(ImuModel, WhiteNoiseStdIsDensityTimesSqrtRateAndTheMeanIsTheBiasAndGravity) {
  ImuParameters p;
  p.rate_hz = 500.0;
  p.noise.gyro_bias_walk = 0.0;
  p.noise.accel_bias_walk = 0.0;
  ImuModel imu(p, std::mt19937_64(42));
  const Kinematics rest;  // identity pose, no motion
  const int n = 20000;
  Eigen::Vector3d gs = Eigen::Vector3d::Zero(), gs2 = gs, as = gs, as2 = gs;
  for (int k = 0; k < n; ++k) {
    const ImuSample s = imu.sample(rest, k / p.rate_hz, 1);
    gs += s.gyro_rad_s;
    gs2 += s.gyro_rad_s.cwiseAbs2();
    as += s.accel_m_s2;
    as2 += s.accel_m_s2.cwiseAbs2();
  }
  const double sg = p.noise.gyro_noise_density * std::sqrt(p.rate_hz),
               sa = p.noise.accel_noise_density * std::sqrt(p.rate_hz);
  const Eigen::Vector3d gravity(0.0, 0.0, kGravity_m_s2);  // at rest the accelerometer reads +g up
  for (int i = 0; i < 3; ++i) {
    const double gm = gs[i] / n, am = as[i] / n;
    EXPECT_NEAR(gm, imu.gyro_bias()[i], 4.0 * sg / std::sqrt(n));
    EXPECT_NEAR(am, imu.accel_bias()[i] + gravity[i], 4.0 * sa / std::sqrt(n));
    // Sample std: standard error sigma / sqrt(2 n) for Gaussian draws.
    EXPECT_NEAR(std::sqrt(gs2[i] / n - gm * gm), sg, 4.0 * sg / std::sqrt(2.0 * n));
    EXPECT_NEAR(std::sqrt(as2[i] / n - am * am), sa, 4.0 * sa / std::sqrt(2.0 * n));
  }
}

TEST(ImuModel, BiasRandomWalkVarianceGrowsAsWalkSquaredTimesTime) {
  ImuParameters p;
  p.rate_hz = 200.0;
  p.noise.initial_gyro_bias_sigma = 0.0;
  p.noise.initial_accel_bias_sigma = 0.0;
  const double duration_s = 5.0;
  const int imus = 300, steps = static_cast<int>(duration_s * p.rate_hz);
  double gyro_var = 0.0, accel_var = 0.0;
  for (int m = 0; m < imus; ++m) {
    ImuModel imu(p, make_stream(7, "imu", m));
    for (int k = 0; k <= steps; ++k) imu.sample(Kinematics{}, k / p.rate_hz, 1);
    gyro_var += imu.gyro_bias().squaredNorm() / 3.0;
    accel_var += imu.accel_bias().squaredNorm() / 3.0;
  }
  gyro_var /= imus;
  accel_var /= imus;
  const double expected_gyro = p.noise.gyro_bias_walk * p.noise.gyro_bias_walk * duration_s;
  const double expected_accel = p.noise.accel_bias_walk * p.noise.accel_bias_walk * duration_s;
  // A mean of 3 * imus squared Gaussians: relative standard error sqrt(2 / (3 imus)).
  const double rel = 4.0 * std::sqrt(2.0 / (3.0 * imus));
  EXPECT_NEAR(gyro_var / expected_gyro, 1.0, rel);
  EXPECT_NEAR(accel_var / expected_accel, 1.0, rel);
}

TEST(ImuModel, MovingFrameMeasuresBodyRateAndSpecificForce) {
  ImuParameters p;
  p.noise.gyro_noise_density = p.noise.accel_noise_density = 0.0;
  p.noise.gyro_bias_walk = p.noise.accel_bias_walk = 0.0;
  p.noise.initial_gyro_bias_sigma = p.noise.initial_accel_bias_sigma = 0.0;
  ImuModel imu(p, std::mt19937_64(1));
  Kinematics k;
  k.T_W_F.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();  // F's y is W's z
  k.a_W = {1.0, 0.0, 0.0};
  k.omega_F = {0.1, -0.2, 0.3};
  const ImuSample s = imu.sample(k, 0.0, 2);
  EXPECT_NEAR((s.gyro_rad_s - k.omega_F).norm(), 0.0, 1e-15);
  // f_F = R^T (a_W - g_W) = R^T (1, 0, 9.81) = (1, 9.81, 0).
  EXPECT_NEAR((s.accel_m_s2 - Eigen::Vector3d(1.0, kGravity_m_s2, 0.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace camstick::sim::imu
