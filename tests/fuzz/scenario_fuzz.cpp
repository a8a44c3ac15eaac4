// libFuzzer harness: the YAML scenario loader (sim/scenario.h), validation included.
#include "sim/scenario.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size,
                                 [](const std::string& text) { camstick::sim::parse_scenario(text, "fuzz.yaml"); });
}
