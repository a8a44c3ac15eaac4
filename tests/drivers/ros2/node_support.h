#pragma once
// Runs the independent clients of js/ (the MCAP project's and Foxglove's own libraries,
// installed by `npm ci` into the build tree) with Debian's node.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/system/spawn.h"

namespace camstick::ros2::testing {

/// Runs js/`script` with `arguments`; "" when it exited 0, else its status and stderr.
inline std::string run_node(const std::string& script, const std::vector<std::string>& arguments,
                            const std::filesystem::path& log) {
  std::vector<std::string> argv{std::string(CAMSTICK_JS_SCRIPTS) + "/" + script};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  system::SpawnOptions options;
  options.stderr_file = log;
  options.environment = {std::string("NODE_PATH=") + CAMSTICK_JS_MODULES};
  const system::SpawnResult r = system::run_process(CAMSTICK_NODE, argv, options);
  std::ifstream in(log);
  const std::string errors((std::istreambuf_iterator<char>(in)), {});
  return r.exited_ok() ? "" : script + " " + r.describe() + ": " + errors;
}

inline nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace camstick::ros2::testing

/// Skips a test that needs node, saying why, when the build found none.
#define CAMSTICK_REQUIRE_NODE()                                                                          \
  if (std::string(CAMSTICK_NODE).empty())                                                                \
    GTEST_SKIP() << "node is not installed (tools/quickstart.sh installs Debian's nodejs and npm): the " \
                    "independent MCAP/CDR clients cannot run";                                           \
  ASSERT_TRUE(std::filesystem::exists(CAMSTICK_JS_MODULES))                                              \
      << CAMSTICK_JS_MODULES << " is missing: the build runs npm ci"
