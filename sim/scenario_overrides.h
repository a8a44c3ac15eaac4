#pragma once
/// A scenario loaded with `--set key.path=value` overrides (core/config/overrides.h) applied
/// to the parsed file before the strict reader (scenario.h) sees it.
#include <string>
#include <vector>

#include "core/config/overrides.h"
#include "sim/scenario.h"

namespace camstick::sim {

/// Loads a scenario file with the overrides applied, through the strict reader (its
/// calibration: and fusion: sections too). An error about an overridden key names the
/// --set argument (config::located_at_override).
Scenario load_scenario(const std::string& path, const std::vector<config::Override>& overrides);

}  // namespace camstick::sim
