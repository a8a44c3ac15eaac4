// libFuzzer harness: the libsurvive recording reader (drivers/formats/libsurvive_recording.h).
#include "drivers/formats/libsurvive_recording.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size, [](const std::string& text) {
    camstick::drivers::parse_libsurvive_recording(text, "fuzz.rec", {"WM0", "WM1"});
  });
}
