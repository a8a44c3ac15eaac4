// libFuzzer harness: the rosbag2 sqlite3 reader (drivers/ros2/sqlite_bag_reader.h) on a
// file holding the input, every message decoded by its type: sqlite's own errors must
// come out as camstick's InputError.
#include "drivers/ros2/sqlite_bag_reader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size, [](const std::string& text) {
    camstick::ros2::SqliteBagReader reader(camstick::fuzz::as_file(text, ".db3"));
    while (const camstick::ros2::BagMessage* m = reader.next()) {
      try {
        m->decode();
      } catch (const camstick::InputError&) {
      }
    }
  });
}
