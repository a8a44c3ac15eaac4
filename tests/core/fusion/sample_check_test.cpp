#include "core/fusion/sample_check.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::fusion {
namespace {

PoseSample good(double t = 1.0, int device = 1) {
  return {t, device, se3::from_rt(so3::exp(Eigen::Vector3d(0.3, -0.2, 0.1)), Eigen::Vector3d(1, 2, 3)), std::nullopt,
          true};
}

TEST(SampleCheck, AcceptsAGoodSampleAndNamesEveryContentFault) {
  EXPECT_FALSE(check_content(good()));
  PoseSample s = good();
  s.valid = false;
  EXPECT_EQ(check_content(s), Rejection::kFlaggedInvalid);
  s = good(1.0, 3);
  EXPECT_EQ(check_content(s), Rejection::kUnknownDevice);
  s = good();
  s.T_W_H.translation().y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check_content(s), Rejection::kNonFinite);
  s = good(std::numeric_limits<double>::infinity());
  EXPECT_EQ(check_content(s), Rejection::kNonFinite);
  // A quaternion of norm 1.001 turned into a matrix as if it were unit.
  s = good();
  Eigen::Quaterniond q(s.T_W_H.linear());
  q.coeffs() *= 1.001;
  s.T_W_H.linear() = q.toRotationMatrix();
  EXPECT_EQ(check_content(s), Rejection::kInvalidRotation);
  s = good();
  s.T_W_H.linear() = -s.T_W_H.linear();  // orthonormal, det -1
  EXPECT_EQ(check_content(s), Rejection::kInvalidRotation);
  s = good();
  s.covariance = Matrix6d::Identity();
  EXPECT_FALSE(check_content(s));
  (*s.covariance)(0, 1) = 0.5;  // not symmetric
  EXPECT_EQ(check_content(s), Rejection::kBadCovariance);
  s.covariance = -Matrix6d::Identity();  // not positive definite
  EXPECT_EQ(check_content(s), Rejection::kBadCovariance);
}

TEST(SampleCheck, OrderCheckRefusesRepeatsAndEarlierStamps) {
  OrderCheck order;
  EXPECT_FALSE(order.admit(1.0, 1));
  EXPECT_FALSE(order.admit(1.0, 2));  // the other controller at the same stamp is fine
  EXPECT_EQ(order.admit(1.0, 1), Rejection::kRepeatedTimestamp);
  EXPECT_FALSE(order.admit(1.004, 1));
  EXPECT_EQ(order.admit(1.002, 2), Rejection::kOutOfOrder);  // earlier than the newest
  EXPECT_EQ(order.admit(0.5, 1), Rejection::kOutOfOrder);
  order.advance(2.0);
  EXPECT_EQ(order.admit(1.5, 2), Rejection::kOutOfOrder);
  EXPECT_FALSE(order.admit(2.0, 2));
}

TEST(SampleCheck, CountersNameEveryReason) {
  FusionCounters c;
  c.count(Rejection::kOutlier);
  c.count(Rejection::kOutlier);
  c.count(Rejection::kNonFinite);
  EXPECT_EQ(c.total_rejected(), 3);
  EXPECT_EQ(c[Rejection::kOutlier], 2);
  const auto by_reason = c.rejected_by_reason();
  EXPECT_EQ(by_reason.size(), static_cast<size_t>(kRejectionCount));
  EXPECT_EQ(by_reason.at("outlier"), 2);
  EXPECT_EQ(by_reason.at("non_finite"), 1);
  EXPECT_EQ(by_reason.at("repeated_timestamp"), 0);
}

}  // namespace
}  // namespace camstick::fusion
