#include "drivers/ros1/image_conversion.h"

#include <fmt/format.h>

#include <cstring>

#include "core/errors.h"
#include "drivers/ros1/image_layout.h"

namespace camstick::drivers {

cv::Mat image_to_mat(const sensor_msgs::Image& image, const std::string& where) {
  return image_pixels_to_mat(image_pixels(image), where);
}

sensor_msgs::Image mat_to_image(const cv::Mat& mat, const std::string& where) {
  sensor_msgs::Image image;
  switch (mat.type()) {
    case CV_8UC1: image.encoding = "mono8"; break;
    case CV_16UC1: image.encoding = "mono16"; break;
    case CV_8UC3: image.encoding = "bgr8"; break;
    case CV_8UC4: image.encoding = "bgra8"; break;
    default:
      throw InputError(fmt::format("{}: image of OpenCV type {} (expected 8-bit gray, BGR, BGRA or 16-bit gray)", where,
                                   mat.type()));
  }
  image.width = static_cast<std::uint32_t>(mat.cols);
  image.height = static_cast<std::uint32_t>(mat.rows);
  image.is_bigendian = 0;
  image.step = static_cast<std::uint32_t>(mat.cols * mat.elemSize());
  image.data.resize(static_cast<size_t>(image.step) * image.height);
  for (int r = 0; r < mat.rows; ++r)
    std::memcpy(image.data.data() + static_cast<size_t>(r) * image.step, mat.ptr(r), image.step);
  return image;
}

}  // namespace camstick::drivers
