#pragma once
/// A message decoded by its ROS 2 type name, for the readers that meet types at run time
/// (a bag's channels). The types are those of messages.h.
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "drivers/ros2/messages.h"

namespace camstick::ros2 {

using DecodedMessage =
    std::variant<msg::Time, msg::Header, msg::String, msg::Vector3, msg::Point, msg::Quaternion, msg::Pose,
                 msg::PoseStamped, msg::PoseWithCovariance, msg::PoseWithCovarianceStamped, msg::Transform,
                 msg::TransformStamped, msg::TFMessage, msg::Imu, msg::RegionOfInterest, msg::CameraInfo, msg::Image,
                 msg::CompressedImage, msg::KeyValue, msg::DiagnosticStatus, msg::DiagnosticArray>;

/// Whether decode_message() knows `type_name` ("tf2_msgs/msg/TFMessage").
bool is_decodable_type(std::string_view type_name);
/// Every type name decode_message() knows, in the order of DecodedMessage.
std::vector<std::string_view> decodable_types();

/// The message of `type_name` in `cdr`; InputError naming `where` for an unknown type
/// (listing the known ones) or a malformed message.
DecodedMessage decode_message(std::string_view type_name, std::span<const std::uint8_t> cdr, std::string_view where);
/// The CDR_LE bytes of a decoded message.
std::vector<std::uint8_t> encode_message(const DecodedMessage& message);
/// The ROS 2 type name of the alternative held.
std::string_view type_name_of(const DecodedMessage& message);

}  // namespace camstick::ros2
