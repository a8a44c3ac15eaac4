// libFuzzer harness: rosbag2's metadata.yaml reader (drivers/ros2/bag_metadata.h).
#include "drivers/ros2/bag_metadata.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(
      data, size, [](const std::string& text) { camstick::ros2::parse_bag_metadata(text, "metadata.yaml"); });
}
