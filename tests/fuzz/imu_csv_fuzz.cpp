// libFuzzer harness: the IMU stream reader (core/io/imu_csv.h).
#include "core/io/imu_csv.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size,
                                 [](const std::string& text) { camstick::io::parse_imu_csv(text, 1, "imu_1.csv"); });
}
