#pragma once
/// The outputs of a finished sweep, written by rank 0 from the point documents:
/// results.csv (one row per point and seed), results.json (every point and run with its
/// summary), summary.md (mean and 95 % interval over the seeds per point, the findings
/// the sweep file asks for and each axis' main effect, all as sentences computed from the
/// numbers) and plots/ (each metric against each axis with 95 % error bars; a heat map
/// over the first two axes), drawn by experiments/sweep/plot_sweep.py. No timing goes
/// into them, so they are the same bytes for any job or rank count.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "experiments/sweep/sweep_points.h"
#include "experiments/sweep/sweep_runner.h"

namespace camstick::experiments::sweep {

/// Mean and the 95 % Student-t interval of the finite values (NaN bounds for fewer than 2).
struct Interval {
  long n = 0;       ///< finite values
  long missing = 0; ///< non-finite values (a stage that produced nothing), not in the mean
  double mean = 0.0, std = 0.0, low = 0.0, high = 0.0;
};
Interval interval95(const std::vector<double>& values);

/// Two-sided 95 % quantile of Student's t with `dof` degrees of freedom.
double student_t95(long dof);

/// Writes the outputs under options.out_dir; returns the summary's path.
std::filesystem::path write_sweep_report(const SweepDefinition& sweep, const std::vector<SweepPoint>& points,
                                         const std::vector<nlohmann::ordered_json>& documents,
                                         const SweepOptions& options);

}  // namespace camstick::experiments::sweep
