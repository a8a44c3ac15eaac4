#pragma once
// Runs the camstick program as a user does and captures its exit code and output, without
// a shell (core/system/spawn.h): the arguments reach camstick exactly as given.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/system/spawn.h"

namespace camstick::testing {

struct CommandRun {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

/// Runs the binary of this build with `arguments` (an argument vector, never split or
/// interpreted) and `environment` ("NAME=value") added; stderr merged into stdout.
inline CommandRun run_camstick(const std::vector<std::string>& arguments,
                               const std::vector<std::string>& environment = {},
                               const std::optional<std::filesystem::path>& working_directory = std::nullopt) {
  static int counter = 0;
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() /
      ("camstick_run_" + std::to_string(::getpid()) + "_" + std::to_string(++counter) + ".log");
  system::SpawnOptions options;
  options.stdout_file = log;
  options.stderr_to_stdout = true;
  options.environment = environment;
  options.working_directory = working_directory;
  const system::SpawnResult result = system::run_process(CAMSTICK_BINARY, arguments, options);
  CommandRun r;
  r.exit_code = result.exit_code;
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  r.output = text.str();
  std::error_code ignored;
  std::filesystem::remove(log, ignored);
  return r;
}

/// The same with the arguments given as one line split at spaces (no quoting: an
/// argument with a space needs the vector form).
inline CommandRun run_camstick(const std::string& arguments) {
  std::vector<std::string> words;
  std::istringstream in(arguments);
  for (std::string word; in >> word;) words.push_back(word);
  return run_camstick(words);
}

}  // namespace camstick::testing
