#pragma once
/// A Cyclone DDS type (ddsi_sertype) whose samples are CDR bytes as ROS 2 writes them: the
/// 4-byte encapsulation header, then the message. Cyclone sends and receives them as they
/// are; camstick's codec (drivers/ros2/message_codec.h) encodes and decodes them, from the
/// one list of each message's fields (message_fields.h), so there is no second copy of a
/// layout (rmw_cyclonedds_cpp serialises through a sertype of its own the same way).
/// Keyless, as every ROS 2 message type; no type information is announced (matching is by
/// type name, as with rmw_cyclonedds_cpp on Humble).
/// A sample, for dds_write and dds_take, is a std::vector<std::uint8_t> of those bytes.
#include <dds/dds.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace camstick::ros2::dds {

/// A new sertype named `dds_type_name` ("geometry_msgs::msg::dds_::Pose_"), to hand to
/// dds_create_topic_sertype (which takes it over).
struct ddsi_sertype* make_cdr_sertype(const std::string& dds_type_name);

/// A serdata of `cdr` (header included) for dds_writecdr (which takes over the reference).
struct ddsi_serdata* make_cdr_serdata(const struct ddsi_sertype* type, std::span<const std::uint8_t> cdr);
/// The bytes of a serdata of this sertype (header included).
std::vector<std::uint8_t> serdata_bytes(const struct ddsi_serdata* serdata);

}  // namespace camstick::ros2::dds
