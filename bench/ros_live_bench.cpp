// Live performance of the ROS node (issue 8): the hardware-in-the-loop loop at 2 x 250 Hz
// in real time for CAMSTICK_ROS_BENCH_DURATION_S (default 600 s) on a roscore of its own,
// counting dropped messages and two latencies: from a controller message's stamp to the
// fused pose's publication as the node measures it (counter node_latency_p99_ms), and from
// the player's publish to the fused pose's arrival at the recorder (latency_*_ms). By
// default with the latency setting of docs/ros_node.md: player and node pinned to
// CAMSTICK_ROS_BENCH_CPU (default 1; -1: no pinning), the player waking
// CAMSTICK_ROS_BENCH_PLAYER_LEAD_MS (default 2) before each message and waiting actively.
// One iteration; the figures (report.md, report.json, latency.png) go to
// CAMSTICK_ROS_BENCH_OUT (default results/ros_live of the source tree), each stating the
// command and commit. Run:
//   build/bench/camstick_bench --benchmark_filter=RosLive
// Ros2Live is the same over ROS 2 (`camstick hil --ros2`: a Fast DDS player as
// libsurvive_ros2 publishes, the node on Cyclone DDS) at the paper's rates with the IMUs:
// 2 x 250 Hz tf and 2 x 1 kHz sensor_msgs/Imu into imu-eskf, DDS domain 199, results in
// results/ros2_live; the same CAMSTICK_ROS_BENCH_* variables. Run:
//   build/bench/camstick_bench --benchmark_filter=Ros2Live
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <optional>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/io/output_set.h"
#include "core/system/interrupt.h"
#include "core/version.h"
#include "drivers/hil/hil.h"

namespace {

double number_from_environment(const char* name, double fallback) {
  const char* text = std::getenv(name);
  return text ? std::atof(text) : fallback;
}

/// What differs between the ROS 1 and the ROS 2 live benchmark.
struct LiveSetup {
  bool ros2 = false;
  std::string filter = "eskf";
  std::string results_dir;  ///< under the source tree
  std::string benchmark_filter;
};

void run_live(benchmark::State& state, const LiveSetup& setup) {
  const double duration_s = number_from_environment("CAMSTICK_ROS_BENCH_DURATION_S", 600.0);
  const int cpu = static_cast<int>(number_from_environment("CAMSTICK_ROS_BENCH_CPU", 1.0));
  const double lead_ms = number_from_environment("CAMSTICK_ROS_BENCH_PLAYER_LEAD_MS", 2.0);
  const char* out_text = std::getenv("CAMSTICK_ROS_BENCH_OUT");
  const std::filesystem::path results =
      out_text ? out_text : std::string(CAMSTICK_SOURCE_DIR) + "/" + setup.results_dir;
  std::random_device random;
  const std::filesystem::path work =
      std::filesystem::temp_directory_path() / ("camstick_ros_bench_" + std::to_string(random()));
  struct RemoveOnExit {
    std::filesystem::path dir;
    ~RemoveOnExit() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } remove_work{work};
  camstick::drivers::HilOptions options;
  options.scenario = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml";
  options.duration_s = duration_s;
  options.outage = false;  // steady state: both controllers throughout
  options.filter = setup.filter;
  options.ros2 = setup.ros2;
  if (setup.ros2) options.domain_id = 199;
  options.cpu = cpu;
  options.player_lead_s = 1e-3 * lead_ms;
  options.node_binary = CAMSTICK_BINARY;
  options.out_dir = work;
  options.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  std::string command = "CAMSTICK_ROS_BENCH_DURATION_S=" + std::to_string(static_cast<long>(duration_s));
  if (cpu != 1) command += " CAMSTICK_ROS_BENCH_CPU=" + std::to_string(cpu);
  if (lead_ms != 2.0) command += fmt::format(" CAMSTICK_ROS_BENCH_PLAYER_LEAD_MS={}", lead_ms);
  if (out_text) command += std::string(" CAMSTICK_ROS_BENCH_OUT=") + out_text;
  command += " build/bench/camstick_bench --benchmark_filter=" + setup.benchmark_filter;
  // report.md, report.json and latency.png appear together (core/io/output_set.h); the set is
  // checked before the run, so a directory it may not replace fails now, not after it.
  camstick::io::OutputRules rules;
  rules.existing = camstick::io::ExistingDirectory::update;
  rules.inputs = {options.scenario};
  std::optional<camstick::io::OutputSet> output;
  try {
    output.emplace(results, command, rules);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const std::string load_at_start = camstick::io::read_file("/proc/loadavg");
  camstick::drivers::HilReport report;
  // Ctrl-C or SIGTERM ends the run through the HIL's guards (node and roscore stopped,
  // no results written) instead of killing the process and orphaning them; a setting this
  // machine refuses (e.g. CPU 1 on a one-CPU machine) ends this benchmark, not the suite.
  camstick::system::install_interrupt_handlers();
  for (auto _ : state) {
    try {
      report = setup.ros2 ? camstick::drivers::run_hil_ros2(options) : camstick::drivers::run_hil(options);
      camstick::system::throw_if_interrupted();
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    state.SetIterationTime(duration_s);
  }
  state.counters["dropped"] = static_cast<double>(report.dropped);
  state.counters["fused_lost"] = static_cast<double>(report.fused_published - report.fused_recorded);
  state.counters["latency_p50_ms"] = report.latency.p50_ms;
  state.counters["latency_p99_ms"] = report.latency.p99_ms;
  state.counters["latency_max_ms"] = report.latency.max_ms;
  // The node's own part of the latency (callback -> publish) and the player's wake-up.
  state.counters["in_node_p99_ms"] = report.node_in_node.p99_ms;
  state.counters["player_late_p99_ms"] = report.player_late.p99_ms;
  state.counters["equality_max_m"] = report.equality_max_translation_m;
  state.counters["node_latency_p99_ms"] = report.node_latency.p99_ms;
  state.counters["imu_dropped"] = static_cast<double>(report.imu_played - report.node_imu_received);
  std::string markdown = report.markdown(command, camstick::git_commit());
  markdown += "\nMachine: " + std::to_string(std::thread::hardware_concurrency()) +
              " hardware threads; /proc/loadavg at the start: " + load_at_start +
              "/proc/loadavg at the end: " + camstick::io::read_file("/proc/loadavg");
  output->write("report.md", markdown);
  output->write("report.json", report.json(command, camstick::git_commit()));
  if (std::filesystem::exists(work / "latency.png")) {
    std::filesystem::copy_file(work / "latency.png", output->path("latency.png"));
  }
  output->keep_existing([](const std::string&) { return false; });
  output->commit();
}

void RosLive2x250Hz(benchmark::State& state) { run_live(state, {false, "eskf", "results/ros_live", "RosLive"}); }

void Ros2Live2x250Hz2x1kHzImu(benchmark::State& state) {
  run_live(state, {true, "imu-eskf", "results/ros2_live", "Ros2Live"});
}

}  // namespace

BENCHMARK(RosLive2x250Hz)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(Ros2Live2x250Hz2x1kHzImu)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
