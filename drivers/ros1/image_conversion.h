#pragma once
/// sensor_msgs/Image pixel layouts <-> OpenCV matrices (cv_bridge is not packaged for
/// Debian; the few encodings a camera driver publishes are converted here). Only ROS
/// translation units include this header.
#include <opencv2/core.hpp>
#include <sensor_msgs/Image.h>

#include <string>

namespace camstick::drivers {

/// The image as an OpenCV matrix in the channel order cv::imwrite expects (BGR, BGRA,
/// gray 8 or 16 bit). Encodings: mono8, mono16, rgb8, bgr8, rgba8, bgra8; anything else,
/// or a buffer smaller than step x height, is an InputError naming `where`.
cv::Mat image_to_mat(const sensor_msgs::Image& image, const std::string& where);
/// A gray (8 or 16 bit), BGR or BGRA matrix as an Image (mono8, mono16, bgr8, bgra8).
sensor_msgs::Image mat_to_image(const cv::Mat& mat, const std::string& where);

}  // namespace camstick::drivers
