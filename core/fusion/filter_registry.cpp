#include "core/fusion/filter_registry.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/errors.h"
#include "core/fusion/baselines.h"
#include "core/fusion/eskf.h"
#include "core/fusion/eskf_gm.h"
#include "core/fusion/imu_eskf.h"
#include "core/fusion/paper_ukf.h"
#include "core/fusion/rl_ukf.h"

namespace camstick::fusion {
namespace {

template <class Filter>
std::unique_ptr<PoseFilter> made_with_options(const FusionOptions& options) {
  return std::make_unique<Filter>(options);
}

/// The built-in filters, in report order: one entry each.
std::deque<FilterDescriptor> built_in_filters() {
  using Role = FilterRole;
  using Error = TrackerErrorModel;
  return {
      {.name = "controller1",
       .description = "the camera pose from controller 1 alone (its newest sample through X_1)",
       .make = [](const FusionOptions&) { return std::make_unique<SingleControllerFilter>(1); },
       .role = Role::kBaseline,
       .single_device = 1},
      {.name = "controller2",
       .description = "the camera pose from controller 2 alone (its newest sample through X_2)",
       .make = [](const FusionOptions&) { return std::make_unique<SingleControllerFilter>(2); },
       .role = Role::kBaseline,
       .single_device = 2},
      {.name = "average",
       .description = "the average of both controllers' camera poses, sample by sample",
       .make = made_with_options<AverageFilter>,
       .role = Role::kBaseline},
      {.name = "paper-ukf",
       .description = "the paper's UKF (15 states, constant acceleration)",
       .make = made_with_options<PaperUkf>},
      {.name = "rl-ukf",
       .description = "the paper's UKF as robot_localization ran it (two pose inputs per step)",
       .make = made_with_options<RlUkf>,
       .role = Role::kReconstruction},
      {.name = "eskf",
       .description = "the error-state filter on SO(3), the best causal one on white tracker noise",
       .make = made_with_options<Eskf>,
       .gates_itself = true,
       .smoother = &smooth_over<Eskf>},
      {.name = "eskf-gm",
       .description = "eskf with each controller's correlated error as Gauss-Markov states",
       .make = made_with_options<EskfGm>,
       .gates_itself = true,
       .error_model = Error::kGaussMarkov,
       .white_counterpart = "eskf",
       .smoother = &smooth_over<EskfGm>},
      // The IMU filters gate with their own innovation: the driver's test once (without
      // error states), the only right one with them (the driver's would not know them).
      {.name = "imu-eskf",
       .description = "the error-state filter propagated with the IMU samples",
       .make = made_with_options<ImuEskf>,
       .uses_imu = true,
       .gates_itself = true,
       .smoother = &smooth_over<ImuEskf>},
      {.name = "imu-eskf-gm",
       .description = "imu-eskf with each controller's correlated error as Gauss-Markov states",
       .make = made_with_options<ImuEskfGm>,
       .uses_imu = true,
       .gates_itself = true,
       .error_model = Error::kGaussMarkov,
       .white_counterpart = "imu-eskf",
       .smoother = &smooth_over<ImuEskfGm>},
  };
}

/// The table: the built-in filters, then the registered ones.
struct Table {
  std::deque<FilterDescriptor> filters = built_in_filters();
  size_t built_in = filters.size();
};

Table& registry() {
  static Table table;
  return table;
}

std::deque<FilterDescriptor>& table() { return registry().filters; }

const FilterDescriptor* find(const std::string& name) {
  for (const FilterDescriptor& d : table()) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

/// "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& names) {
  if (names.size() < 2) return names.empty() ? "" : names.front();
  return fmt::format("{} and {}", fmt::join(names.begin(), names.end() - 1, ", "), names.back());
}

}  // namespace

const std::deque<FilterDescriptor>& filter_descriptors() { return table(); }

const FilterDescriptor& filter_descriptor(const std::string& name) {
  if (const FilterDescriptor* d = find(name)) return *d;
  throw InputError(fmt::format("unknown filter '{}' (expected one of: {})", name, fmt::join(filter_names(), ", ")));
}

void register_filter(FilterDescriptor descriptor) {
  if (descriptor.name.empty() || !descriptor.make) {
    throw InputError(fmt::format("filter registration '{}': a name and a factory are required", descriptor.name));
  }
  if (find(descriptor.name)) throw InputError(fmt::format("filter '{}' is registered already", descriptor.name));
  table().push_back(std::move(descriptor));
}

void unregister_filter(const std::string& name) {
  std::deque<FilterDescriptor>& filters = table();
  const auto it =
      std::find_if(filters.begin(), filters.end(), [&](const FilterDescriptor& d) { return d.name == name; });
  if (it == filters.end() || it < filters.begin() + static_cast<long>(registry().built_in)) {
    throw InputError(fmt::format("filter '{}' was not registered with register_filter", name));
  }
  filters.erase(it);
}

std::unique_ptr<PoseFilter> make_filter(const std::string& name, const FusionOptions& options) {
  return filter_descriptor(name).make(options);
}

std::vector<std::string> filter_names() {
  std::vector<std::string> names;
  for (const FilterDescriptor& d : table()) names.push_back(d.name);
  return names;
}

bool models_correlated_error(const std::string& name) {
  return filter_descriptor(name).error_model == TrackerErrorModel::kGaussMarkov;
}

std::string white_counterpart(const std::string& name) { return filter_descriptor(name).white_counterpart; }

std::string tracker_error_model(const std::string& name, const FusionOptions& options) {
  if (!models_correlated_error(name)) return "white";
  const ControllerNoise& noise = options.controller_noise;
  return fmt::format("Gauss-Markov, correlation time {} s, white fraction {}", noise.correlation_time_s,
                     noise.white_fraction);
}

std::string correlated_error_warning(const std::string& name, const FusionOptions& options) {
  if (!(options.controller_noise.correlation_time_s > 0.0) || models_correlated_error(name)) return "";
  std::vector<std::string> modelling;
  for (const FilterDescriptor& d : table()) {
    if (d.error_model == TrackerErrorModel::kGaussMarkov) modelling.push_back(d.name);
  }
  return fmt::format(
      "the fusion options give the tracker error a correlation time of {} s, but filter {} takes it as white: its "
      "covariances understate the error (docs/valid_pose.md); filters {} model it",
      options.controller_noise.correlation_time_s, name, listed(modelling));
}

const char* to_string(CameraEstimate::Status status) {
  switch (status) {
    case CameraEstimate::Status::kValid: return "valid";
    case CameraEstimate::Status::kNotInitialized: return "not_initialized";
    case CameraEstimate::Status::kTimedOut: return "timed_out";
    case CameraEstimate::Status::kBeyondHistory: return "beyond_history";
    case CameraEstimate::Status::kUncertain: return "uncertain";
    case CameraEstimate::Status::kImplausible: return "implausible";
  }
  return "unknown";
}

}  // namespace camstick::fusion
