#pragma once
/// A recorded camera image as the dataset's PNG (images/NAME.png, docs/dataset_format.md):
///   - sensor_msgs/msg/Image: the pixels converted as the ROS 1 import converts them
///     (drivers/ros1/image_layout.h: mono8, mono16, rgb8, bgr8, rgba8, bgra8) and written
///     as PNG;
///   - sensor_msgs/msg/CompressedImage: a PNG (format "png", or image_transport's
///     "rgb8; png compressed bgr8") is written as it is, byte for byte, after it decodes;
///     a JPEG ("jpeg", "bgr8; jpeg compressed bgr8") is decoded and written as PNG (the
///     JPEG's own losses stay; nothing is added). Any other format, or data that does not
///     decode, is an InputError naming `where`.
#include <filesystem>
#include <string>

#include "drivers/ros2/messages.h"

namespace camstick::ros2 {

/// Writes `image` to `png` (std::runtime_error when the file cannot be written).
void write_image_png(const msg::Image& image, const std::filesystem::path& png, const std::string& where);
void write_image_png(const msg::CompressedImage& image, const std::filesystem::path& png, const std::string& where);

}  // namespace camstick::ros2
