// The sweep runner's scaling (points per second at 1 and 2 jobs) and the reference
// workload that `camstick regress` divides every benchmark's time by.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <filesystem>

#include "core/io/atomic_file.h"
#include "experiments/parallel.h"
#include "experiments/sweep/sweep_definition.h"
#include "experiments/sweep/sweep_pipeline.h"
#include "experiments/sweep/sweep_points.h"

namespace {

using namespace camstick::experiments;

/// A fixed workload that no camstick change touches (6x6 products and inverses, as the
/// filters do): the yardstick of the speed ratios, measuring the machine, not the code.
void BM_ReferenceWorkload(benchmark::State& state) {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Identity() * 2.0;
  a(0, 1) = 0.1;
  for (auto _ : state) {
    Eigen::Matrix<double, 6, 6> m = a;
    for (int i = 0; i < 100; ++i) m = (m * a).inverse() * a + a;
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_ReferenceWorkload);

/// Points per second of a 16-point fusion sweep (8 s square runs) at 1 and 2 jobs: the
/// pool's scaling. Each point is independent, so 2 jobs on 2 idle cores should give
/// about twice the rate; under load (other users' processes) it gives less.
void BM_SweepPointsPerSecond(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "camstick_sweep_bench";
  const std::string file = (dir / "bench.yaml").string();
  camstick::io::write_file_atomically(
      file,
      std::string("name: bench\nscenario: ") + CAMSTICK_SOURCE_DIR +
          "/scenarios/paper_square.yaml\nset: {datasets.count: 1, datasets.durations_s: [8]}\nseed: 1\nseeds: 1\n"
          "pipeline: {fuse: true, filter: eskf}\naxes:\n  - {key: rates.tracking_hz, values: [100, 150, 200, 250]}\n"
          "  - {key: rates.camera_hz, values: [5, 6, 7, 8]}\nmetrics: [fusion_mm]\n");
  const sweep::SweepDefinition definition = sweep::read_sweep(file);
  const auto points = sweep::make_points(definition);
  const int jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::vector<double> results(points.size());
    parallel_for(points.size(), jobs, [&](std::size_t i) {
      results[i] = sweep::find_metric("fusion_mm")->value(sweep::run_point(definition, points[i], 1));
    });
    benchmark::DoNotOptimize(results);
  }
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(points.size() * state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SweepPointsPerSecond)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace
