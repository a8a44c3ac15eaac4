#pragma once
// A long ROS 2 recording shaped as libsurvive_ros2 publishes it (docs/ros2_bags.md): two
// trackers on /tf at 250 Hz each (libsurvive_world -> LHR-1, LHR-2, one TFMessage per
// sample), both IMUs on /libsurvive/imu at 1 kHz each (frame_id LHR-1_imu, LHR-2_imu), the
// base stations and the user's world -> libsurvive_world on /tf_static. Written by
// camstick's MCAP writer, chunks uncompressed (rosbag2's default) or zstd. Returns the
// bytes of the messages' CDR (what a compressed file holds once decompressed).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include "drivers/ros2/mcap_writer.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/ros2/message_codec.h"

namespace camstick::bench {

inline std::uint64_t write_libsurvive_recording(const std::filesystem::path& path, int minutes,
                                                ros2::McapCompression compression) {
  using namespace camstick::ros2;
  McapWriterOptions options;
  options.compression = compression;
  options.zstd_level = 1;
  McapWriter w(path, options);
  w.add_topic({"/tf_static", "tf2_msgs/msg/TFMessage", QosProfile::static_broadcaster()});
  w.add_topic({"/tf", "tf2_msgs/msg/TFMessage", QosProfile::publisher_default()});
  w.add_topic({"/libsurvive/imu", "sensor_msgs/msg/Imu", QosProfile::publisher_default()});
  std::mt19937_64 rng(26);
  std::normal_distribution<double> noise(0.0, 1e-3);
  const std::int64_t origin = 1'703'549'740'000'000'000;
  const std::int64_t end = origin + std::int64_t{minutes} * 60'000'000'000;
  msg::TFMessage statics;
  statics.transforms.resize(3);
  statics.transforms[0] = {{time_from_ns(origin), "world"}, "libsurvive_world", {{0.5, -1.0, 0.2}, {0, 0, 0.6, 0.8}}};
  statics.transforms[1] = {{time_from_ns(origin), "libsurvive_world"}, "LHB-1", {{2, 0, 2.3}, {0, 0, 0, 1}}};
  statics.transforms[2] = {{time_from_ns(origin), "libsurvive_world"}, "LHB-2", {{-2, 0, 2.3}, {0, 0, 1, 0}}};
  std::uint64_t bytes = 0;
  const auto write = [&](const char* topic, std::int64_t log_ns, const std::vector<std::uint8_t>& cdr) {
    w.write(topic, log_ns, cdr);
    bytes += cdr.size();
  };
  write("/tf_static", origin, encode_cdr(statics));
  msg::Imu imu;
  imu.orientation_covariance[0] = -1;
  msg::TFMessage tf{{msg::TransformStamped{}}};
  for (std::int64_t t = origin; t < end; t += 1'000'000) {  // 1 kHz IMUs, tf every 4 ms per tracker
    for (int d = 1; d <= 2; ++d) {
      imu.header = {time_from_ns(t + d * 100'000), "LHR-" + std::to_string(d) + "_imu"};
      imu.angular_velocity = {noise(rng), noise(rng), noise(rng)};
      imu.linear_acceleration = {noise(rng), noise(rng), 9.81 + noise(rng)};
      write("/libsurvive/imu", t + 200'000 + d, encode_cdr(imu));
      if ((t - origin) % 4'000'000 == (d - 1) * 2'000'000) {
        const double a = 1e-9 * static_cast<double>(t - origin);
        tf.transforms[0].header = {time_from_ns(t), "libsurvive_world"};
        tf.transforms[0].child_frame_id = "LHR-" + std::to_string(d);
        tf.transforms[0].transform = {{std::sin(a) + noise(rng), std::cos(a), 1.2},
                                      {0, 0, std::sin(a / 2), std::cos(a / 2)}};
        write("/tf", t + 300'000, encode_cdr(tf));
      }
    }
  }
  w.close();
  return bytes;
}

}  // namespace camstick::bench
