#pragma once
/// A borrowed 8-bit single-channel image (row-major, `stride_bytes` between rows), so
/// that the vision interfaces do not expose OpenCV.
#include <cstddef>
#include <cstdint>

namespace camstick::vision {

struct GrayImage {
  int width = 0, height = 0;          ///< px
  const std::uint8_t* data = nullptr;
  std::size_t stride_bytes = 0;
};

}  // namespace camstick::vision
