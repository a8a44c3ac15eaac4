#pragma once
// Runs the camstick program as a user does and captures its exit code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace camstick::testing {

struct CommandRun {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

/// Runs `camstick ARGUMENTS` (the binary of this build) with stderr merged into stdout.
inline CommandRun run_camstick(const std::string& arguments) {
  FILE* pipe = popen((std::string(CAMSTICK_BINARY) + " " + arguments + " 2>&1").c_str(), "r");
  CommandRun r;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace camstick::testing
