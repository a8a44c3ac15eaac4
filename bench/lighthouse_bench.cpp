// Speed of the physical tracker model: lighthouse sweeps through the Bullet scene, the
// pose solver once per cycle and the IMU filter of two controllers at 250 Hz output, on
// lighthouse_square. One iteration simulates 1 s of both trackers (the "simulated_s"
// counter); real_time_factor = simulated seconds per wall-clock second on one core
// (the requirement of issue 10: >= 10). Also one solve and one sweep on their own.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/geometry/se3.h"
#include "sim/lighthouse/lighthouse_tracker.h"
#include "sim/imu/imu_config.h"
#include "sim/motion.h"
#include "sim/scenario.h"
#include "sim/world/world_config.h"

namespace camstick {
namespace {

const sim::Scenario& scenario() {
  static const sim::Scenario s =
      sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/lighthouse_square.yaml");
  return s;
}

sim::lighthouse::TrackerOptions tracker_options(const sim::Scenario& s) {
  sim::lighthouse::TrackerOptions o;
  o.imu = sim::imu::imu_config(s).parameters;
  return o;
}

void BM_LighthouseTwoControllers250Hz(benchmark::State& state) {
  const sim::Scenario& s = scenario();
  const auto motion = sim::make_motion(s, sim::dataset_seed(s.seed, 1));
  const sim::world::WorldConfig world = sim::world::parse_world(s.world, s.file, "world");
  const sim::world::StickFrames stick{s.stick.T_S_H1, s.stick.T_S_H2, s.stick.T_S_C};
  const auto options = tracker_options(s);
  const auto make = [&](int device) {
    return std::make_unique<sim::lighthouse::LighthouseTracker>(world, stick, s.T_W_B, *motion, device, options, 1);
  };
  auto tracker_1 = make(1), tracker_2 = make(2);
  long k = 0;
  double simulated = 0.0;
  for (auto _ : state) {
    // One second of output at 250 Hz; the square's 112 s are cycled through.
    for (int i = 0; i < 250; ++i, ++k) {
      const double t = k / 250.0;
      benchmark::DoNotOptimize(tracker_1->output(t));
      benchmark::DoNotOptimize(tracker_2->output(t));
    }
    simulated += 1.0;
    if (k >= 250 * 100) {
      state.PauseTiming();
      tracker_1 = make(1);
      tracker_2 = make(2);
      k = 0;
      state.ResumeTiming();
    }
  }
  state.counters["simulated_s"] = simulated;
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LighthouseTwoControllers250Hz)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_LighthouseSolve(benchmark::State& state) {
  const sim::Scenario& s = scenario();
  const sim::world::WorldConfig world = sim::world::parse_world(s.world, s.file, "world");
  sim::world::Scene scene(world, {s.stick.T_S_H1, s.stick.T_S_H2, s.stick.T_S_C}, s.T_W_B);
  Pose T_W_S = Pose::Identity();
  T_W_S.translation() = Eigen::Vector3d(0.3, 0.2, 1.35);
  scene.set_stick_pose(T_W_S);
  const Pose T_W_H = T_W_S * s.stick.T_S_H1;
  const sim::lighthouse::Constellation c = sim::lighthouse::vive_controller_constellation();
  sim::lighthouse::SweepOptions sweep;
  std::mt19937_64 rng(1);
  std::vector<sim::lighthouse::SweepHit> hits;
  for (int st = 0; st < 2; ++st)
    for (int axis = 0; axis < 2; ++axis) sim::lighthouse::sweep(scene, st, axis, 0.0, T_W_H, 1, c, sweep, rng, hits);
  Vector6d offset;
  offset << 1e-3, -1e-3, 1e-3, 2e-3, 1e-3, -2e-3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        sim::lighthouse::solve_pose(hits, c, world.base_stations, T_W_H * se3::exp(offset), sweep.angle_sigma_rad()));
  }
  state.counters["hits"] = static_cast<double>(hits.size());
}
BENCHMARK(BM_LighthouseSolve)->Unit(benchmark::kMicrosecond);

void BM_LighthouseSweep(benchmark::State& state) {
  const sim::Scenario& s = scenario();
  const sim::world::WorldConfig world = sim::world::parse_world(s.world, s.file, "world");
  sim::world::Scene scene(world, {s.stick.T_S_H1, s.stick.T_S_H2, s.stick.T_S_C}, s.T_W_B);
  Pose T_W_S = Pose::Identity();
  T_W_S.translation() = Eigen::Vector3d(0.3, 0.2, 1.35);
  scene.set_stick_pose(T_W_S);
  const Pose T_W_H = T_W_S * s.stick.T_S_H1;
  const sim::lighthouse::Constellation c = sim::lighthouse::vive_controller_constellation();
  sim::lighthouse::SweepOptions sweep;
  std::mt19937_64 rng(1);
  std::vector<sim::lighthouse::SweepHit> hits;
  for (auto _ : state) {
    hits.clear();
    sim::lighthouse::sweep(scene, 0, 0, 0.0, T_W_H, 1, c, sweep, rng, hits);
    benchmark::DoNotOptimize(hits.data());
  }
}
BENCHMARK(BM_LighthouseSweep)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace camstick
