#pragma once
/// The regression suite of `camstick regress`: a fixed, quick set of accuracy cases (the
/// core quantities of E1-E6 on short runs, and generalisation cases beyond the paper's
/// scenarios), each run with a few seeds on the worker pool, and a subset of the Google
/// Benchmark suite timed against a reference workload of the same run. The accuracy part
/// is a function of (scenarios + overrides, seeds, code): the same numbers on any machine.
#include <map>
#include <string>
#include <vector>

#include "sim/scenario_overrides.h"

namespace camstick::experiments::regress {

/// The mean, spread and values over the seeds of one quantity ("E4.fusion_mm").
struct Quantity {
  std::string unit;
  std::vector<double> values;  ///< one per seed, in seed order
  double mean = 0.0, std = 0.0;  ///< sample std (n - 1)
};

struct AccuracyResult {
  int seeds = 0;
  std::map<std::string, Quantity> quantities;  ///< by "CASE.metric"
};

/// Seeds per case; the tolerance of the comparison comes from their spread.
inline constexpr int kRegressSeeds = 3;

/// Runs every case with kRegressSeeds seeds on `jobs` threads; `overrides` apply to every
/// case's scenario (to inject a change, e.g. fusion.eskf.jerk_psd_m2_s5).
AccuracyResult run_accuracy_suite(const std::vector<sim::Override>& overrides, int jobs);

/// One line per case: what it runs, for the report.
std::vector<std::string> accuracy_case_descriptions();

struct SpeedResult {
  std::string reference;               ///< the reference benchmark's name
  double reference_ns = 0.0;           ///< its time per iteration (ns, CPU time)
  std::map<std::string, double> ns;    ///< each benchmark's CPU time per iteration (ns)
  std::map<std::string, double> ratio; ///< ns / reference_ns
};

/// The benchmarks of the speed part (a regex for --benchmark_filter) and the reference.
std::string speed_filter();
inline const char* const kReferenceBenchmark = "BM_ReferenceWorkload";

/// Spawns `bench_binary --benchmark_filter=... --benchmark_format=json` (argument vector)
/// and reads its JSON (std::runtime_error when it fails or the reference is missing).
SpeedResult run_speed_suite(const std::string& bench_binary);

}  // namespace camstick::experiments::regress
