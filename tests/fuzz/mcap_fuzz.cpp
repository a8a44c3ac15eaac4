// libFuzzer harness: the MCAP reader (drivers/ros2/mcap_reader.h) on a file holding the
// input, every message decoded by its type; a chunk may declare at most 4 MB (the
// reader's memory bound, kept under the fuzzer's RSS limit).
#include "drivers/ros2/mcap_reader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size, [](const std::string& text) {
    camstick::ros2::McapReaderOptions options;
    options.max_chunk_bytes = 4u << 20;
    camstick::ros2::McapReader reader(camstick::fuzz::as_file(text, ".mcap"), options);
    reader.topics();
    while (const camstick::ros2::BagMessage* m = reader.next()) {
      try {
        m->decode();
      } catch (const camstick::InputError&) {
        // A message that does not decode is refused on its own; the file reads on.
      }
    }
  });
}
