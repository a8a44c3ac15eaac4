// imu-eskf's virtual IMU: the mean of two (three) ideal IMUs on the simulated stick is
// the ideal IMU at their midpoint (centroid) (closed form of a rigid body), one IMU or the
// mean moved elsewhere is off by at most the neglected angular-acceleration term, and
// the filter combines exactly the IMUs that stream by its first pose.
#include "core/fusion/imu_eskf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>

#include "core/fusion/fusion_yaml.h"
#include "sim/motion.h"
#include "sim/scenario.h"
#include "tests/support/scenario_text.h"

namespace camstick::fusion {
namespace {

/// A noise-free IMU at frame F of the stick (what sim/imu/imu_model.h measures without noise).
ImuSample ideal_sample(const sim::Kinematics& k, double t_s, int device) {
  ImuSample s;
  s.t_s = t_s;
  s.device = device;
  s.gyro_rad_s = k.omega_F;
  s.accel_m_s2 = k.T_W_F.linear().transpose() * (k.a_W - Eigen::Vector3d(0.0, 0.0, -kGravity_m_s2));
  return s;
}

struct Stick {
  sim::Scenario scenario = sim::parse_scenario(testing::scenario_text("paper_square.yaml"), "paper_square.yaml");
  std::unique_ptr<sim::Motion> motion = sim::make_motion(scenario, 7);
  Pose T_S_V = [this] {
    Pose T = scenario.stick.T_S_H1;
    T.translation() = 0.5 * (scenario.stick.T_S_H1.translation() + scenario.stick.T_S_H2.translation());
    return T;
  }();
};

TEST(ImuEskfVirtualImu, TheMeanOfTheTwoControllerImusIsTheImuAtTheirMidpoint) {
  const Stick stick;
  ASSERT_GT((stick.scenario.stick.T_S_H1.translation() - stick.scenario.stick.T_S_H2.translation()).norm(), 0.05);
  for (double t = 1.0; t < 60.0; t += 3.7) {
    const ImuSample s1 = ideal_sample(sim::kinematics(*stick.motion, t, stick.scenario.stick.T_S_H1), t, 1);
    const ImuSample s2 = ideal_sample(sim::kinematics(*stick.motion, t, stick.scenario.stick.T_S_H2), t, 2);
    const ImuSample truth = ideal_sample(sim::kinematics(*stick.motion, t, stick.T_S_V), t, 1);
    // The stick frame S as the camera frame: T_C_I = T_S_H.
    const std::array<ImuSample, 2> samples = {s1, s2};
    const std::array<Pose, 2> mountings = {stick.scenario.stick.T_S_H1, stick.scenario.stick.T_S_H2};
    const ImuSample v = combined_imu_sample(samples, mountings, stick.T_S_V);
    EXPECT_LT((v.gyro_rad_s - truth.gyro_rad_s).norm(), 1e-9) << t;
    EXPECT_LT((v.accel_m_s2 - truth.accel_m_s2).norm(), 1e-9) << t;
    EXPECT_EQ(v.t_s, t);
  }
}

TEST(ImuEskfVirtualImu, OneImuMovedToTheMidpointIsOffByTheAngularAccelerationTermAtMost) {
  const Stick stick;
  const double r = 0.5 * (stick.scenario.stick.T_S_H1.translation() - stick.scenario.stick.T_S_H2.translation()).norm();
  for (double t = 1.0; t < 60.0; t += 3.7) {
    const sim::Kinematics at_v = sim::kinematics(*stick.motion, t, stick.T_S_V);
    const ImuSample s2 = ideal_sample(sim::kinematics(*stick.motion, t, stick.scenario.stick.T_S_H2), t, 2);
    const ImuSample truth = ideal_sample(at_v, t, 1);
    const ImuSample moved = moved_imu_sample(s2, stick.scenario.stick.T_S_H2, stick.T_S_V);
    EXPECT_LT((moved.gyro_rad_s - truth.gyro_rad_s).norm(), 1e-9) << t;
    EXPECT_LE((moved.accel_m_s2 - truth.accel_m_s2).norm(), at_v.alpha_F.norm() * r + 1e-9) << t;
  }
}

TEST(ImuEskfVirtualImu, TheMeanOfThreeImusIsTheImuAtTheirCentroidAndMovesToAnyV) {
  const Stick stick;
  const std::array<Pose, 3> mountings = {stick.scenario.stick.T_S_H1, stick.scenario.stick.T_S_H2,
                                         stick.scenario.stick.T_S_C};  // device 1, 2, and 0 beside the camera
  Pose T_S_centroid = mountings[0];
  T_S_centroid.translation() = centroid_of(mountings);
  ASSERT_NEAR(T_S_centroid.translation().z(), stick.scenario.stick.T_S_C.translation().z() / 3.0, 1e-12);
  // V at the controllers' midpoint: the mean is moved from the centroid, 0.3 m above.
  const double r = (T_S_centroid.translation() - stick.T_S_V.translation()).norm();
  ASSERT_GT(r, 0.25);
  double largest_alpha_r = 0.0;
  for (double t = 1.0; t < 60.0; t += 3.7) {
    std::array<ImuSample, 3> samples;
    for (size_t i = 0; i < 3; ++i) samples[i] = ideal_sample(sim::kinematics(*stick.motion, t, mountings[i]), t, 1);
    const ImuSample at_centroid = ideal_sample(sim::kinematics(*stick.motion, t, T_S_centroid), t, 1);
    const ImuSample v = combined_imu_sample(samples, mountings, T_S_centroid);
    EXPECT_LT((v.gyro_rad_s - at_centroid.gyro_rad_s).norm(), 1e-9) << t;
    EXPECT_LT((v.accel_m_s2 - at_centroid.accel_m_s2).norm(), 1e-9) << t;
    const sim::Kinematics at_v = sim::kinematics(*stick.motion, t, stick.T_S_V);
    const ImuSample moved = combined_imu_sample(samples, mountings, stick.T_S_V);
    const ImuSample truth = ideal_sample(at_v, t, 1);
    EXPECT_LT((moved.gyro_rad_s - truth.gyro_rad_s).norm(), 1e-9) << t;
    EXPECT_LE((moved.accel_m_s2 - truth.accel_m_s2).norm(), at_v.alpha_F.norm() * r + 1e-9) << t;
    largest_alpha_r = std::max(largest_alpha_r, at_v.alpha_F.norm() * r);
  }
  EXPECT_GT(largest_alpha_r, 0.0);  // the bound above is not trivially zero
  EXPECT_THROW(combined_imu_sample(std::span<const ImuSample>(), std::span<const Pose>(), stick.T_S_V),
               std::invalid_argument);
}

TEST(ImuEskfVirtualImu, RunsOnThePairExactlyWhenBothControllerImusStream) {
  const Stick stick;
  const FusionOptions options = stick.scenario.fusion_options;
  CameraMeasurement z;
  z.t_s = 0.0;
  z.covariance = 1e-6 * Matrix6d::Identity();
  ImuSample one, two;  // at rest: the accelerometers measure gravity's reaction
  one.device = 1;
  two.device = 2;
  one.accel_m_s2 = two.accel_m_s2 = Eigen::Vector3d(0.0, 0.0, kGravity_m_s2);
  // Both IMUs before the first pose: the state follows their pair.
  ImuEskf both(options);
  both.update_imu(one, stick.scenario.stick.T_S_H1);
  both.update_imu(two, stick.scenario.stick.T_S_H2);
  EXPECT_EQ(both.update(z).status, UpdateOutcome::Status::kInitialized);
  EXPECT_EQ(both.combined_devices(), (std::vector<int>{1, 2}));
  two.t_s = 0.001;
  EXPECT_TRUE(both.update_imu(two, stick.scenario.stick.T_S_H2));
  // One IMU: it alone; the other's samples, arriving after the first pose, are not used.
  ImuEskf single(options);
  single.update_imu(one, stick.scenario.stick.T_S_H1);
  EXPECT_EQ(single.update(z).status, UpdateOutcome::Status::kInitialized);
  EXPECT_TRUE(single.combined_devices().empty());
  EXPECT_FALSE(single.update_imu(two, stick.scenario.stick.T_S_H2));
  // With the camera's IMU (device 0, frame C) before the first pose: all three, in the
  // order 1, 2, 0; a camera IMU that comes after the first pose is not used.
  ImuSample camera = one;
  camera.device = 0;
  ImuEskf three(options);
  three.update_imu(camera, stick.scenario.stick.T_S_C);
  three.update_imu(one, stick.scenario.stick.T_S_H1);
  three.update_imu(two, stick.scenario.stick.T_S_H2);
  EXPECT_EQ(three.update(z).status, UpdateOutcome::Status::kInitialized);
  EXPECT_EQ(three.combined_devices(), (std::vector<int>{1, 2, 0}));
  camera.t_s = 0.001;
  EXPECT_TRUE(three.update_imu(camera, stick.scenario.stick.T_S_C));
  EXPECT_FALSE(both.update_imu(camera, stick.scenario.stick.T_S_C));
  // An IMU that stopped before the first pose is not combined: controller 1 sent once at
  // 0 s, controller 2 still sends at 1 s, when the first pose comes; the filter follows 2.
  ImuEskf stopped(options);
  ImuSample late = two;
  late.t_s = 1.0;
  stopped.update_imu(one, stick.scenario.stick.T_S_H1);
  stopped.update_imu(late, stick.scenario.stick.T_S_H2);
  z.t_s = 1.0;
  EXPECT_EQ(stopped.update(z).status, UpdateOutcome::Status::kInitialized);
  EXPECT_TRUE(stopped.combined_devices().empty());
  late.t_s = 1.001;
  EXPECT_TRUE(stopped.update_imu(late, stick.scenario.stick.T_S_H2));
  one.t_s = 1.001;
  EXPECT_FALSE(stopped.update_imu(one, stick.scenario.stick.T_S_H1));
}

}  // namespace
}  // namespace camstick::fusion
