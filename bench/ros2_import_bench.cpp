// Importing a long ROS 2 recording (issue 26, "Scale"): `camstick import FILE.mcap --out DIR
// --preset libsurvive_ros2 --trackers LHR-1,LHR-2`, run as a user runs it (the program,
// its launcher's malloc settings included), on a recording of 2 x 250 Hz tf and 2 x 1 kHz
// IMU (bench/ros2_recording.h) of 10 and 60 minutes, chunks uncompressed (rosbag2's
// default) and zstd. Measured: wall time, the file's MB/s, and the import's peak resident
// memory (the child's ru_maxrss from wait4). Memory that does not grow with the recording
// shows as the same peak for 10 and 60 minutes. The recordings are written beforehand (not
// timed) into the system's temporary directory and removed after. One iteration; the table
// goes to CAMSTICK_ROS2_IMPORT_BENCH_OUT (default results/ros2_import of the source tree)
// with the command and commit. CAMSTICK_ROS2_IMPORT_BENCH_MINUTES (default "10,60") sets
// the lengths. Run:
//   build/bench/camstick_bench --benchmark_filter=Ros2Import
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
#include <thread>

#include "bench/ros2_recording.h"
#include "core/io/atomic_file.h"
#include "core/io/output_set.h"
#include "core/system/spawn.h"
#include "core/version.h"

namespace {

namespace fs = std::filesystem;

struct ImportRun {
  int minutes = 0;
  std::string compression;
  double file_mb = 0, message_mb = 0, seconds = 0, peak_rss_mb = 0;
  long long messages = 0;
};

ImportRun import_once(const fs::path& work, int minutes, camstick::ros2::McapCompression compression) {
  ImportRun r;
  r.minutes = minutes;
  r.compression = compression == camstick::ros2::McapCompression::kZstd ? "zstd" : "none";
  const fs::path file = work / fmt::format("libsurvive_{}min_{}.mcap", minutes, r.compression);
  const fs::path out = work / fmt::format("ds_{}min_{}", minutes, r.compression);
  r.message_mb = static_cast<double>(camstick::bench::write_libsurvive_recording(file, minutes, compression)) / 1e6;
  r.file_mb = static_cast<double>(fs::file_size(file)) / 1e6;
  camstick::system::SpawnOptions options;
  options.stdout_file = work / "import.log";
  options.stderr_to_stdout = true;
  const auto start = std::chrono::steady_clock::now();
  const int pid = camstick::system::start_process(
      CAMSTICK_BINARY,
      {"import", file.string(), "--out", out.string(), "--preset", "libsurvive_ros2", "--trackers", "LHR-1,LHR-2"},
      options);
  int status = 0;
  rusage usage{};
  if (::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("the import failed: " + camstick::io::read_file(work / "import.log"));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1e3;  // ru_maxrss is in kB
  std::istringstream log(camstick::io::read_file(work / "import.log"));
  for (std::string line; std::getline(log, line);) {
    const std::size_t at = line.find(" messages) -> ");
    if (at == std::string::npos) continue;
    r.messages = std::stoll(line.substr(line.rfind(", ", at) + 2));
  }
  fs::remove(file);
  fs::remove_all(out);
  return r;
}

void Ros2ImportScale(benchmark::State& state) {
  const char* minutes_text = std::getenv("CAMSTICK_ROS2_IMPORT_BENCH_MINUTES");
  const char* out_text = std::getenv("CAMSTICK_ROS2_IMPORT_BENCH_OUT");
  std::vector<int> lengths;
  std::stringstream list(minutes_text ? minutes_text : "10,60");
  for (std::string item; std::getline(list, item, ',');) lengths.push_back(std::stoi(item));
  std::random_device random;
  const fs::path work = fs::temp_directory_path() / ("camstick_ros2_import_bench_" + std::to_string(random()));
  fs::create_directories(work);
  struct RemoveOnExit {
    fs::path dir;
    ~RemoveOnExit() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } remove_work{work};
  std::vector<ImportRun> runs;
  for (auto _ : state) {
    runs.clear();
    try {
      for (const auto compression : {camstick::ros2::McapCompression::kNone, camstick::ros2::McapCompression::kZstd}) {
        for (int minutes : lengths) runs.push_back(import_once(work, minutes, compression));
      }
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    double seconds = 0;
    for (const ImportRun& r : runs) seconds += r.seconds;
    state.SetIterationTime(seconds);
  }
  for (const ImportRun& r : runs) {
    const std::string key = fmt::format("{}min_{}", r.minutes, r.compression);
    state.counters["MB_per_s_" + key] = r.file_mb / r.seconds;
    state.counters["message_MB_per_s_" + key] = r.message_mb / r.seconds;
    state.counters["peak_rss_MB_" + key] = r.peak_rss_mb;
  }
  std::string command;
  if (minutes_text) command += std::string("CAMSTICK_ROS2_IMPORT_BENCH_MINUTES=") + minutes_text + " ";
  if (out_text) command += std::string("CAMSTICK_ROS2_IMPORT_BENCH_OUT=") + out_text + " ";
  command += "build/bench/camstick_bench --benchmark_filter=Ros2Import";
  std::string md = fmt::format(
      "# camstick import of a long ROS 2 recording\n\nCommand: `{}`  \nCommit: {}\n\n"
      "Each row: `camstick import FILE.mcap --out DIR --preset libsurvive_ros2 --trackers LHR-1,LHR-2` on an MCAP "
      "file of 2 x 250 Hz tf2_msgs/TFMessage and 2 x 1 kHz sensor_msgs/Imu (bench/ros2_recording.h), the program "
      "started as a user starts it; peak resident memory is the process's ru_maxrss (wait4), about 120 MB of it the "
      "program's shared libraries (`camstick --help` alone). MB/s: the file's bytes per second of wall time; "
      "message MB/s: the messages' CDR bytes (what zstd chunks hold once decompressed) per second.\n\n"
      "| minutes | chunks | file (MB) | messages | message data (MB) | wall (s) | MB/s | message MB/s | peak RSS (MB) "
      "|\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      command, camstick::git_commit());
  for (const ImportRun& r : runs) {
    md += fmt::format("| {} | {} | {:.0f} | {} | {:.0f} | {:.1f} | {:.0f} | {:.0f} | {:.1f} |\n", r.minutes,
                      r.compression, r.file_mb, r.messages, r.message_mb, r.seconds, r.file_mb / r.seconds,
                      r.message_mb / r.seconds, r.peak_rss_mb);
  }
  md += fmt::format("\nMachine: {} hardware threads; /proc/loadavg at the end: {}", std::thread::hardware_concurrency(),
                    camstick::io::read_file("/proc/loadavg"));
  camstick::io::OutputRules rules;
  rules.existing = camstick::io::ExistingDirectory::update;
  camstick::io::OutputSet output(out_text ? fs::path(out_text) : fs::path(CAMSTICK_SOURCE_DIR) / "results/ros2_import",
                                 command, rules);
  output.write("report.md", md);
  output.keep_existing([](const std::string&) { return false; });
  output.commit();
}

}  // namespace

BENCHMARK(Ros2ImportScale)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
