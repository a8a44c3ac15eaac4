// Message conversions against independent computations: the ROS covariance convention is
// checked by perturbing a pose in camstick's body frame and measuring the perturbation in
// ROS's terms (parent-frame position, rotation vector about fixed axes) directly.
#include "drivers/ros1/conversions.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "drivers/ros1/covariance_convention.h"

namespace camstick::drivers {
namespace {

Pose some_pose() {
  return se3::from_tq(Eigen::Vector3d(0.4, -1.2, 1.35), Eigen::Quaterniond(0.3, -0.5, 0.6, 0.55).normalized());
}

TEST(RosConversions, StampsRoundTripToTheNanosecond) {
  const std::int64_t origin = 1765000000LL * 1000000000LL;
  for (const double t : {0.0, 0.004, 1.0 / 250.0 * 7919, 123.456789012, 3599.999999999}) {
    const ros::Time stamp = stamp_at(t, origin);
    EXPECT_EQ(to_ns(stamp) - origin, std::llround(t * 1e9));
    EXPECT_EQ(std::llround(seconds_since(stamp, origin) * 1e9), std::llround(t * 1e9));
  }
  // Near 1.7e9 s a double of seconds has only about 0.24 us resolution; through the
  // origin the ns survive.
  const ros::Time odd = time_from_ns(origin + 7);
  EXPECT_EQ(std::llround(seconds_since(odd, origin) * 1e9), 7);
}

TEST(RosConversions, PoseRoundTrip) {
  const Pose T = some_pose();
  const Pose back = pose_from_msg(pose_to_msg(T));
  EXPECT_LT((back.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  const Pose back_tf = pose_from_msg(transform_to_msg(T));
  EXPECT_LT((back_tf.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(RosConversions, NonUnitQuaternionIsNotRepaired) {
  geometry_msgs::Pose m = pose_to_msg(some_pose());
  m.orientation.x *= 1.1;
  m.orientation.y *= 1.1;
  m.orientation.z *= 1.1;
  m.orientation.w *= 1.1;
  EXPECT_FALSE(se3::is_valid(pose_from_msg(m), 1e-6));
}

TEST(RosConversions, CovarianceJacobianMatchesTheRosPerturbationToFirstOrder) {
  // A body-frame perturbation xi of T, measured as ROS defines it: dp = p' - p (parent
  // frame), dtheta = log(R' R^T) (fixed axes). To first order [dp; dtheta] = J xi with
  // J = diag(R, R); with |xi| = 1e-6 the second-order rest is ~1e-12 (times the 1.7 m
  // lever of the translation), far below the 1e-10 tolerance.
  const Pose T = some_pose();
  const Matrix6d identity = Matrix6d::Identity();
  const Matrix6d J = ros_covariance_from_body(T, identity);  // J I J^T = J J^T
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal(0.0, 1e-6);
  for (int trial = 0; trial < 20; ++trial) {
    Vector6d xi;
    for (int i = 0; i < 6; ++i) xi(i) = normal(random);
    const Pose perturbed = T * se3::exp(xi);
    Vector6d ros_delta;
    ros_delta.head<3>() = perturbed.translation() - T.translation();
    ros_delta.tail<3>() = so3::log(perturbed.linear() * T.linear().transpose());
    Matrix6d R2 = Matrix6d::Zero();
    R2.topLeftCorner<3, 3>() = T.linear();
    R2.bottomRightCorner<3, 3>() = T.linear();
    EXPECT_LT((ros_delta - R2 * xi).norm(), 1e-10);
  }
  EXPECT_LT((J - Matrix6d::Identity()).norm(), 1e-12);  // R R^T per block: the identity
}

TEST(RosConversions, CovarianceFollowsTheRotationAndRoundTrips) {
  const Pose T = some_pose();
  Matrix6d body = Matrix6d::Zero();
  body.diagonal() << 1e-6, 4e-6, 9e-6, 1e-4, 4e-4, 9e-4;  // anisotropic, so that the rotation shows
  body(0, 3) = body(3, 0) = 2e-6;
  const Matrix6d ros = ros_covariance_from_body(T, body);
  const Eigen::Matrix3d R = T.linear();
  EXPECT_LT((ros.topLeftCorner<3, 3>() - R * body.topLeftCorner<3, 3>() * R.transpose()).norm(), 1e-18);
  EXPECT_LT((ros.bottomRightCorner<3, 3>() - R * body.bottomRightCorner<3, 3>() * R.transpose()).norm(), 1e-16);
  EXPECT_LT((body_covariance_from_ros(T, ros) - body).norm(), 1e-18);

  // Through the message and back into a sample.
  const auto msg = pose_with_covariance_msg(T, body, 2.5, 1000000000LL, "world");
  EXPECT_NEAR(msg.pose.covariance[0], ros(0, 0), 1e-20);
  EXPECT_NEAR(msg.pose.covariance[6 * 3 + 0], ros(3, 0), 1e-20);
  const PoseSample s = sample_from_msg(msg, 2, 1000000000LL);
  ASSERT_TRUE(s.covariance.has_value());
  EXPECT_LT((*s.covariance - body).norm(), 1e-16);
  EXPECT_EQ(s.device, 2);
  EXPECT_EQ(std::llround(s.t_s * 1e9), 2500000000LL);
}

TEST(RosConversions, AllZeroCovarianceMeansUnknown) {
  geometry_msgs::PoseWithCovarianceStamped msg;
  msg.header.stamp = time_from_ns(3000000000LL);
  msg.pose.pose = pose_to_msg(some_pose());
  EXPECT_FALSE(sample_from_msg(msg, 1, 0).covariance.has_value());
}

TEST(RosConversions, ImuSampleRoundTripsWithUnknownOrientation) {
  ImuSample in;
  in.t_s = 12.345678901;
  in.device = 2;
  in.gyro_rad_s = {0.1, -0.2, 0.3};
  in.accel_m_s2 = {0.5, -0.25, 9.81};
  const std::int64_t origin_ns = 1700000000LL * 1000000000LL;
  const sensor_msgs::Imu msg = imu_msg(in, origin_ns, "controller_2");
  EXPECT_EQ(msg.orientation_covariance[0], -1.0);  // REP 145: no orientation estimate
  EXPECT_EQ(msg.header.frame_id, "controller_2");
  const ImuSample out = imu_from_msg(msg, 2, origin_ns);
  EXPECT_NEAR(out.t_s, in.t_s, 1e-9);
  EXPECT_EQ(out.device, 2);
  EXPECT_EQ(out.gyro_rad_s, in.gyro_rad_s);
  EXPECT_EQ(out.accel_m_s2, in.accel_m_s2);
}

}  // namespace
}  // namespace camstick::drivers
