// Conversion of decoded messages to core types: what is refused, what is converted, and
// the round trips to messages.
#include "drivers/ros2/message_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.h"
#include "drivers/ros1/covariance_convention.h"
#include "tests/support/random_poses.h"

namespace camstick::ros2 {
namespace {

TEST(MessageChecks, StampsRoundTripToTheNanosecond) {
  for (std::int64_t ns : {std::int64_t{0}, std::int64_t{1}, std::int64_t{1'703'549'740'123'456'789}, std::int64_t{-1},
                          std::int64_t{-1'500'000'000}}) {
    const msg::Time t = time_from_ns(ns);
    EXPECT_LT(t.nanosec, 1'000'000'000u);
    EXPECT_EQ(*stamp_ns(t).value, ns);
  }
  EXPECT_EQ(time_from_ns(-1).sec, -1);
  EXPECT_EQ(time_from_ns(-1).nanosec, 999'999'999u);
  EXPECT_THROW(time_from_ns(std::int64_t{1} << 62), InputError);
  const Checked<std::int64_t> bad = stamp_ns({0, 1'000'000'000u});
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.refusal.reason, "nanosec_out_of_range");
}

TEST(MessageChecks, PosesRoundTripAndQuaternionsWithinToleranceAreNormalised) {
  std::mt19937_64 rng(26);
  for (int i = 0; i < 1000; ++i) {
    const Pose T = testing::random_pose(rng);
    const Checked<Pose> back = pose_from_msg(pose_to_msg(T));
    ASSERT_TRUE(back);
    // R -> q -> R rounds a few times: some ulp of entries of magnitude <= 2 m.
    EXPECT_LT((back.value->matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-14);
    const Checked<Pose> tf = pose_from_msg(transform_to_msg(T));
    EXPECT_LT((tf.value->matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-14);
  }
  // |q| = 1 + 5e-7: within 1e-6, normalised to an exact rotation.
  const double s = 1.0 + 5e-7;
  const Checked<Pose> near = pose_from_msg(msg::Pose{{0, 0, 0}, {0, 0, 0, s}});
  ASSERT_TRUE(near);
  EXPECT_EQ(near.value->linear(), Eigen::Matrix3d::Identity());
}

TEST(MessageChecks, RefusesWhatIsNotAPose) {
  const auto reason = [](const msg::Pose& p) {
    const Checked<Pose> c = pose_from_msg(p);
    return c ? std::string("accepted") : c.refusal.reason + " | " + c.refusal.detail;
  };
  EXPECT_EQ(reason({{NAN, 0, 0}, {}}), "non_finite_position | position: (nan, 0, 0) (expected finite)");
  EXPECT_EQ(reason({{0, 0, 0}, {0, 0, INFINITY, 1}}).substr(0, 22), "non_finite_orientation");
  EXPECT_EQ(reason({{0, 0, 0}, {0, 0, 0, 1.00001}}),
            "non_unit_quaternion | orientation: |q| = 1.00001 (expected 1 within 1e-06)");
  EXPECT_EQ(reason({{0, 0, 0}, {0, 0, 0, 0}}).substr(0, 19), "non_unit_quaternion");
}

TEST(MessageChecks, PoseSamplesCarryTheStampAndTheBodyFrameCovariance) {
  std::mt19937_64 rng(7);
  const Pose T = testing::random_pose(rng);
  Matrix6d body = Matrix6d::Identity() * 1e-6;
  body(0, 3) = body(3, 0) = 2e-7;
  const std::int64_t origin = 1'703'549'740'000'000'000;
  const msg::PoseWithCovarianceStamped m = pose_with_covariance_msg(T, body, 12.345678901, origin, "world");
  EXPECT_EQ(m.header.stamp.sec, 1703549752);
  EXPECT_EQ(m.header.stamp.nanosec, 345678901u);
  const Checked<PoseSample> s = sample_from_msg(m, 2, origin);
  ASSERT_TRUE(s);
  EXPECT_EQ(s.value->device, 2);
  EXPECT_NEAR(s.value->t_s, 12.345678901, 1e-12);
  ASSERT_TRUE(s.value->covariance);
  EXPECT_LT((*s.value->covariance - body).cwiseAbs().maxCoeff(), 1e-20);
  // The message holds ROS's parent-frame convention, not the body frame.
  const Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> ros(m.pose.covariance.data());
  EXPECT_LT((Matrix6d(ros) - drivers::ros_covariance_from_body(T, body)).cwiseAbs().maxCoeff(), 1e-20);

  msg::PoseWithCovarianceStamped unknown = m;
  unknown.pose.covariance.fill(0.0);
  EXPECT_FALSE(sample_from_msg(unknown, 1, origin).value->covariance);
  msg::PoseWithCovarianceStamped asymmetric = m;
  asymmetric.pose.covariance[1] = 1e-3;
  EXPECT_EQ(sample_from_msg(asymmetric, 1, origin).refusal.reason, "asymmetric_covariance");
  msg::PoseWithCovarianceStamped negative = m;
  negative.pose.covariance[14] = -1e-6;
  EXPECT_EQ(sample_from_msg(negative, 1, origin).refusal.reason, "negative_variance");
  msg::PoseWithCovarianceStamped nan = m;
  nan.pose.covariance[35] = NAN;
  EXPECT_EQ(sample_from_msg(nan, 1, origin).refusal.reason, "non_finite_covariance");
}

TEST(MessageChecks, ImuAndTransformSamples) {
  const std::int64_t origin = 1'000'000'000;
  ImuSample in;
  in.t_s = 0.5;
  in.device = 1;
  in.gyro_rad_s = {0.1, 0.2, 0.3};
  in.accel_m_s2 = {0, 0, 9.81};
  const msg::Imu m = imu_msg(in, origin, "imu_1");
  EXPECT_EQ(m.orientation_covariance[0], -1.0);
  const Checked<ImuSample> back = imu_from_msg(m, 1, origin);
  ASSERT_TRUE(back);
  EXPECT_EQ(back.value->t_s, 0.5);
  EXPECT_EQ(back.value->gyro_rad_s, in.gyro_rad_s);
  EXPECT_EQ(back.value->accel_m_s2, in.accel_m_s2);
  msg::Imu bad = m;
  bad.linear_acceleration.z = NAN;
  EXPECT_EQ(imu_from_msg(bad, 1, origin).refusal.reason, "non_finite_imu");

  const Pose T = Pose(Eigen::Translation3d(1, 2, 3));
  const msg::TransformStamped t = transform_stamped_msg(T, 2.0, origin, "world", "controller_1");
  EXPECT_EQ(t.child_frame_id, "controller_1");
  const Checked<PoseSample> s = sample_from_msg(t, 1, origin);
  ASSERT_TRUE(s);
  EXPECT_EQ(s.value->t_s, 2.0);
  EXPECT_EQ(s.value->T_W_H.translation(), Eigen::Vector3d(1, 2, 3));
  const Checked<PoseSample> p = sample_from_msg(pose_stamped_msg(T, 3.0, origin, "world"), 2, origin);
  EXPECT_EQ(p.value->t_s, 3.0);
}

TEST(MessageChecks, CameraInfoOfTheFisheyeModelRoundTripsOthersAreRefused) {
  FisheyeCamera camera;
  camera.distortion = {-0.01, 0.002, -0.0003, 0.00004};
  const msg::CameraInfo m = camera_info_msg(camera, 1.0, 0, "camera");
  const Checked<FisheyeCamera> back = camera_from_msg(m);
  ASSERT_TRUE(back) << back.refusal.detail;
  EXPECT_EQ(back.value->fx_px, camera.fx_px);
  EXPECT_EQ(back.value->cy_px, camera.cy_px);
  EXPECT_EQ(back.value->distortion, camera.distortion);
  EXPECT_EQ(back.value->width_px, camera.width_px);

  msg::CameraInfo plumb_bob = m;
  plumb_bob.distortion_model = "plumb_bob";
  plumb_bob.d.push_back(0);
  EXPECT_EQ(camera_from_msg(plumb_bob).refusal.reason, "unsupported_distortion_model");
  msg::CameraInfo skew = m;
  skew.k[1] = 0.5;
  EXPECT_EQ(camera_from_msg(skew).refusal.reason, "camera_skew");
  msg::CameraInfo binned = m;
  binned.binning_x = 2;
  EXPECT_EQ(camera_from_msg(binned).refusal.reason, "binning_or_roi");
  msg::CameraInfo nan = m;
  nan.d[2] = NAN;
  EXPECT_EQ(camera_from_msg(nan).refusal.reason, "non_finite_intrinsics");
  msg::CameraInfo no_focal = m;
  no_focal.k[0] = -1;
  EXPECT_EQ(camera_from_msg(no_focal).refusal.reason, "invalid_intrinsics");
}

}  // namespace
}  // namespace camstick::ros2
