// The smoother's memory and time over a long recording (issue 29): ten minutes of both
// controllers at 250 Hz (with their 1 kHz IMUs for imu-eskf and imu-eskf-gm; the fitted
// vive_real_square stream for the -gm filters, as in fusion_bench.cpp), answered at every
// tracking and image stamp as `fuse --smooth` asks (without its files), with every node in memory (one segment, as the
// smoother was before checkpoints) and in segments of the square root of the stamps (the default,
// FusionOptions::smoother_segment_stamps). Counters: peak_MB, the peak memory of the
// smoother's nodes and checkpoints (FusionRun::smoother_peak_bytes, 1e6 B); segments;
// s_per_h, the wall time per hour of recording. One iteration each: a run takes seconds.
//   build/bench/camstick_bench --benchmark_filter=SmootherMemory
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/rts_smoother.h"
#include "sim/simulator.h"

namespace camstick {
namespace {

constexpr double kRecording_s = 600.0;

struct Recording {
  sim::SimulatedDataset dataset;
  fusion::FusionOptions options;
  std::vector<PoseSample> stream;
  std::vector<ImuSample> imu;
  std::vector<double> stamps;
};

Recording simulated(const std::string& scenario_file) {
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/" + scenario_file);
  scenario.durations_s[0] = kRecording_s;
  Recording r{sim::simulate(scenario, 1), scenario.fusion_options, {}, {}, {}};
  r.stream = r.dataset.measured.pose_stream();
  r.imu = r.dataset.measured.imu_stream();
  // What `fuse --smooth` asks for: every tracking stamp and every image stamp.
  r.stamps = fusion::tracking_stamps(r.stream);
  for (const ImageStamp& image : r.dataset.measured.images) r.stamps.push_back(image.t_s);
  std::sort(r.stamps.begin(), r.stamps.end());
  return r;
}

const Recording& recording(const std::string& filter) {
  if (fusion::models_correlated_error(filter)) {
    static const Recording correlated = simulated("vive_real_square.yaml");
    return correlated;
  }
  static const Recording white = simulated("paper_square.yaml");
  return white;
}

void BM_SmootherMemory(benchmark::State& state, const std::string& filter, bool in_memory) {
  const Recording& r = recording(filter);
  fusion::FusionOptions options = r.options;
  options.smoother_segment_stamps = in_memory ? 1000000000 : 0;
  fusion::FusionRun run;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    run = fusion::smooth(r.stream, r.imu, r.stamps, r.dataset.T_H1_C, r.dataset.T_H2_C, options, filter);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(run);
  }
  const double duration_s = r.stream.back().t_s - r.stream.front().t_s;
  state.counters["peak_MB"] = 1e-6 * static_cast<double>(run.smoother_peak_bytes);
  state.counters["segments"] = static_cast<double>(run.smoother_segments);
  state.counters["s_per_h"] = seconds / static_cast<double>(state.iterations()) * 3600.0 / duration_s;
  state.counters["stamps"] = static_cast<double>(r.stamps.size());
  state.SetLabel(in_memory ? "every node in memory" : "segments (default)");
}
BENCHMARK_CAPTURE(BM_SmootherMemory, eskf_in_memory, std::string("eskf"), true)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SmootherMemory, eskf_segments, std::string("eskf"), false)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SmootherMemory, eskf_gm_in_memory, std::string("eskf-gm"), true)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SmootherMemory, eskf_gm_segments, std::string("eskf-gm"), false)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SmootherMemory, imu_eskf_in_memory, std::string("imu-eskf"), true)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SmootherMemory, imu_eskf_segments, std::string("imu-eskf"), false)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SmootherMemory, imu_eskf_gm_in_memory, std::string("imu-eskf-gm"), true)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SmootherMemory, imu_eskf_gm_segments, std::string("imu-eskf-gm"), false)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace camstick
