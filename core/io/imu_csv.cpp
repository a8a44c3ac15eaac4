#include "core/io/imu_csv.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "core/errors.h"
#include "core/io/text_input.h"

namespace camstick::io {
namespace {
constexpr const char* kHeader = "t_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2";
constexpr int kFields = 7;
}  // namespace

std::string format_imu_csv_header(const std::string& origin) { return "# " + origin + "\n" + kHeader + "\n"; }

void append_imu_csv_line(std::string& out, const ImuSample& s) {
  fmt::format_to(std::back_inserter(out), "{:.9f},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}\n", s.t_s,
                 s.gyro_rad_s.x(), s.gyro_rad_s.y(), s.gyro_rad_s.z(), s.accel_m_s2.x(), s.accel_m_s2.y(),
                 s.accel_m_s2.z());
}

std::string format_imu_csv(const std::vector<ImuSample>& samples, const std::string& origin) {
  std::string out = format_imu_csv_header(origin);
  out.reserve(out.size() + samples.size() * 110);
  for (const ImuSample& s : samples) append_imu_csv_line(out, s);
  return out;
}

std::vector<ImuSample> parse_imu_csv(const std::string& text, int device, const std::string& source_name) {
  std::vector<ImuSample> samples;
  bool header_seen = false;
  for (const TextLine& l : split_lines(text)) {
    const std::string line = trim(l.text);
    if (line.empty() || (line[0] == '#' && !header_seen)) continue;
    if (!header_seen) {
      if (line != kHeader) {
        throw InputError(fmt::format("{}:{}: header '{}' (expected '{}')", source_name, l.number, line, kHeader));
      }
      header_seen = true;
      continue;
    }
    double v[kFields];
    parse_finite_fields(line, v, kFields, source_name, l.number);
    if (!samples.empty() && !(v[0] > samples.back().t_s)) {
      throw InputError(fmt::format("{}:{}: t_s {:.9f} after {:.9f} (expected strictly increasing)", source_name,
                                   l.number, v[0], samples.back().t_s));
    }
    samples.push_back({v[0], device, {v[1], v[2], v[3]}, {v[4], v[5], v[6]}});
  }
  if (!header_seen) throw InputError(fmt::format("{}:1: no header (expected '{}')", source_name, kHeader));
  return samples;
}

}  // namespace camstick::io
