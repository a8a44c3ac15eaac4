// Reading a long ROS 2 recording (issue 26, "Scale"): an MCAP file of 2 x 250 Hz
// tf2_msgs/TFMessage and 2 x 1 kHz sensor_msgs/Imu, as libsurvive_ros2 publishes them,
// written by camstick's MCAP writer into a temporary file (not timed), then streamed by
// the MCAP reader with every message decoded (what an import does). Arguments: recording
// minutes, chunk compression (0: none, rosbag2's default; 1: zstd). Counters: file MB/s
// (bytes_per_second), CDR MB/s (the messages' bytes, decompressed), messages/s, the
// process's peak resident memory while reading (peak_rss_MB: the kernel's VmHWM, reset
// before reading) and its growth above the resident memory before opening the file
// (peak_rss_growth_MB), the file size. Memory that does not grow with the file shows as
// the same peak for 10 and 60 minutes. Run:
//   build/bench/camstick_bench --benchmark_filter=Ros2McapRead
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "drivers/ros2/mcap_reader.h"
#include "drivers/ros2/mcap_writer.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/ros2/message_codec.h"

namespace {

using namespace camstick::ros2;

/// kB of a /proc/self/status field ("VmHWM", "VmRSS").
long status_kb(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  }
  return -1;
}

void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

void write_recording(const std::filesystem::path& path, int minutes, McapCompression compression) {
  McapWriterOptions options;
  options.compression = compression;
  options.zstd_level = 1;
  McapWriter w(path, options);
  w.add_topic({"/tf", "tf2_msgs/msg/TFMessage", QosProfile::publisher_default()});
  w.add_topic({"/imu_1", "sensor_msgs/msg/Imu", QosProfile::publisher_default()});
  w.add_topic({"/imu_2", "sensor_msgs/msg/Imu", QosProfile::publisher_default()});
  std::mt19937_64 rng(26);
  std::normal_distribution<double> noise(0.0, 1e-3);
  const std::int64_t origin = 1'703'549'740'000'000'000;
  const std::int64_t end = origin + std::int64_t{minutes} * 60'000'000'000;
  msg::Imu imu;
  imu.orientation_covariance[0] = -1;
  msg::TFMessage tf{{msg::TransformStamped{}}};
  for (std::int64_t t = origin; t < end; t += 1'000'000) {  // 1 kHz IMUs, tf every 4 ms per tracker
    for (int d = 1; d <= 2; ++d) {
      imu.header = {time_from_ns(t), "LHR-" + std::to_string(d) + "_imu"};
      imu.angular_velocity = {noise(rng), noise(rng), noise(rng)};
      imu.linear_acceleration = {noise(rng), noise(rng), 9.81 + noise(rng)};
      w.write("/imu_" + std::to_string(d), t + 200'000, encode_cdr(imu));
      if ((t - origin) % 4'000'000 == (d - 1) * 2'000'000) {
        const double a = 1e-9 * static_cast<double>(t - origin);
        tf.transforms[0].header = {time_from_ns(t), "libsurvive_world"};
        tf.transforms[0].child_frame_id = "LHR-" + std::to_string(d);
        tf.transforms[0].transform = {{std::sin(a) + noise(rng), std::cos(a), 1.2},
                                      {0, 0, std::sin(a / 2), std::cos(a / 2)}};
        w.write("/tf", t + 300'000, encode_cdr(tf));
      }
    }
  }
  w.close();
}

void Ros2McapRead(benchmark::State& state) {
  const int minutes = static_cast<int>(state.range(0));
  const McapCompression compression = state.range(1) == 1 ? McapCompression::kZstd : McapCompression::kNone;
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("camstick_ros2_bench_" + std::to_string(minutes) + "_" + std::to_string(state.range(1)) + ".mcap");
  write_recording(path, minutes, compression);
  const double file_bytes = static_cast<double>(std::filesystem::file_size(path));
  std::uint64_t messages = 0;
  double cdr_bytes = 0;
  long growth_kb = 0;
  long peak_kb = 0;
  for (auto _ : state) {
    const long before_kb = status_kb("VmRSS");
    reset_peak_rss();
    McapReader reader(path);
    std::uint64_t n = 0;
    double checksum = 0;
    while (const BagMessage* m = reader.next()) {
      const DecodedMessage decoded = m->decode();
      if (const auto* i = std::get_if<msg::Imu>(&decoded)) checksum += i->linear_acceleration.z;
      cdr_bytes += static_cast<double>(m->cdr.size());
      ++n;
    }
    benchmark::DoNotOptimize(checksum);
    messages = n;
    peak_kb = std::max(peak_kb, status_kb("VmHWM"));
    growth_kb = std::max(growth_kb, status_kb("VmHWM") - before_kb);
  }
  std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<std::int64_t>(file_bytes) * state.iterations());
  state.counters["messages_per_s"] =
      benchmark::Counter(static_cast<double>(messages) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["messages"] = static_cast<double>(messages);
  state.counters["file_MB"] = file_bytes / 1e6;
  state.counters["cdr_MB_per_s"] = benchmark::Counter(cdr_bytes / 1e6, benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = static_cast<double>(peak_kb) / 1e3;
  state.counters["peak_rss_growth_MB"] = static_cast<double>(growth_kb) / 1e3;
}

BENCHMARK(Ros2McapRead)
    ->Args({10, 0})
    ->Args({60, 0})
    ->Args({10, 1})
    ->Args({60, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
