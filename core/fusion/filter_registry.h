#pragma once
/// The one table of camera-pose filters. A filter is one FilterDescriptor: its name, how to
/// make it, and every property the rest of camstick asks about it. Every list of filters
/// reads this table: `camstick fuse --filter` and its help, the nodes' configuration check,
/// the smoother's list, the driver's gate, the experiments' columns and the benchmarks. The
/// built-in filters are the entries in filter_registry.cpp, in report order; adding a filter
/// is one entry there (or one register_filter() call, as a test does).
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/fusion/filter.h"
#include "core/fusion/options.h"
#include "core/fusion/rts_smoother.h"

namespace camstick::fusion {

/// What a filter is in the comparisons.
enum class FilterRole {
  /// A reference made of the raw measurements, without a motion model: it holds its last
  /// measurement, so the driver's gate allows for the motion since then (filter_driver.h).
  kBaseline,
  /// A causal estimator of the camera pose.
  kEstimator,
  /// A reconstruction of how the paper's system ran, kept to explain a number of the paper;
  /// comparisons on other tracker noise (E9) leave it out.
  kReconstruction,
};

/// How a filter takes the tracker's error (docs/valid_pose.md).
enum class TrackerErrorModel {
  kWhite,        ///< independent from sample to sample
  kGaussMarkov,  ///< a first-order Gauss-Markov process per controller, as states (options.controller_noise)
};

/// The RTS smoother over one filter (rts_smoother.h smooth_over): `stream` in arrival order,
/// `prepared` null or one entry per sample, `imu` in time order, non-decreasing
/// `query_times_s` (s).
using Smoother = FusionRun (*)(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                               const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s,
                               const Pose& T_H1_C, const Pose& T_H2_C, const FusionOptions& options);

struct FilterDescriptor {
  std::string name{};         ///< `--filter NAME`, and what the filter's name() returns
  std::string description{};  ///< one line, for the help and the docs
  /// Makes the filter (InputError for options it cannot run with).
  std::function<std::unique_ptr<PoseFilter>(const FusionOptions&)> make{};
  FilterRole role = FilterRole::kEstimator;
  /// A filter of one controller (1 or 2): it leaves the other's samples unused, so an
  /// unused other controller is no error. 0: it uses both.
  int single_device = 0;
  /// It takes IMU samples (PoseFilter::update_imu); the others never see one, so a
  /// dataset's IMU stream changes nothing of their results.
  bool uses_imu = false;
  /// update() gates its measurements itself (kGated) while gating is on
  /// (eskf.gate_probability < 1); the driver gates every other filter with the same
  /// chi-square test on the innovation, so a new filter is gated without writing a gate.
  bool gates_itself = false;
  TrackerErrorModel error_model = TrackerErrorModel::kWhite;
  /// For a Gauss-Markov filter: the filter that is this one with the error taken as white.
  std::string white_counterpart{};
  /// The RTS smoother over this filter; null: it cannot be smoothed.
  Smoother smoother = nullptr;
};

/// Name of the best causal filter on white tracker noise (what the smoother runs over by default).
inline const char* const kBestFilter = "eskf";

/// Every filter, in report order: the built-in ones, then those registered since.
const std::deque<FilterDescriptor>& filter_descriptors();

/// The filter called `name`; InputError naming the known ones otherwise.
const FilterDescriptor& filter_descriptor(const std::string& name);

/// Adds a filter after the others. InputError for an empty or known name or a descriptor
/// without `make`. References to the other descriptors stay valid. Register before any run
/// reads the table (the table is not guarded against concurrent changes).
void register_filter(FilterDescriptor descriptor);

/// Removes a filter registered with register_filter (a test's); InputError for a built-in
/// or unknown one. References to it dangle afterwards.
void unregister_filter(const std::string& name);

/// The filter called `name` made with `options` (InputError for an unknown name).
std::unique_ptr<PoseFilter> make_filter(const std::string& name, const FusionOptions& options);

/// Every known name, in report order.
std::vector<std::string> filter_names();

/// True for the filters that model the tracker's error as a Gauss-Markov process.
bool models_correlated_error(const std::string& name);

/// The white counterpart of filter `name`; empty for a filter that models no correlation.
std::string white_counterpart(const std::string& name);

/// How filter `name` models the tracker's error under `options`, for output manifests:
/// "white", or "Gauss-Markov, correlation time T s, white fraction F".
std::string tracker_error_model(const std::string& name, const FusionOptions& options);

/// The warning for a filter that takes the tracker's error as white where `options` give
/// it a correlation time (its covariances then understate the error); empty otherwise.
std::string correlated_error_warning(const std::string& name, const FusionOptions& options);

}  // namespace camstick::fusion
