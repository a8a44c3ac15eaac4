#include "drivers/ros2/import_sinks.h"

#include <fmt/format.h>

#include "core/errors.h"

namespace camstick::ros2 {

namespace {

/// The whole second at or before `ns` (floor, also before the epoch).
std::int64_t whole_second_at_or_before(std::int64_t ns) {
  std::int64_t s = ns / 1'000'000'000;
  if (ns % 1'000'000'000 < 0) --s;
  return s * 1'000'000'000;
}

}  // namespace

void TimeOrigin::set_carried(std::int64_t origin_ns, const std::string& where) {
  if (fixed_ && origin_ns != origin_ns_) {
    throw InputError(
        fmt::format("{}: the carried dataset comes after samples were written with time origin {} ns "
                    "(expected it before them, as camstick's export writes it)",
                    where, origin_ns_));
  }
  origin_ns_ = origin_ns;
  fixed_ = true;
  carried_ = true;
}

void TimeOrigin::saw(std::int64_t stamp_ns) {
  if (!fixed_ && (!earliest_ || stamp_ns < *earliest_)) earliest_ = stamp_ns;
}

std::int64_t TimeOrigin::fix() {
  if (!fixed_) {
    origin_ns_ = earliest_ ? whole_second_at_or_before(*earliest_) : 0;
    fixed_ = true;
  }
  return origin_ns_;
}

PoseSink make_pose_sink(const std::filesystem::path& staging, int controller, const std::string& origin_text,
                        std::int64_t window_ns, TimeOrigin& origin) {
  const std::filesystem::path file = staging / fmt::format("tracking/controller_{}.tum", controller);
  const std::string comment = fmt::format("measured T_W_H{}; {}", controller, origin_text);
  return PoseSink(
      window_ns, origin, [file, comment] { return std::make_unique<io::TumStreamWriter>(file, comment); },
      [](io::TumStreamWriter& w, double t_s, Pose&& T) {
        w.add({t_s, T});
      });
}

ImuSink make_imu_sink(const std::filesystem::path& staging, int device, const std::string& origin_text,
                      std::int64_t window_ns, TimeOrigin& origin) {
  const std::filesystem::path file = staging / fmt::format("tracking/imu_{}.csv", device);
  const std::string comment = fmt::format("IMU of device {}; {}", device, origin_text);
  return ImuSink(
      window_ns, origin, [file, comment] { return std::make_unique<io::ImuCsvStreamWriter>(file, comment); },
      [device](io::ImuCsvStreamWriter& w, double t_s, ImuReading&& r) {
        w.add(ImuSample{t_s, device, r.gyro_rad_s, r.accel_m_s2});
      });
}

ImageSink make_image_sink(const std::filesystem::path& staging, std::int64_t window_ns, TimeOrigin& origin) {
  const std::filesystem::path images = staging / "images";
  return ImageSink(
      window_ns, origin, [images] { return std::make_unique<io::ImagesCsvStreamWriter>(images / "images.csv"); },
      [](io::ImagesCsvStreamWriter& w, double t_s, std::string&& file) {
        w.add({t_s, file});
      },
      [images](std::string&& file) {
        std::error_code ignored;
        std::filesystem::remove(images / file, ignored);
      });
}

}  // namespace camstick::ros2
