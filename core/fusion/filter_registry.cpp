#include "core/fusion/filter_registry.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/fusion/baselines.h"
#include "core/fusion/eskf.h"
#include "core/fusion/eskf_gm.h"
#include "core/fusion/imu_eskf.h"
#include "core/fusion/paper_ukf.h"
#include "core/fusion/rl_ukf.h"

namespace camstick::fusion {

std::vector<std::string> filter_names() {
  return {"controller1", "controller2", "average", "paper-ukf", "rl-ukf", "eskf", "eskf-gm", "imu-eskf", "imu-eskf-gm"};
}

std::unique_ptr<PoseFilter> make_filter(const std::string& name, const FusionOptions& options) {
  if (name == "paper-ukf") return std::make_unique<PaperUkf>(options);
  if (name == "rl-ukf") return std::make_unique<RlUkf>(options);
  if (name == "eskf") return std::make_unique<Eskf>(options);
  if (name == "eskf-gm") return std::make_unique<EskfGm>(options);
  if (name == "imu-eskf") return std::make_unique<ImuEskf>(options);
  if (name == "imu-eskf-gm") return std::make_unique<ImuEskfGm>(options);
  if (name == "controller1") return std::make_unique<SingleControllerFilter>(1);
  if (name == "controller2") return std::make_unique<SingleControllerFilter>(2);
  if (name == "average") return std::make_unique<AverageFilter>(options);
  throw InputError(fmt::format("unknown filter '{}' (expected one of: {})", name, fmt::join(filter_names(), ", ")));
}

std::string white_counterpart(const std::string& name) {
  if (name == "eskf-gm") return "eskf";
  if (name == "imu-eskf-gm") return "imu-eskf";
  return "";
}

bool models_correlated_error(const std::string& name) { return !white_counterpart(name).empty(); }

std::string tracker_error_model(const std::string& name, const FusionOptions& options) {
  if (!models_correlated_error(name)) return "white";
  const ControllerNoise& noise = options.controller_noise;
  return fmt::format("Gauss-Markov, correlation time {} s, white fraction {}", noise.correlation_time_s,
                     noise.white_fraction);
}

std::string correlated_error_warning(const std::string& name, const FusionOptions& options) {
  if (!(options.controller_noise.correlation_time_s > 0.0) || models_correlated_error(name)) return "";
  return fmt::format(
      "the fusion options give the tracker error a correlation time of {} s, but filter {} takes it as white: its "
      "covariances understate the error (docs/valid_pose.md); filters eskf-gm and imu-eskf-gm model it",
      options.controller_noise.correlation_time_s, name);
}

const char* to_string(CameraEstimate::Status status) {
  switch (status) {
    case CameraEstimate::Status::kValid: return "valid";
    case CameraEstimate::Status::kNotInitialized: return "not_initialized";
    case CameraEstimate::Status::kTimedOut: return "timed_out";
    case CameraEstimate::Status::kBeyondHistory: return "beyond_history";
    case CameraEstimate::Status::kUncertain: return "uncertain";
  }
  return "unknown";
}

}  // namespace camstick::fusion
