#include "core/fusion/camera_measurement.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "tests/support/random_poses.h"

namespace camstick::fusion {
namespace {

// The body-frame noise of T_W_H becomes Ad(X^-1) xi on the camera, exactly (no
// linearisation): T_W_H exp(xi) X = (T_W_H X) exp(Ad(X^-1) xi).
TEST(CameraMeasurement, ControllerNoiseMapsThroughTheAdjointExactly) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose T_W_H = testing::random_pose(rng);
    const Pose X = testing::random_pose(rng, 1.0);
    Vector6d xi;
    xi << testing::random_rotation_vector(rng, 0.0, 0.01), testing::random_rotation_vector(rng, 0.0, 0.5);
    const Pose noisy_camera = T_W_H * se3::exp(xi) * X;
    const Pose predicted = T_W_H * X * se3::exp(se3::adjoint(X.inverse()) * xi);
    EXPECT_LT((noisy_camera.matrix() - predicted.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// Monte Carlo check of the propagated covariance with the paper's noise and our stick:
// with N draws the sample covariance of each entry has standard error
// sqrt((C_ii C_jj + C_ij^2) / N); 5 standard errors.
TEST(CameraMeasurement, PropagatedCovarianceMatchesSampledCameraErrors) {
  const Pose X = se3::from_rt(so3::exp(Eigen::Vector3d(-M_PI / 2, 0.0, 0.0)), Eigen::Vector3d(0.26, -0.9, 0.0));
  ControllerNoise noise;
  const Matrix6d C = propagate_to_camera(X, controller_covariance(noise));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  constexpr int kN = 40000;
  Matrix6d sample = Matrix6d::Zero();
  for (int k = 0; k < kN; ++k) {
    Vector6d xi;
    for (int i = 0; i < 3; ++i) xi[i] = noise.translation_sigma_m * n(rng);
    for (int i = 3; i < 6; ++i) xi[i] = noise.rotation_sigma_rad * n(rng);
    const Vector6d e = se3::log(X.inverse() * se3::exp(xi) * X);
    sample += e * e.transpose() / kN;
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double se = std::sqrt((C(i, i) * C(j, j) + C(i, j) * C(i, j)) / kN);
      EXPECT_NEAR(sample(i, j), C(i, j), 5.0 * se) << i << "," << j;
    }
  }
}

// The lever arm: the camera position variance from the rotation noise is |lever|^2
// sigma_phi^2 per perpendicular axis, so a controller twice as far counts less.
TEST(CameraMeasurement, FartherControllerGivesLargerCameraPositionVariance) {
  ControllerNoise noise;
  const Pose near = se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.0, 0.45));
  const Pose far = se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.0, 0.9));
  const Matrix6d Cn = propagate_to_camera(near, controller_covariance(noise));
  const Matrix6d Cf = propagate_to_camera(far, controller_covariance(noise));
  const double t2 = noise.translation_sigma_m * noise.translation_sigma_m;
  const double r2 = noise.rotation_sigma_rad * noise.rotation_sigma_rad;
  EXPECT_NEAR(Cn(0, 0), t2 + 0.45 * 0.45 * r2, 1e-18);
  EXPECT_NEAR(Cf(0, 0), t2 + 0.9 * 0.9 * r2, 1e-18);
  EXPECT_NEAR(Cf(2, 2), t2, 1e-18);  // along the lever arm the rotation noise does not move it
  EXPECT_GT((Cf.topLeftCorner<3, 3>().trace()), (Cn.topLeftCorner<3, 3>().trace()));
}

TEST(CameraMeasurement, ModelUsesTheSampleCovarianceWhenGivenAndTheDefaultOtherwise) {
  const Pose X1 = se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.1, 0.2, 0.9));
  const Pose X2 = se3::from_rt(so3::exp(Eigen::Vector3d(0, 0, M_PI)), Eigen::Vector3d(-0.1, 0.2, 0.9));
  ControllerNoise noise;
  const CameraMeasurementModel model(X1, X2, noise);
  PoseSample s{1.5, 2, se3::from_rt(so3::exp(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(1, 2, 3)), std::nullopt,
               true};
  CameraMeasurement z = model.convert(s);
  EXPECT_EQ(z.device, 2);
  EXPECT_DOUBLE_EQ(z.t_s, 1.5);
  EXPECT_LT((z.T_W_C.matrix() - (s.T_W_H * X2).matrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((z.covariance - propagate_to_camera(X2, controller_covariance(noise))).cwiseAbs().maxCoeff(), 1e-20);
  s.covariance = 4.0 * controller_covariance(noise);
  z = model.convert(s);
  EXPECT_LT((z.covariance - propagate_to_camera(X2, *s.covariance)).cwiseAbs().maxCoeff(), 1e-20);
}

}  // namespace
}  // namespace camstick::fusion
