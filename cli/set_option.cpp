#include "cli/set_option.h"

namespace camstick::cli {

void add_set_option(CLI::App* command, std::vector<std::string>& target) {
  command->add_option("--set", target,
                      "Override a scenario key before it is read, e.g. --set rates.tracking_hz=120 or "
                      "--set fusion.eskf.jerk_psd_m2_s5=1e-4 (repeatable; YAML values, lists as [a, b])")
      // One value per --set, so that a following positional argument is not taken for one.
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace camstick::cli
