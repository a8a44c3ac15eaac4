#include "experiments/experiment.h"

#include <stdexcept>
#include <tuple>

namespace camstick::experiments {
namespace {
ExperimentRegistry& registry() {
  static ExperimentRegistry entries;
  return entries;
}

/// "E2R" -> {"E", 2, "R"}: the leading letters, the number after them, the rest.
std::tuple<std::string, long, std::string> id_parts(const std::string& id) {
  const std::size_t digits = id.find_first_of("0123456789");
  if (digits == std::string::npos) return {id, -1, ""};
  const std::size_t rest = id.find_first_not_of("0123456789", digits);
  const std::string number = id.substr(digits, rest == std::string::npos ? std::string::npos : rest - digits);
  return {id.substr(0, digits), number.size() > 9 ? -1 : std::stol(number),
          rest == std::string::npos ? "" : id.substr(rest)};
}
}  // namespace

bool ExperimentIdOrder::operator()(const std::string& a, const std::string& b) const {
  const auto pa = id_parts(a), pb = id_parts(b);
  return pa != pb ? pa < pb : a < b;
}

const ExperimentRegistry& registered_experiments() { return registry(); }

ExperimentRegistrar::ExperimentRegistrar(const std::string& id, const std::string& title,
                                         ExperimentFunction run) {
  if (!registry().emplace(id, ExperimentEntry{id, title, std::move(run)}).second) {
    throw std::logic_error("experiment " + id + " registered twice");
  }
}

}  // namespace camstick::experiments
