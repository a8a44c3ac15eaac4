#pragma once
/// The dataset's IMU stream file, tracking/imu_<device>.csv (device 1, 2: controllers,
/// 0: beside the camera): a '#' comment line naming its origin, the header
///   t_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2
/// and one sample a line, in time order: angular rate (rad/s) and specific force (m/s^2)
/// in the IMU frame (H1, H2 or C), as core/stream/imu_sample.h defines them.
#include <string>
#include <vector>

#include "core/stream/imu_sample.h"

namespace camstick::sim::imu {

std::string format_imu_csv(const std::vector<ImuSample>& samples, const std::string& origin);

}  // namespace camstick::sim::imu
