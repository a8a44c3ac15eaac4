#include "cli/validators.h"

#include <cmath>
#include <string>

namespace camstick::cli {
namespace {

CLI::Validator number_check(bool strictly_positive) {
  return CLI::Validator(
      [strictly_positive](std::string& input) -> std::string {
        double value = 0.0;
        const bool number = CLI::detail::lexical_cast(input, value) && std::isfinite(value);
        if (number && (strictly_positive ? value > 0.0 : value >= 0.0)) return {};
        return std::string("must be a number ") + (strictly_positive ? "> 0" : ">= 0") + " (got " + input + ")";
      },
      strictly_positive ? "POSITIVE" : "NONNEGATIVE");
}

}  // namespace

const CLI::Validator& non_negative() {
  static const CLI::Validator check = number_check(false);
  return check;
}

const CLI::Validator& positive() {
  static const CLI::Validator check = number_check(true);
  return check;
}

}  // namespace camstick::cli
