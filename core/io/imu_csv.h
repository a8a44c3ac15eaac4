#pragma once
/// The dataset's IMU stream file, tracking/imu_<device>.csv (device 1, 2: the controllers'
/// IMUs, 0: one beside the camera): optional '#' comment lines (the writer names its
/// origin in one), the header
///   t_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2
/// and one sample a line with strictly increasing stamps: time (s, the clock of the
/// tracking files), angular rate (rad/s) and specific force (m/s^2) in the IMU frame (H1,
/// H2 or C), as core/stream/imu_sample.h defines them. The reader takes the text
/// conventions of text_input.h (BOM, CRLF, '+1.5').
#include <string>
#include <vector>

#include "core/stream/imu_sample.h"

namespace camstick::io {

/// The file's text; `origin` goes into the leading comment line.
std::string format_imu_csv(const std::vector<ImuSample>& samples, const std::string& origin);
/// The lines before the first sample (the comment naming `origin`, the column header).
std::string format_imu_csv_header(const std::string& origin);
/// Appends one sample line as format_imu_csv writes it (t_s with 9 decimals, 12
/// significant digits).
void append_imu_csv_line(std::string& out, const ImuSample& sample);

/// The samples of `text`, each with `device` (InputError "SOURCE:LINE: ..." on a bad
/// header, a field that is not a finite number, a wrong field count or a stamp that does
/// not increase).
std::vector<ImuSample> parse_imu_csv(const std::string& text, int device, const std::string& source_name);

}  // namespace camstick::io
