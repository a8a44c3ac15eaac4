#pragma once
/// Subcommands of the `camstick` program register themselves here; each is a thin
/// layer over a library call. Errors: throw camstick::InputError for bad input (exit 2,
/// one line naming the file, line, key or value); any other exception exits 1.
#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <string>

namespace camstick::cli {

using CommandSetup = std::function<void(CLI::App& parent)>;

struct CommandRegistrar {
  CommandRegistrar(const std::string& name, CommandSetup setup);
};

/// Every registered setup, by subcommand name.
const std::map<std::string, CommandSetup>& registered_commands();

/// The command line of this run as "camstick ARGS..." (program path dropped, so that
/// reports do not depend on where the binary lives); set once by main().
const std::string& invoked_command_line();
void set_invoked_command_line(int argc, char** argv);

#define CAMSTICK_REGISTER_COMMAND(name, setup) \
  static const ::camstick::cli::CommandRegistrar camstick_command_##setup(name, setup)

}  // namespace camstick::cli
