#pragma once
/// The filters by name, as `camstick fuse --filter NAME`, the experiments and the
/// benchmarks ask for them: "paper-ukf" (the paper's UKF), "rl-ukf" (that UKF as robot_localization ran it), "eskf" (the error-state
/// filter on SO(3), the best causal one), "controller1", "controller2", "average".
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

}  // namespace camstick::fusion
