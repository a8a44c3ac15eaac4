#include "cli/command.h"

#include <stdexcept>

namespace camstick::cli {
namespace {
std::map<std::string, CommandSetup>& registry() {
  static std::map<std::string, CommandSetup> commands;
  return commands;
}
}  // namespace

const std::map<std::string, CommandSetup>& registered_commands() { return registry(); }

CommandRegistrar::CommandRegistrar(const std::string& name, CommandSetup setup) {
  if (!registry().emplace(name, std::move(setup)).second) {
    throw std::logic_error("command " + name + " registered twice");
  }
}

}  // namespace camstick::cli
