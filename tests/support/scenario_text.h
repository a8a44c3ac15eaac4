#pragma once
// The committed default scenarios as text, and variants with one piece replaced, for
// tests of the loader and for short simulated runs.
#include <gtest/gtest.h>

#include <string>

#include "core/io/atomic_file.h"

namespace camstick::testing {

inline std::string scenario_text(const std::string& file_name) {
  return io::read_file(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/" + file_name);
}

/// `text` with the first occurrence of `from` replaced by `to` (fails the test when absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the scenario";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace camstick::testing
