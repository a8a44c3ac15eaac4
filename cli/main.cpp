// camstick: one program for simulation, calibration, fusion and the paper's experiments.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/heap_tunables.h"
#include "core/errors.h"
#include "core/system/interrupt.h"
#include "core/version.h"

namespace {

/// Levenshtein distance, for the nearest command name.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The message for a first argument that is no command ("" when it is one, or an option).
std::string unknown_command_message(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  const std::string given = argv[1];
  const auto& commands = camstick::cli::registered_commands();
  if (commands.count(given)) return "";
  std::string names, nearest;
  std::size_t best = 3;  // at most two edits away, or no suggestion
  for (const auto& [name, setup] : commands) {
    names += (names.empty() ? "" : ", ") + name;
    if (const std::size_t d = edit_distance(given, name); d < best) best = d, nearest = name;
  }
  return "unknown command '" + camstick::one_line(given) + "' (expected one of: " + names + ")" +
         (nearest.empty() ? "" : "; did you mean '" + nearest + "'?");
}

}  // namespace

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
    return "camstick: error: " + camstick::one_line(e.what()) + " (see --help)\n";
  });
  if (const std::string unknown = unknown_command_message(argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "camstick: error: %s (see --help)\n", unknown.c_str());
    return 2;
  }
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
    std::fprintf(stderr, "camstick: failure: %s\n", camstick::one_line(e.what()).c_str());
    return 1;
  }
  return 0;
}
