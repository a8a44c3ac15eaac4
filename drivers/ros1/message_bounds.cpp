#include "drivers/ros1/message_bounds.h"

#include <fmt/format.h>

#include <cstring>

#include "core/errors.h"

namespace camstick::drivers {
namespace {

/// Reads a serialised message front to back; every read checks what is left.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size, const std::string& where) : p_(data), left_(size), where_(where) {}
  std::uint32_t u32(const char* field) {
    need(4, field);
    std::uint32_t v;
    std::memcpy(&v, p_, 4);  // little endian, as ROS serialises and x86 reads
    skip(4, field);
    return v;
  }
  void skip(std::size_t n, const char* field) {
    need(n, field);
    p_ += n;
    left_ -= n;
  }
  void string(const char* field) { skip(u32(field), field); }
  /// std_msgs/Header: seq, stamp (sec, nsec), frame_id.
  void header() {
    skip(12, "header");
    string("header.frame_id");
  }
  /// An array count, which must leave at least `element_bytes` per element.
  void array(const char* field, std::size_t element_bytes) {
    const std::uint32_t n = u32(field);
    if (n > left_ / element_bytes) {
      throw InputError(fmt::format("{}: {} claims {} elements of at least {} bytes in the {} bytes left (expected an "
                                   "intact message; the file is damaged)",
                                   where_, field, n, element_bytes, left_));
    }
  }

 private:
  void need(std::size_t n, const char* field) const {
    if (n > left_) {
      throw InputError(fmt::format("{}: the message ends inside {} ({} bytes needed, {} left; the file is damaged)",
                                   where_, field, n, left_));
    }
  }
  const std::uint8_t* p_;
  std::size_t left_;
  const std::string& where_;
};

// Smallest serialised geometry_msgs/TransformStamped: a header with an empty frame_id
// (4 + 8 + 4), an empty child_frame_id (4), translation and rotation (7 doubles).
constexpr std::size_t kMinTransformBytes = 16 + 4 + 7 * 8;

}  // namespace

void check_message_array_lengths(const std::string& datatype, const std::uint8_t* data, std::size_t size,
                                 const std::string& where) {
  Cursor c(data, size, where);
  if (datatype == "tf2_msgs/TFMessage") {
    c.array("transforms", kMinTransformBytes);
  } else if (datatype == "sensor_msgs/Image") {
    c.header();
    c.skip(8, "height, width");
    c.string("encoding");
    c.skip(1 + 4, "is_bigendian, step");
    c.array("data", 1);
  } else if (datatype == "sensor_msgs/CameraInfo") {
    c.header();
    c.skip(8, "height, width");
    c.string("distortion_model");
    c.array("D", 8);
  }
}

}  // namespace camstick::drivers
