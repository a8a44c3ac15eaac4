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

namespace {
std::string& command_line_storage() {
  static std::string line;
  return line;
}
}  // namespace

const std::string& invoked_command_line() { return command_line_storage(); }

void set_invoked_command_line(int argc, char** argv) {
  std::string line = "camstick";
  for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
  command_line_storage() = line;
}

CommandRegistrar::CommandRegistrar(const std::string& name, CommandSetup setup) {
  if (!registry().emplace(name, std::move(setup)).second) {
    throw std::logic_error("command " + name + " registered twice");
  }
}

}  // namespace camstick::cli
