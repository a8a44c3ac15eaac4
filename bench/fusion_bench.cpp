// Speed of the fusion core: one step (predict to the next stamp plus the updates of both
// controllers) per filter in ns, and the RTS smoother in samples per second. The input is
// a simulated paper_square stream (20 s), replayed in a loop; for the filters that model a
// correlated tracker error (eskf-gm, imu-eskf-gm) the fitted vive_real_square stream with
// its fusion options: on paper_square's white error they would refuse most samples and be
// timed without their updates. `accepted` is the fraction of updates each run accepted.
#include <benchmark/benchmark.h>

#include "core/fusion/camera_measurement.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/fusion_yaml.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/rts_smoother.h"
#include "sim/simulator.h"

namespace camstick {
namespace {

struct Input {
  sim::SimulatedDataset dataset;
  fusion::FusionOptions options;
  std::vector<fusion::CameraMeasurement> measurements;  ///< both controllers, time order
};

Input simulated_input(const std::string& scenario_file) {
  Input i;
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/" + scenario_file);
  scenario.durations_s[0] = 20.0;
  i.dataset = sim::simulate(scenario, 1);
  i.options = scenario.fusion_options;
  const fusion::CameraMeasurementModel model(i.dataset.T_H1_C, i.dataset.T_H2_C, i.options.controller_noise);
  for (const PoseSample& s : i.dataset.measured.pose_stream()) i.measurements.push_back(model.convert(s));
  return i;
}

double accepted_fraction(const fusion::FusionRun& run) {
  return static_cast<double>(run.counters.accepted) / static_cast<double>(run.counters.received);
}

/// The input filter `name` is timed on (see the top of the file).
const Input& input(const std::string& name) {
  if (fusion::models_correlated_error(name)) {
    static const Input correlated = simulated_input("vive_real_square.yaml");
    return correlated;
  }
  static const Input white = simulated_input("paper_square.yaml");
  return white;
}

/// One iteration = one tracking stamp: predict, then update with controller 1 and 2.
void BM_FilterStep(benchmark::State& state, const std::string& name) {
  const Input& in = input(name);
  auto filter = fusion::make_filter(name, in.options);
  const auto& z = in.measurements;
  const size_t pairs = z.size() / 2;
  size_t k = 0;
  long accepted = 0;
  double t_offset = 0.0;  // replaying the stream again moves it forward in time
  const double period = z[2 * (pairs - 1)].t_s + 0.004;
  for (auto _ : state) {
    fusion::CameraMeasurement z1 = z[2 * k], z2 = z[2 * k + 1];
    z1.t_s += t_offset;
    z2.t_s += t_offset;
    filter->predict(z1.t_s);
    accepted += filter->update(z1).status == fusion::UpdateOutcome::Status::kAccepted;
    accepted += filter->update(z2).status == fusion::UpdateOutcome::Status::kAccepted;
    if (++k == pairs) {
      // The replay jumps back to the start of the motion: a filter that kept its state
      // would gate every sample after it and be timed without its updates.
      k = 0;
      t_offset += period;
      filter->reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["accepted"] = static_cast<double>(accepted) / (2.0 * static_cast<double>(state.iterations()));
  state.SetLabel("items = tracking stamps (predict + 2 updates)");
}
BENCHMARK_CAPTURE(BM_FilterStep, paper_ukf, std::string("paper-ukf"));
BENCHMARK_CAPTURE(BM_FilterStep, eskf, std::string("eskf"));
BENCHMARK_CAPTURE(BM_FilterStep, eskf_gm, std::string("eskf-gm"));
BENCHMARK_CAPTURE(BM_FilterStep, average, std::string("average"));

/// The estimate at an image stamp between two tracking stamps (prediction on a copy).
void BM_EstimateAhead(benchmark::State& state, const std::string& name) {
  const Input& in = input(name);
  auto filter = fusion::make_filter(name, in.options);
  for (size_t k = 0; k < 1000; ++k) {
    filter->predict(in.measurements[k].t_s);
    filter->update(in.measurements[k]);
  }
  const double t = filter->time_s() + 0.002;
  for (auto _ : state) benchmark::DoNotOptimize(filter->estimate(t));
}
BENCHMARK_CAPTURE(BM_EstimateAhead, paper_ukf, std::string("paper-ukf"));
BENCHMARK_CAPTURE(BM_EstimateAhead, eskf, std::string("eskf"));

/// The whole offline fusion (driver checks, filter, an estimate at every tracking stamp)
/// over 20 s of both controllers, as `camstick fuse` runs it, or over a stream prepared
/// once (core/fusion/prepared_stream.h) as E4 runs its filters: what the
/// filter-independent checks cost each run shows as the difference. imu-eskf(-gm) also reads
/// the dataset's IMU streams (1 kHz on each controller). Items = tracking stamps.
void BM_Fuse(benchmark::State& state, const std::string& name, bool prepared) {
  const Input& in = input(name);
  const std::vector<PoseSample> stream = in.dataset.measured.pose_stream();
  const std::vector<ImuSample> imu = in.dataset.measured.imu_stream();
  std::vector<double> stamps;
  for (const StampedPose& s : in.dataset.truth_camera) stamps.push_back(s.t_s);
  const fusion::PreparedStream prepared_stream(stream, in.dataset.T_H1_C, in.dataset.T_H2_C, in.options);
  const Pose &T_H1_C = in.dataset.T_H1_C, &T_H2_C = in.dataset.T_H2_C;
  fusion::FusionRun run;
  for (auto _ : state) {
    run = prepared ? fusion::fuse(prepared_stream, imu, stamps, T_H1_C, T_H2_C, in.options, name)
                   : fusion::fuse(stream, imu, stamps, T_H1_C, T_H2_C, in.options, name);
    benchmark::DoNotOptimize(run);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(stamps.size()));
  state.counters["accepted"] = accepted_fraction(run);
  state.SetLabel("items = tracking stamps");
}
BENCHMARK_CAPTURE(BM_Fuse, controller1, std::string("controller1"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, paper_ukf, std::string("paper-ukf"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, rl_ukf, std::string("rl-ukf"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, eskf, std::string("eskf"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, eskf_gm, std::string("eskf-gm"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, imu_eskf, std::string("imu-eskf"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, imu_eskf_gm, std::string("imu-eskf-gm"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, controller1_prepared, std::string("controller1"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, paper_ukf_prepared, std::string("paper-ukf"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fuse, eskf_prepared, std::string("eskf"), true)->Unit(benchmark::kMillisecond);

/// The whole smoother (forward pass with checks, backward pass) over 20 s of both
/// controllers, over eskf, eskf-gm (27 states) or imu-eskf (15 states, with both
/// controllers' 1 kHz IMUs); items = controller samples.
void run_smoother(benchmark::State& state, const std::string& filter) {
  const Input& in = input(filter);
  const std::vector<PoseSample> stream = in.dataset.measured.pose_stream();
  const std::vector<ImuSample> imu = in.dataset.measured.imu_stream();
  std::vector<double> stamps;
  for (const StampedPose& s : in.dataset.truth_camera) stamps.push_back(s.t_s);
  fusion::FusionRun run;
  for (auto _ : state) {
    run = fusion::smooth(stream, imu, stamps, in.dataset.T_H1_C, in.dataset.T_H2_C, in.options, filter);
    benchmark::DoNotOptimize(run);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(stream.size()));
  state.counters["accepted"] = accepted_fraction(run);
  state.SetLabel("items = controller samples");
}
void BM_Smoother(benchmark::State& state) { run_smoother(state, "eskf"); }
void BM_SmootherOverEskfGm(benchmark::State& state) { run_smoother(state, "eskf-gm"); }
void BM_SmootherOverImuEskf(benchmark::State& state) { run_smoother(state, "imu-eskf"); }
BENCHMARK(BM_Smoother)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmootherOverEskfGm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmootherOverImuEskf)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace camstick
