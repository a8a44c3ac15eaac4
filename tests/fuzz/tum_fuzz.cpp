// libFuzzer harness: the TUM trajectory reader (core/io/tum.h).
#include "core/io/tum.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size,
                                 [](const std::string& text) { camstick::io::parse_tum(text, "fuzz.tum"); });
}
