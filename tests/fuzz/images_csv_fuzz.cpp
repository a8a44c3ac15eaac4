// libFuzzer harness: the images.csv reader (core/io/dataset.h).
#include "core/io/dataset_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size,
                                 [](const std::string& text) { camstick::io::parse_images_csv(text, "images.csv"); });
}
