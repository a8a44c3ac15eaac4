// libFuzzer harness: the stamped covariance reader (core/io/covariance_csv.h).
#include "core/io/covariance_csv.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size, [](const std::string& text) {
    camstick::io::parse_covariance_csv(text, "target_in_camera_covariance.csv");
  });
}
