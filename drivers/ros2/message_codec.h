#pragma once
/// CDR encoders and decoders of the messages in messages.h, field by field in the order
/// of their .msg definitions (message_definitions.h). decode_cdr<T>() reads a whole
/// message with its encapsulation header (either endianness) and throws InputError
/// naming `where` and the field for a malformed one; encode_cdr() writes CDR_LE. Decoding
/// does not judge values (a NaN decodes as NaN): message_checks.h does, on conversion to
/// core types.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "drivers/ros2/cdr_reader.h"
#include "drivers/ros2/cdr_writer.h"
#include "drivers/ros2/messages.h"

namespace camstick::ros2 {

#define CAMSTICK_ROS2_CODEC(TYPE)                   \
  void decode(CdrReader& reader, msg::TYPE& value); \
  void encode(CdrWriter& writer, const msg::TYPE& value);
CAMSTICK_ROS2_CODEC(Time)
CAMSTICK_ROS2_CODEC(Header)
CAMSTICK_ROS2_CODEC(Vector3)
CAMSTICK_ROS2_CODEC(Point)
CAMSTICK_ROS2_CODEC(Quaternion)
CAMSTICK_ROS2_CODEC(Pose)
CAMSTICK_ROS2_CODEC(PoseStamped)
CAMSTICK_ROS2_CODEC(PoseWithCovariance)
CAMSTICK_ROS2_CODEC(PoseWithCovarianceStamped)
CAMSTICK_ROS2_CODEC(Transform)
CAMSTICK_ROS2_CODEC(TransformStamped)
CAMSTICK_ROS2_CODEC(TFMessage)
CAMSTICK_ROS2_CODEC(Imu)
CAMSTICK_ROS2_CODEC(RegionOfInterest)
CAMSTICK_ROS2_CODEC(CameraInfo)
CAMSTICK_ROS2_CODEC(Image)
CAMSTICK_ROS2_CODEC(CompressedImage)
CAMSTICK_ROS2_CODEC(KeyValue)
CAMSTICK_ROS2_CODEC(DiagnosticStatus)
CAMSTICK_ROS2_CODEC(DiagnosticArray)
#undef CAMSTICK_ROS2_CODEC

/// The message of type T in `cdr` (encapsulation header included). Trailing bytes after
/// the last field are accepted (DDS writers may pad a message to a multiple of 4).
template <typename T>
T decode_cdr(std::span<const std::uint8_t> cdr, std::string_view where) {
  CdrReader reader(cdr, where);
  T value;
  decode(reader, value);
  return value;
}

/// `value` as a CDR_LE message, encapsulation header included.
template <typename T>
std::vector<std::uint8_t> encode_cdr(const T& value) {
  CdrWriter writer;
  encode(writer, value);
  return writer.take();
}

}  // namespace camstick::ros2
