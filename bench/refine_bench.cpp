// Speed of `camstick refine`'s batch problem (core/handeye/recording_refinement.h) over a
// 10-minute recording of the E10 scenario (scenarios/vive_real_refine.yaml: 250 Hz
// tracking, 7.7 Hz images, two 1000 Hz IMUs, the target in view part of the time), from
// E10's start error. The budget is 30 s on 2 cores; the solve runs on one thread
// (a run is the same for any thread count). Counters: the recording's length, images and
// target views, the process's resident memory before the run (the simulated recording,
// as load_dataset would hold it) and its peak after (the problem's high-water mark on top).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

#include "core/fusion/fusion_yaml.h"
#include "core/geometry/se3.h"
#include "core/handeye/recording_refinement.h"
#include "core/handeye/refine_options.h"
#include "sim/simulator.h"

namespace camstick {
namespace {

constexpr double kDuration_s = 600.0;

struct Recording {
  sim::Scenario scenario;
  sim::SimulatedDataset data;
  handeye::RecordingObservations observations;
  handeye::RefinementPrior prior;
  handeye::RecordingRefinementOptions options;
};

const Recording& recording() {
  static const Recording r = [] {
    Recording out{sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/vive_real_refine.yaml"), {}, {},
                  {}, {}};
    out.scenario.dataset_count = 1;
    out.scenario.durations_s = {kDuration_s};
    out.data = sim::simulate(out.scenario, 1);
    const sim::SimulatedDataset& d = out.data;
    out.observations.controller_1 = &d.measured.controller_1;
    out.observations.controller_2 = &d.measured.controller_2;
    out.observations.target_in_camera = &d.measured.target_in_camera;
    for (const ImageStamp& image : d.measured.images) out.observations.image_stamps_s.push_back(image.t_s);
    for (const auto& [device, samples] : d.measured.imu) out.observations.imu[device] = &samples;
    // E10's start: 4.04 mm and 0.149 deg per controller, at right angles.
    Vector6d d1, d2;
    d1 << 0.00323, -0.00242, 0.0, 0.0, 0.00156, 0.00208;
    d2 << 0.0, 0.0, 0.00404, 0.0026, 0.0, 0.0;
    out.prior.T_H1_C = d.T_H1_C * se3::exp(d1);
    out.prior.T_H2_C = d.T_H2_C * se3::exp(d2);
    Vector6d v;
    v << Eigen::Vector3d::Constant(0.00233 * 0.00233), Eigen::Vector3d::Constant(0.0015 * 0.0015);
    out.prior.covariance_H1_C = out.prior.covariance_H2_C = Matrix6d(v.asDiagonal());
    out.options = handeye::read_refine_options(out.scenario.calibration, out.scenario.file);
    handeye::apply_fusion_noise(fusion::read_fusion_options(out.scenario.fusion, out.scenario.file), out.scenario.file,
                                out.options);
    return out;
  }();
  return r;
}

/// The process's resident memory now (MB), from /proc/self/statm.
double resident_mb() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// One iteration = refine over the whole recording: both solves, the gate, the covariance.
void BM_RefineRecording10Min(benchmark::State& state) {
  const Recording& r = recording();
  handeye::RecordingRefinementOptions options = r.options;
  options.use_imu = state.range(0) != 0;
  long exposures = 0, gyro = 0;
  const double before_mb = resident_mb();
  for (auto _ : state) {
    const handeye::RecordingRefinement result = handeye::refine_from_recording(r.observations, r.prior, options);
    exposures = result.exposures;
    gyro = result.gyro_intervals;
    benchmark::DoNotOptimize(result.T_H1_C);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["recording_s"] = kDuration_s;
  state.counters["images"] = static_cast<double>(exposures);
  state.counters["target_views"] = static_cast<double>(r.data.measured.target_in_camera.size());
  state.counters["gyro_intervals"] = static_cast<double>(gyro);
  state.counters["rss_before_mb"] = before_mb;  // the recording in memory
  state.counters["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_RefineRecording10Min)->Arg(1)->Arg(0)->ArgName("imu")->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace camstick
