// The gyroscope's rotation between two times (core/handeye/gyro_interval.h): exact for a
// constant rate, its bias Jacobian against finite differences, and nothing where the
// samples do not cover the interval.
#include "core/handeye/gyro_interval.h"

#include <gtest/gtest.h>

#include "core/geometry/so3.h"

namespace camstick::handeye {
namespace {

std::vector<ImuSample> stream(double rate_hz, double duration_s, const std::function<Eigen::Vector3d(double)>& omega) {
  std::vector<ImuSample> out;
  for (long k = 0; static_cast<double>(k) / rate_hz <= duration_s; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    out.push_back({t, 1, omega(t), Eigen::Vector3d(0.0, 0.0, 9.81)});
  }
  return out;
}

TEST(GyroInterval, IntegratesAConstantRateExactly) {
  const Eigen::Vector3d w(0.3, -0.2, 0.5);
  const auto samples = stream(1000.0, 2.0, [&](double) { return w; });
  const auto interval = integrate_gyro(samples, 0.1234, 0.9876, 0.01);
  ASSERT_TRUE(interval);
  const Eigen::Matrix3d expected = so3::exp(w * (0.9876 - 0.1234));
  EXPECT_LT(so3::angle(expected.transpose() * interval->delta.toRotationMatrix()), 1e-12);
  EXPECT_DOUBLE_EQ(interval->duration_s, 0.9876 - 0.1234);
  EXPECT_EQ(interval->first_sample, 123u);
  EXPECT_EQ(interval->samples, 865);  // samples 123 .. 987
}

// delta(b) = prod exp((omega_j - b) dt_j) against delta(0) exp(J b): first order, so the
// difference of J b from the finite difference is of second order, at most |J b|^2
// (1.4e-8 rad for b = 1e-4 rad/s over 1.2 s); a wrong sign or frame would leave |J b| itself.
TEST(GyroInterval, BiasJacobianMatchesFiniteDifferences) {
  const auto omega = [](double t) {
    return Eigen::Vector3d(0.4 * std::sin(2.0 * t), 0.3 * std::cos(3.0 * t), 0.2 + t);
  };
  const auto samples = stream(500.0, 3.0, omega);
  const auto nominal = integrate_gyro(samples, 0.5, 1.7, 0.01);
  ASSERT_TRUE(nominal);
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    b[axis] = 1e-4;
    auto shifted = samples;
    for (ImuSample& s : shifted) s.gyro_rad_s -= b;
    const auto moved = integrate_gyro(shifted, 0.5, 1.7, 0.01);
    const Eigen::Vector3d numeric =
        so3::log(nominal->delta.toRotationMatrix().transpose() * moved->delta.toRotationMatrix());
    EXPECT_LT((numeric - nominal->J_bias * b).norm(), (nominal->J_bias * b).squaredNorm()) << "axis " << axis;
  }
}

TEST(GyroInterval, NothingWhereTheSamplesDoNotCoverTheInterval) {
  auto samples = stream(1000.0, 1.0, [](double) { return Eigen::Vector3d(0.1, 0.0, 0.0); });
  EXPECT_FALSE(integrate_gyro(samples, -0.01, 0.5, 0.01));      // starts before the first sample
  EXPECT_FALSE(integrate_gyro(samples, 0.5, 1.2, 0.01));        // ends after the last
  samples.erase(samples.begin() + 400, samples.begin() + 450);  // a 51 ms gap
  EXPECT_FALSE(integrate_gyro(samples, 0.3, 0.6, 0.02));
  EXPECT_TRUE(integrate_gyro(samples, 0.3, 0.6, 0.06));
  EXPECT_FALSE(integrate_gyro(samples, 0.6, 0.6, 0.02));  // empty
}

}  // namespace
}  // namespace camstick::handeye
