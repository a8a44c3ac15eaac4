#pragma once
/// The filters by name, as `camstick fuse --filter NAME`, the experiments and the
/// benchmarks ask for them: "paper-ukf" (the paper's UKF), "rl-ukf" (that UKF as
/// robot_localization ran it), "eskf" (the error-state filter on SO(3), the best causal
/// one on white tracker noise), "eskf-gm" (eskf with the tracker's correlated error as
/// states), "imu-eskf" (IMU-aided), "imu-eskf-gm" (imu-eskf with the correlated error as
/// states), "controller1", "controller2", "average".
#include <memory>
#include <string>
#include <vector>

#include "core/fusion/filter.h"
#include "core/fusion/options.h"

namespace camstick::fusion {

/// Name of the best causal filter (what the smoother runs over).
inline const char* const kBestFilter = "eskf";

/// The filter called `name` (InputError naming the known ones otherwise).
std::unique_ptr<PoseFilter> make_filter(const std::string& name, const FusionOptions& options);

/// Every known name, in report order.
std::vector<std::string> filter_names();

/// True for the filters that model the tracker's error as a Gauss-Markov process
/// (eskf-gm, imu-eskf-gm); the others take it as white.
bool models_correlated_error(const std::string& name);

/// The filter that is `name` with the tracker's error taken as white ("eskf" for
/// "eskf-gm", "imu-eskf" for "imu-eskf-gm"); empty for a filter that models no correlation.
std::string white_counterpart(const std::string& name);

/// How filter `name` models the tracker's error under `options`, for output manifests:
/// "white", or "Gauss-Markov, correlation time T s, white fraction F" for eskf-gm and
/// imu-eskf-gm.
std::string tracker_error_model(const std::string& name, const FusionOptions& options);

/// The warning for a filter that takes the tracker's error as white where `options` give
/// it a correlation time (its covariances then understate the error); empty otherwise.
std::string correlated_error_warning(const std::string& name, const FusionOptions& options);

}  // namespace camstick::fusion
