#pragma once
/// The `--set key.path=value` option (repeatable) that simulate, reproduce, calibrate,
/// fuse and sweep share: a change to one scenario key, checked by the scenario's strict
/// reader (core/config/overrides.h).
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace camstick::cli {

/// Adds --set to `command`, collecting the raw arguments in `target`.
void add_set_option(CLI::App* command, std::vector<std::string>& target);

}  // namespace camstick::cli
