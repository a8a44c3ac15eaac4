// libFuzzer harness: the camera intrinsics reader (camstick, Kalibr camchain, OpenCV
// FileStorage; drivers/formats/camera_intrinsics.h).
#include "drivers/formats/camera_intrinsics.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return camstick::fuzz::run_one(data, size, [](const std::string& text) {
    camstick::drivers::parse_intrinsics(text, "fuzz_camera.yaml");
  });
}
