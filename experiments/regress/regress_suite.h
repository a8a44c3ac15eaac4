#pragma once
/// The regression suite of `camstick regress`: a fixed, quick set of accuracy cases (the
/// core quantities of E1-E6 on short runs, and generalisation cases beyond the paper's
/// scenarios), each run with a few seeds on the worker pool, and a subset of the Google
/// Benchmark suite timed against a reference workload of the same run. The accuracy part
/// is a function of (scenarios + overrides, seeds, code): the same numbers on any machine.
#include <map>
#include <string>
#include <vector>

#include "core/config/overrides.h"

namespace camstick::experiments::regress {

/// The mean, spread and values over the seeds of one quantity ("E4.fusion_mm").
struct Quantity {
  std::string unit;
  std::vector<double> values;    ///< one per seed, in seed order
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
AccuracyResult run_accuracy_suite(const std::vector<config::Override>& overrides, int jobs);

/// One line per case: what it runs, for the report.
std::vector<std::string> accuracy_case_descriptions();

struct SpeedResult {
  std::string reference;                ///< the reference benchmark's name
  double reference_ns = 0.0;            ///< its time per iteration (ns, CPU time)
  std::map<std::string, double> ns;     ///< each benchmark's CPU time per iteration (ns)
  std::map<std::string, double> ratio;  ///< ns / reference_ns
};

/// The benchmarks of the speed part (a regex for --benchmark_filter) and the reference.
std::string speed_filter();
inline const char* const kReferenceBenchmark = "BM_ReferenceWorkload";

/// Repetitions of each benchmark in the speed part. On a shared or virtual machine the
/// speed changes over seconds, so one measurement of each benchmark, taken one after the
/// other, gave ratios that moved by 30 % between two runs a minute apart on the 2-core
/// development VM. The repetitions run interleaved in random order, so every benchmark
/// samples the same slow and fast phases, and each benchmark's fastest repetition is its
/// time (a disturbance only ever adds time): then the ratios of consecutive runs agree to
/// about 1 %.
inline constexpr int kSpeedRepetitions = 7;

/// The speed part's arguments to the benchmark binary: the filter, kSpeedRepetitions
/// interleaved repetitions, and the minimum time of each (0.05 s).
std::vector<std::string> speed_benchmark_arguments();

/// Spawns `bench_binary` with speed_benchmark_arguments() and a JSON output file (an
/// argument vector) and reads that JSON with speed_from_benchmark_json (std::runtime_error
/// when it fails or the reference is missing).
SpeedResult run_speed_suite(const std::string& bench_binary);

/// The speed result of Google Benchmark's JSON output (`--benchmark_format=json`): each
/// benchmark's time is the least CPU time (ns per iteration) over its repetitions (the
/// entries of run_type "iteration" with one run_name; aggregates are ignored), and its
/// ratio is that time over the reference's (std::runtime_error when the reference is missing
/// or a repetition failed, error_occurred).
SpeedResult speed_from_benchmark_json(const std::string& json_text, const std::string& source);

}  // namespace camstick::experiments::regress
