#include "experiments/experiment.h"

#include <stdexcept>

namespace camstick::experiments {
namespace {
std::map<std::string, ExperimentEntry>& registry() {
  static std::map<std::string, ExperimentEntry> entries;
  return entries;
}
}  // namespace

const std::map<std::string, ExperimentEntry>& registered_experiments() { return registry(); }

ExperimentRegistrar::ExperimentRegistrar(const std::string& id, const std::string& title,
                                         ExperimentFunction run) {
  if (!registry().emplace(id, ExperimentEntry{id, title, std::move(run)}).second) {
    throw std::logic_error("experiment " + id + " registered twice");
  }
}

}  // namespace camstick::experiments
