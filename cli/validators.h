#pragma once
/// Number checks for command-line options whose message names the rule and the value
/// given ("--seed: must be a number >= 0 (got -1)"), where CLI11's own ranges print
/// the limits of a double (a 300-digit bound).
#include <CLI/CLI.hpp>

namespace camstick::cli {

/// A number >= 0.
const CLI::Validator& non_negative();
/// A number > 0.
const CLI::Validator& positive();

}  // namespace camstick::cli
