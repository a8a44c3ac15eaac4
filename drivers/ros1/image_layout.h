#pragma once
/// The pixels of a sensor_msgs/Image (ROS 1 and ROS 2 carry the same fields) as an OpenCV
/// matrix, without ROS types, so that both imports convert them one way (cv_bridge is
/// not packaged for Debian; the encodings camera drivers publish are converted here).
#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace camstick::drivers {

/// A view of an Image message's fields (the bytes are not copied).
struct ImagePixels {
  std::string encoding;                 ///< sensor_msgs/image_encodings: "mono8", "rgb8", ...
  std::uint32_t width = 0, height = 0;  ///< px
  std::uint32_t step = 0;               ///< bytes per row
  bool is_bigendian = false;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  ///< bytes at data
};

/// The image in the channel order cv::imwrite expects (BGR, BGRA, gray 8 or 16 bit, host
/// byte order). Encodings: mono8, mono16, rgb8, bgr8, rgba8, bgra8 (and 8UC1, 16UC1,
/// 8UC3, 8UC4); another, or fewer bytes than step x height, is an InputError naming
/// `where`.
cv::Mat image_pixels_to_mat(const ImagePixels& image, const std::string& where);

/// The view of any message with sensor_msgs/Image's fields (ROS 1's and camstick's ROS 2 one).
template <class ImageMessage>
ImagePixels image_pixels(const ImageMessage& image) {
  ImagePixels pixels;
  pixels.encoding = image.encoding;
  pixels.width = image.width;
  pixels.height = image.height;
  pixels.step = image.step;
  pixels.is_bigendian = image.is_bigendian != 0;
  pixels.data = image.data.data();
  pixels.size = image.data.size();
  return pixels;
}

}  // namespace camstick::drivers
