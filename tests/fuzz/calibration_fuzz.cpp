// libFuzzer harness: the hand-eye calibration file reader (core/io/calibration_file.h).
#include "core/io/calibration_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size, [](const std::string& text) {
    camstick::io::read_calibration(camstick::fuzz::as_file(text, ".yaml"));
  });
}
