#include "drivers/ros1/image_layout.h"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include "core/errors.h"

namespace camstick::drivers {

cv::Mat image_pixels_to_mat(const ImagePixels& image, const std::string& where) {
  int type = 0, code = -1;
  const std::string& e = image.encoding;
  if (e == "mono8" || e == "8UC1") {
    type = CV_8UC1;
  } else if (e == "mono16" || e == "16UC1") {
    type = CV_16UC1;
  } else if (e == "bgr8" || e == "8UC3") {
    type = CV_8UC3;
  } else if (e == "rgb8") {
    type = CV_8UC3;
    code = cv::COLOR_RGB2BGR;
  } else if (e == "bgra8" || e == "8UC4") {
    type = CV_8UC4;
  } else if (e == "rgba8") {
    type = CV_8UC4;
    code = cv::COLOR_RGBA2BGRA;
  } else {
    throw InputError(
        fmt::format("{}: image encoding '{}' (expected mono8, mono16, rgb8, bgr8, rgba8 or bgra8)", where, e));
  }
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * CV_ELEM_SIZE(type);
  if (image.width == 0 || image.height == 0 || image.width > (1u << 20) || image.height > (1u << 20) ||
      image.step < row_bytes || image.size < static_cast<std::size_t>(image.step) * image.height) {
    throw InputError(
        fmt::format("{}: image {}x{} with step {} and {} bytes (expected step >= {} and step x height "
                    "bytes)",
                    where, image.width, image.height, image.step, image.size, row_bytes));
  }
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width), type,
                     const_cast<std::uint8_t*>(image.data), image.step);
  cv::Mat out;
  if (code >= 0) {
    cv::cvtColor(view, out, code);
  } else {
    out = view.clone();
  }
  if (type == CV_16UC1 && image.is_bigendian) {
    // PNG writing wants host order; ROS may carry big-endian 16-bit pixels.
    for (int r = 0; r < out.rows; ++r) {
      auto* p = out.ptr<std::uint16_t>(r);
      for (int c = 0; c < out.cols; ++c) p[c] = static_cast<std::uint16_t>((p[c] >> 8) | (p[c] << 8));
    }
  }
  return out;
}

}  // namespace camstick::drivers
