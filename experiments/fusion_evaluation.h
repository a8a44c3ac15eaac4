#pragma once
/// Shared by the fusion experiments (E4, E6): the errors of a fusion run against the
/// simulated truth at its query times (translation m, rotation rad, NEES), and the
/// `fusion:` section of a scenario read into the fusion options.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/fusion/consistency.h"
#include "core/fusion/rts_smoother.h"
#include "core/io/tum.h"
#include "sim/scenario.h"

namespace camstick::experiments {

struct FusionErrors {
  std::string filter;
  std::vector<double> t_s;            ///< query times with a valid estimate (s)
  std::vector<double> translation_m;  ///< |t_est - t_true| (m)
  std::vector<double> rotation_rad;   ///< angle(R_true^T R_est) (rad)
  std::vector<double> nees;           ///< pose NEES (dimensionless)
  long invalid = 0;                   ///< estimates flagged invalid (not in the errors)
  /// The invalid ones by their status (fusion::to_string: "uncertain", "timed_out", ...).
  std::map<std::string, long> invalid_by_status;
  /// Over the valid estimates; NaN when there is none (never a made-up zero).
  double translation_mean_m = std::numeric_limits<double>::quiet_NaN();
  double rotation_mean_rad = std::numeric_limits<double>::quiet_NaN();
};

/// Errors of `run` against `truth` (truth[i] is the true T_W_C at query i; same length).
FusionErrors evaluate_run(const fusion::FusionRun& run, const Trajectory& truth);

/// Several sets of query times (s, each non-decreasing) merged into one, so that one run
/// answers them all. For a causal run (fusion::fuse) this is exact: its answers do not
/// change the filter (StreamingFusion::estimate is const), so each set's part of the run
/// equals the run of that set alone, bit for bit. fusion::smooth puts a node at each query
/// time: the other sets' nodes change its answers by rounding only (prediction-only nodes
/// of the same chain), but its counters may then count what happened at another set's
/// query time (e.g. a divergence), so read a smoother's counters from a run of its own.
struct MergedQueries {
  std::vector<double> times_s;  ///< all sets in time order, a lower set first at equal times (s)
  std::vector<size_t> set;      ///< per merged query: the set it belongs to
  size_t set_count = 0;
  /// The run of `times_s` split into the run of each set (each with the whole run's counters).
  std::vector<fusion::FusionRun> split(const fusion::FusionRun& run) const;
};
MergedQueries merge_queries(const std::vector<std::vector<double>>& sets_s);

/// E|x| for x ~ N(0, covariance) in 3-D: E|u| = 2 sqrt(2/pi) for the radius of a standard
/// normal times the average over directions s of sqrt(s^T covariance s) (a 4000-point
/// Fibonacci sphere; relative error below 1e-4). The closed-form mean error of a
/// measurement with that covariance.
double expected_gaussian_norm(const Eigen::Matrix3d& covariance);

}  // namespace camstick::experiments
