// libFuzzer harness: the rosbag importer (drivers/ros1/bag.h) on a file holding the
// input; librosbag's own exceptions must come out as camstick's InputError.
#include "drivers/ros1/bag.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size, [](const std::string& text) {
    camstick::drivers::BagImportSummary summary;
    camstick::drivers::read_bag(camstick::fuzz::as_file(text, ".bag"), camstick::drivers::BagTopics{}, summary);
  });
}
