// Speed of the hand-eye core on one simulated paper_handeye dataset (140 s, 1078
// samples): the paper's whole procedure (20 sets of 50, one calibration per set and
// controller, the Ceres combination) for both controllers, the joint refinement of X_1,
// X_2 and T_W_B over 1000 samples, and OpenCV's TSAI against ours on the same 40
// 50-sample sets (with the time ratio as counters of one run).
#include <benchmark/benchmark.h>

#include <chrono>

#include "core/handeye/joint_refinement.h"
#include "core/handeye/opencv_solvers.h"
#include "core/handeye/options.h"
#include "core/handeye/procedure.h"
#include "core/handeye/solver.h"
#include "sim/simulator.h"

namespace camstick {
namespace {

struct Input {
  handeye::CalibrationOptions options;
  std::vector<handeye::HandEyeSample> samples;
  std::vector<std::vector<int>> sets;
  Pose X_1, X_2;  ///< the combination, as the joint refinement starts from it
};

const Input& input() {
  static const Input in = [] {
    Input i;
    const sim::Scenario scenario =
        sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_handeye.yaml");
    const sim::SimulatedDataset d = sim::simulate(scenario, 1);
    i.options = scenario.calibration_options;
    i.samples = handeye::build_samples(d.measured, i.options.samples).samples;
    i.sets = handeye::select_sets(static_cast<long>(i.samples.size()), i.options);
    handeye::CalibrationOptions no_joint = i.options;
    no_joint.joint_refinement = false;
    const handeye::HandEyeCalibration c = handeye::calibrate(i.samples, no_joint);
    i.X_1 = c.controllers[0].combined.T;
    i.X_2 = c.controllers[1].combined.T;
    return i;
  }();
  return in;
}

/// One iteration = the paper's procedure for both controllers with `solver`.
void BM_PaperProcedureBothControllers(benchmark::State& state, const std::string& solver) {
  const Input& in = input();
  handeye::CalibrationOptions options = in.options;
  options.solver = solver;
  options.joint_refinement = false;
  for (auto _ : state) benchmark::DoNotOptimize(handeye::calibrate(in.samples, options));
  state.counters["sets"] = static_cast<double>(options.set_count);
}
BENCHMARK_CAPTURE(BM_PaperProcedureBothControllers, park, std::string("park"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperProcedureBothControllers, tsai, std::string("tsai"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperProcedureBothControllers, daniilidis, std::string("daniilidis"))
    ->Unit(benchmark::kMillisecond);

/// One iteration = the joint refinement over the first 1000 samples, with its covariance.
void BM_JointRefinement1000(benchmark::State& state) {
  const Input& in = input();
  const std::vector<handeye::HandEyeSample> samples(in.samples.begin(), in.samples.begin() + 1000);
  for (auto _ : state) {
    benchmark::DoNotOptimize(handeye::refine_jointly(samples, in.X_1, in.X_2, in.options.joint));
  }
}
BENCHMARK(BM_JointRefinement1000)->Unit(benchmark::kMillisecond);

struct SetPoses {
  std::vector<Pose> T_W_H[2], T_C_B;
};

std::vector<SetPoses> set_poses(const Input& in) {
  std::vector<SetPoses> out;
  for (const auto& set : in.sets) {
    SetPoses p;
    for (int i : set) {
      p.T_W_H[0].push_back(in.samples[static_cast<size_t>(i)].T_W_H1);
      p.T_W_H[1].push_back(in.samples[static_cast<size_t>(i)].T_W_H2);
      p.T_C_B.push_back(in.samples[static_cast<size_t>(i)].T_C_B);
    }
    out.push_back(p);
  }
  return out;
}

/// One iteration = 20 sets x 2 controllers by OpenCV's TSAI and by ours (pairs, the
/// degeneracy checks and the solve), timed separately; counters: ms per 40 solves and
/// ours / OpenCV.
void BM_TsaiOursVsOpenCv(benchmark::State& state) {
  const std::vector<SetPoses> sets = set_poses(input());
  handeye::MotionCheckOptions all_pairs;
  all_pairs.min_pair_rotation_deg = 0.0;  // OpenCV keeps every pair; so do we here
  double ours_s = 0.0, opencv_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const SetPoses& s : sets) {
      for (int k = 0; k < 2; ++k) {
        benchmark::DoNotOptimize(handeye::solve_opencv(s.T_W_H[k], s.T_C_B, handeye::OpenCvMethod::kTsai));
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    for (const SetPoses& s : sets) {
      for (int k = 0; k < 2; ++k)
        benchmark::DoNotOptimize(handeye::solve_handeye(s.T_W_H[k], s.T_C_B, "tsai", all_pairs));
    }
    const auto t2 = std::chrono::steady_clock::now();
    opencv_s += std::chrono::duration<double>(t1 - t0).count();
    ours_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["opencv_ms"] = 1e3 * opencv_s / n;
  state.counters["ours_ms"] = 1e3 * ours_s / n;
  state.counters["ours_over_opencv"] = ours_s / opencv_s;
}
BENCHMARK(BM_TsaiOursVsOpenCv)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace camstick
