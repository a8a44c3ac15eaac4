// camstick: one program for simulation, calibration, fusion and the paper's experiments.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <string>

#include "cli/command.h"
#include "cli/heap_tunables.h"
#include "core/errors.h"
#include "core/system/interrupt.h"
#include "core/version.h"

int main(int argc, char** argv) {
  camstick::cli::reexec_with_heap_tunables(argv);
  CLI::App app{"camstick: ground-truth poses of an underwater camera from an external tracker,\n"
               "and the simulation testbed of that system (Winkel et al., PFG 2023)."};
  app.require_subcommand(1);
  // Ctrl-C / SIGTERM set a stop flag that long loops poll (core/system/interrupt.h).
  camstick::system::install_interrupt_handlers();
  camstick::cli::set_invoked_command_line(argc, argv);
  app.set_version_flag("--version", camstick::version() + " (" + camstick::git_commit() + ")");
  for (const auto& [name, setup] : camstick::cli::registered_commands()) setup(app);
  // A bad command line is bad input like any other: one line, in the form of the others.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "camstick: error: " + std::string(e.what()) + " (see --help)\n";
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // CLI11 uses 0 for --help; every other parse error is bad input.
    return code == 0 ? 0 : 2;
  } catch (const camstick::system::Interrupted& e) {
    // Unwinding has removed every unfinished output set: earlier outputs are untouched.
    std::fprintf(stderr, "camstick: %s; stopped, no partial output left\n", e.what());
    return camstick::system::kInterruptedExitCode;
  } catch (const camstick::InputError& e) {
    std::fprintf(stderr, "camstick: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "camstick: failure: %s\n", e.what());
    return 1;
  }
  return 0;
}
