#include "sim/imu/imu_csv.h"

#include <fmt/format.h>

#include <iterator>

namespace camstick::sim::imu {

std::string format_imu_csv(const std::vector<ImuSample>& samples, const std::string& origin) {
  std::string out = "# " + origin + "\n";
  out += "t_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2\n";
  out.reserve(out.size() + samples.size() * 110);
  for (const ImuSample& s : samples) {
    fmt::format_to(std::back_inserter(out), "{:.9f},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}\n", s.t_s,
                   s.gyro_rad_s.x(), s.gyro_rad_s.y(), s.gyro_rad_s.z(), s.accel_m_s2.x(), s.accel_m_s2.y(),
                   s.accel_m_s2.z());
  }
  return out;
}

}  // namespace camstick::sim::imu
