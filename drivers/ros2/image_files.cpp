#include "drivers/ros2/image_files.h"

#include <fmt/format.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "core/errors.h"
#include "drivers/ros1/image_layout.h"

namespace camstick::ros2 {

namespace {

void write_png(const cv::Mat& mat, const std::filesystem::path& png) {
  if (!cv::imwrite(png.string(), mat)) throw std::runtime_error(png.string() + ": cannot write PNG");
}

void write_bytes(const std::vector<std::uint8_t>& bytes, const std::filesystem::path& png) {
  std::FILE* f = std::fopen(png.string().c_str(), "wb");
  const bool ok = f != nullptr && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (f != nullptr && std::fclose(f) != 0) throw std::runtime_error(png.string() + ": cannot write");
  if (!ok) throw std::runtime_error(png.string() + ": cannot write");
}

/// "png", "jpeg" or "" from a CompressedImage.format ("png", "jpeg", "rgb8; png compressed bgr8").
std::string codec_of(const std::string& format) {
  const std::string f = format.substr(format.find(';') == std::string::npos ? 0 : format.find(';') + 1);
  if (f.find("png") != std::string::npos) return "png";
  if (f.find("jpeg") != std::string::npos || f.find("jpg") != std::string::npos) return "jpeg";
  return "";
}

}  // namespace

void write_image_png(const msg::Image& image, const std::filesystem::path& png, const std::string& where) {
  write_png(drivers::image_pixels_to_mat(drivers::image_pixels(image), where), png);
}

void write_image_png(const msg::CompressedImage& image, const std::filesystem::path& png, const std::string& where) {
  const std::string codec = codec_of(image.format);
  if (codec.empty()) {
    throw InputError(fmt::format("{}: CompressedImage format '{}' (expected png or jpeg)", where, image.format));
  }
  const cv::Mat decoded = cv::imdecode(image.data, cv::IMREAD_UNCHANGED);
  if (decoded.empty()) {
    throw InputError(
        fmt::format("{}: CompressedImage data ({} bytes) does not decode as {} (expected a complete "
                    "{} image)",
                    where, image.data.size(), codec, codec));
  }
  if (codec == "png") {
    write_bytes(image.data, png);  // the recorded PNG itself: the same bytes, the same pixels
  } else {
    write_png(decoded, png);
  }
}

}  // namespace camstick::ros2
