#pragma once
/// One inertial sample of an IMU rigidly mounted on a tracked device: angular rate and
/// specific force in the IMU's own frame, at time t_s (s, the clock of the pose samples).
/// The IMU frame of controller d (device 1 or 2) is that controller's frame H_d; the
/// optional IMU beside the camera (device 0) has the camera frame C. Specific force is
/// what an accelerometer measures: f_I = R_W_I^T (a_W - g_W), with g_W = (0, 0, -9.81)
/// m/s^2 (z up), so an IMU at rest reads +9.81 m/s^2 along its up axis.
#include <Eigen/Core>

namespace camstick {

struct ImuSample {
  double t_s = 0.0;
  int device = 0;  ///< 0 camera, 1 and 2 the controllers
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();    ///< angular rate in I (rad/s)
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();    ///< specific force in I (m/s^2)
};

/// Standard gravity along W's -z (m/s^2).
inline constexpr double kGravity_m_s2 = 9.81;

}  // namespace camstick
