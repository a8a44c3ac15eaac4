// Simulator throughput: tracking samples generated per second (two controllers at the
// scenario's 250 Hz, with truth and kinematics), and the dataset writer.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "sim/simulator.h"

namespace camstick {
namespace {

sim::Scenario bench_scenario(double duration_s, const std::string& file = "paper_square.yaml") {
  sim::Scenario s = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/" + file);
  s.durations_s[0] = duration_s;
  return s;
}

void BM_SimulateSquareTwoControllers(benchmark::State& state) {
  const sim::Scenario s = bench_scenario(20.0);
  long samples = 0;
  for (auto _ : state) {
    const sim::SimulatedDataset d = sim::simulate(s, 1);
    samples += static_cast<long>(d.measured.controller_1.size() + d.measured.controller_2.size());
    benchmark::DoNotOptimize(d.truth_camera.data());
  }
  // Controller pose samples (both devices) per second of wall time.
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateSquareTwoControllers)->Unit(benchmark::kMillisecond);

void BM_WriteDataset(benchmark::State& state) {
  const sim::Scenario s = bench_scenario(20.0);
  const sim::SimulatedDataset d = sim::simulate(s, 1);
  const auto dir = std::filesystem::temp_directory_path() / "camstick_bench_dataset";
  for (auto _ : state) sim::write_dataset(d, s, dir);
  std::filesystem::remove_all(dir);
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * (d.measured.controller_1.size() + d.measured.controller_2.size()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WriteDataset)->Unit(benchmark::kMillisecond);

// The physical tracker (issue 10): lighthouse sweeps through the Bullet scene, the Ceres
// pose solver once per sweep cycle and the IMU filter, two controllers at 250 Hz with
// their 1000 Hz IMUs, on one thread. real_time_factor = simulated s per wall s (target
// >= 10).
void BM_SimulateLighthouseSquareTwoControllers(benchmark::State& state) {
  const sim::Scenario s = bench_scenario(20.0, "lighthouse_square.yaml");
  double simulated_s = 0.0;
  for (auto _ : state) {
    const sim::SimulatedDataset d = sim::simulate(s, 1);
    simulated_s += d.duration_s;
    benchmark::DoNotOptimize(d.truth_camera.data());
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateLighthouseSquareTwoControllers)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace camstick
