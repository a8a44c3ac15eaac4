#include "core/geometry/se3.h"

#include <gtest/gtest.h>

#include "core/geometry/so3.h"
#include "tests/support/random_poses.h"

namespace camstick {
namespace {

constexpr int kTrials = 1000;

Vector6d random_twist(std::mt19937_64& rng, double min_angle, double max_angle) {
  Vector6d xi;
  xi.head<3>() = testing::random_rotation_vector(rng, 0.0, 2.0);
  xi.tail<3>() = testing::random_rotation_vector(rng, min_angle, max_angle);
  return xi;
}

TEST(Se3, ExpLogRoundTrip) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < kTrials; ++i) {
    const Vector6d xi = random_twist(rng, 0.0, M_PI - 1e-3);
    EXPECT_LT((se3::log(se3::exp(xi)) - xi).norm(), 1e-9);
    const Pose T = testing::random_pose(rng);
    EXPECT_LT((se3::exp(se3::log(T)).matrix() - T.matrix()).norm(), 1e-12);
  }
}

TEST(Se3, ExpMatchesTheMatrixExponentialSeries) {
  std::mt19937_64 rng(12);
  for (int i = 0; i < 200; ++i) {
    const Vector6d xi = random_twist(rng, 0.0, 2.0);
    // exp(hat(xi)) by scaling and squaring of the Taylor series: independent of se3::exp.
    const Eigen::Matrix4d X = se3::hat(xi) / 1024.0;
    Eigen::Matrix4d term = Eigen::Matrix4d::Identity(), sum = Eigen::Matrix4d::Identity();
    for (int k = 1; k < 20; ++k) {
      term = term * X / k;
      sum += term;
    }
    for (int k = 0; k < 10; ++k) sum = sum * sum;
    EXPECT_LT((se3::exp(xi).matrix() - sum).norm(), 1e-11);
  }
}

TEST(Se3, AdjointIdentity) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < kTrials; ++i) {
    const Pose T = testing::random_pose(rng);
    const Vector6d xi = random_twist(rng, 0.0, 2.5);
    // hat(Ad_T xi) = T hat(xi) T^-1 and T exp(xi) T^-1 = exp(Ad_T xi).
    EXPECT_LT((se3::hat(se3::adjoint(T) * xi) - T.matrix() * se3::hat(xi) * T.inverse().matrix()).norm(), 1e-12);
    EXPECT_LT(((T * se3::exp(xi) * T.inverse()).matrix() - se3::exp(se3::adjoint(T) * xi).matrix()).norm(), 1e-11);
  }
}

TEST(Se3, NearZeroTwist) {
  for (double scale : {0.0, 1e-14, 1e-10, 1e-7, 1e-5}) {
    Vector6d xi;
    xi << 0.1, -0.2, 0.3, 0.4, 0.5, -0.6;
    xi *= scale;
    // exp's rotation entries are O(1), so log inherits their absolute rounding (~1e-16)
    // on top of a relative error.
    EXPECT_LE((se3::log(se3::exp(xi)) - xi).norm(), 1e-15 + 1e-12 * scale) << scale;
  }
}

TEST(Se3, NearPiTwist) {
  std::mt19937_64 rng(14);
  for (double gap : {1e-9, 1e-6, 1e-3}) {
    for (int i = 0; i < 100; ++i) {
      Vector6d xi;
      xi.head<3>() = testing::random_rotation_vector(rng, 0.0, 1.0);
      xi.tail<3>() = testing::random_unit_vector(rng) * (M_PI - gap);
      const Pose T = se3::exp(xi);
      EXPECT_LT((se3::exp(se3::log(T)).matrix() - T.matrix()).norm(), 1e-8) << gap;
    }
  }
}

TEST(Se3, IsValidRejectsNonRotations) {
  Pose T = Pose::Identity();
  EXPECT_TRUE(se3::is_valid(T));
  T.linear()(0, 0) = 1.01;
  EXPECT_FALSE(se3::is_valid(T));
  T = Pose::Identity();
  T.linear() = -Eigen::Matrix3d::Identity();  // a reflection: det -1
  EXPECT_FALSE(se3::is_valid(T));
  T = Pose::Identity();
  T.translation().x() = std::nan("");
  EXPECT_FALSE(se3::is_valid(T));
}

}  // namespace
}  // namespace camstick
