#pragma once
// Shared by the libFuzzer harnesses (tools/fuzz/): a reader may refuse its input only
// with camstick::InputError (one line naming file and line); any other exception — a
// yaml-cpp exception, std::out_of_range, std::bad_alloc from a length read off the
// input — escapes to the CLI as "exit 1, no file named" and is a finding: the harness
// aborts, so libFuzzer records the input as a crash. ASan reports memory errors.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <typeinfo>
#include <string>

#include "core/errors.h"

namespace camstick::fuzz {

template <typename Parse>
int run_one(const std::uint8_t* data, std::size_t size, Parse parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse(text);
  } catch (const InputError&) {
    // The expected refusal of bad input.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: escaped %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}

/// A file holding `text` for the readers that take a path (one per process, rewritten).
std::string as_file(const std::string& text, const char* suffix);

}  // namespace camstick::fuzz
