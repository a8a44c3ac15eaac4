#include "core/geometry/so3.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/random_poses.h"

namespace camstick {
namespace {

constexpr int kTrials = 1000;

TEST(So3, HatIsTheCrossProduct) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Vector3d a = testing::random_rotation_vector(rng, 0.0, 5.0);
    const Eigen::Vector3d b = testing::random_rotation_vector(rng, 0.0, 5.0);
    EXPECT_LT((so3::hat(a) * b - a.cross(b)).norm(), 1e-14);
    EXPECT_LT((so3::vee(so3::hat(a)) - a).norm(), 1e-15);
  }
}

TEST(So3, ExpIsARotationAndLogInvertsIt) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Vector3d phi = testing::random_rotation_vector(rng, 0.0, M_PI - 1e-6);
    const Eigen::Matrix3d R = so3::exp(phi);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    // Agrees with Eigen's independent AngleAxis.
    EXPECT_LT((R - Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix()).norm(), 1e-14);
    EXPECT_LT((so3::log(R) - phi).norm(), 1e-9) << "phi = " << phi.transpose();
  }
}

TEST(So3, ConjugationRotatesTheRotationVector) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Matrix3d R = so3::exp(testing::random_rotation_vector(rng, 0.0, M_PI));
    const Eigen::Vector3d phi = testing::random_rotation_vector(rng, 0.0, 3.0);
    EXPECT_LT((R * so3::exp(phi) * R.transpose() - so3::exp(R * phi)).norm(), 1e-13);
  }
}

TEST(So3, NearZeroAngleRoundTrip) {
  for (double angle : {0.0, 1e-15, 1e-12, 1e-9, 1e-7, 1e-5, 1.0001e-5, 1e-3}) {
    const Eigen::Vector3d phi = Eigen::Vector3d(0.3, -0.5, 0.81).normalized() * angle;
    const Eigen::Matrix3d R = so3::exp(phi);
    // Relative accuracy: the log must keep the digits of tiny angles.
    EXPECT_LE((so3::log(R) - phi).norm(), 1e-12 * std::max(angle, 1e-300) + 1e-300) << angle;
    EXPECT_NEAR(so3::angle(R), angle, 1e-15 + 1e-12 * angle);
  }
}

TEST(So3, SmallAngleSeriesAreConsistentToMachinePrecisionAndMeetTheClosedForms) {
  // Below 1e-2 rad exp, log and the Jacobians use series; each is checked against an
  // identity that ties it to another one, and at the switch against the closed forms.
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.81).normalized();
  for (double angle : {1e-7, 1e-5, 1e-4, 1e-3, 3e-3, 9.99e-3}) {
    const Eigen::Vector3d phi = axis * angle;
    const Eigen::Matrix3d R = so3::exp(phi);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-15) << angle;
    // The asin series of log against the sin and cos series of exp: relative 1e-15.
    EXPECT_LE((so3::log(R) - phi).norm(), 1e-15 * angle) << angle;
    // Jl Jl^-1 = I ties (1 - cos)/theta^2 and (theta - sin)/theta^3 to the cot series.
    EXPECT_LT((so3::left_jacobian(phi) * so3::left_jacobian_inverse(phi) - Eigen::Matrix3d::Identity()).norm(), 1e-15)
        << angle;
    // Eigen's AngleAxis evaluates sin and cos: the same rotation to rounding, a few
    // roundings of 0.5 ulp(1) = 1.1e-16 in each of 9 entries of size <= 1 (Frobenius 3x).
    EXPECT_LT((R - Eigen::AngleAxisd(angle, axis).toRotationMatrix()).norm(), 3 * 2 * 1.1e-16) << angle;
  }
  // Across the switch at 1e-2 rad the two forms meet: the closed forms' own cancellation
  // there is 1.1e-16 / (1 - cos(1e-2)) ~ 2e-12 of a coefficient, which multiplies
  // |Phi^2| = 1e-4; with the rounding of I + ... (a few 1.1e-16) the matrices differ by
  // well under 1e-15.
  for (auto f : {&so3::exp, &so3::left_jacobian, &so3::left_jacobian_inverse}) {
    const Eigen::Matrix3d below = f(axis * std::nextafter(1e-2, 0.0)), above = f(axis * 1e-2);
    EXPECT_LT((below - above).norm(), 1e-15);
  }
  // log switches where sin(theta) = 1e-2: both sides invert exp to 1e-15 relative.
  for (double angle : {std::nextafter(std::asin(1e-2), 0.0), std::nextafter(std::asin(1e-2), 1.0)}) {
    const Eigen::Vector3d phi = axis * angle;
    EXPECT_LE((so3::log(so3::exp(phi)) - phi).norm(), 1e-15 * angle) << angle;
  }
}

TEST(So3, NearPiAngleRoundTrip) {
  std::mt19937_64 rng(4);
  for (double gap : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) {
    for (int i = 0; i < 100; ++i) {
      const Eigen::Vector3d axis = testing::random_unit_vector(rng);
      const Eigen::Vector3d phi = axis * (M_PI - gap);
      const Eigen::Vector3d back = so3::log(so3::exp(phi));
      EXPECT_NEAR(back.norm(), M_PI - gap, 1e-9) << gap;
      // At exactly pi the axis sign is ambiguous: both give the same rotation.
      const double axis_error = std::min((back - phi).norm(), (back + phi).norm());
      EXPECT_LT(gap == 0.0 ? axis_error : (back - phi).norm(), 1e-7) << gap;
      EXPECT_LT((so3::exp(back) - so3::exp(phi)).norm(), 1e-12);
    }
  }
}

TEST(So3, JacobiansMatchNumericalDerivatives) {
  std::mt19937_64 rng(5);
  const double h = 1e-6;
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Vector3d phi = testing::random_rotation_vector(rng, 0.0, 3.0);
    const Eigen::Matrix3d Jr = so3::right_jacobian(phi);
    const Eigen::Matrix3d Jl = so3::left_jacobian(phi);
    Eigen::Matrix3d Jr_numeric, Jl_numeric;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * h;
      // exp(phi + d) = exp(phi) exp(Jr d) = exp(Jl d) exp(phi)
      Jr_numeric.col(k) = (so3::log(so3::exp(phi).transpose() * so3::exp(phi + d)) -
                           so3::log(so3::exp(phi).transpose() * so3::exp(phi - d))) / (2 * h);
      Jl_numeric.col(k) = (so3::log(so3::exp(phi + d) * so3::exp(phi).transpose()) -
                           so3::log(so3::exp(phi - d) * so3::exp(phi).transpose())) / (2 * h);
    }
    // Central differences: truncation O(h^2) ~ 1e-12, rounding ~ eps / h ~ 1e-10.
    EXPECT_LT((Jr - Jr_numeric).norm(), 1e-8);
    EXPECT_LT((Jl - Jl_numeric).norm(), 1e-8);
    EXPECT_LT((so3::right_jacobian_inverse(phi) * Jr - Eigen::Matrix3d::Identity()).norm(), 1e-10);
    EXPECT_LT((so3::left_jacobian_inverse(phi) * Jl - Eigen::Matrix3d::Identity()).norm(), 1e-10);
  }
}

TEST(So3, ProjectToRotationRecoversANoisyRotation) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Matrix3d R = so3::exp(testing::random_rotation_vector(rng, 0.0, M_PI));
    const Eigen::Matrix3d projected = so3::project_to_rotation(R + 1e-6 * Eigen::Matrix3d::Random());
    EXPECT_NEAR(projected.determinant(), 1.0, 1e-12);
    EXPECT_LT(so3::angle(R.transpose() * projected), 1e-5);
  }
}

}  // namespace
}  // namespace camstick
