#pragma once
/// ROS 2's names on DDS, as rmw_cyclonedds_cpp and rmw_fastrtps_cpp spell them, and the
/// domain: one place for the node (Cyclone DDS) and the Fast DDS side of the HIL and tests.
#include <string>
#include <string_view>

namespace camstick::ros2 {

/// ROS_DOMAIN_ID of the environment (0 when unset or empty); InputError for anything
/// but an integer in 0..232 (the domains whose ports fit RTPS's port mapping).
int domain_id_from_environment();
/// "rt/" + the ROS name without its leading '/' ("/tf" and "tf" -> "rt/tf": a relative
/// name resolves in the root namespace); InputError for an empty name or one with "//", a
/// trailing '/', a leading digit, or a character ROS names do not allow.
std::string dds_topic_name(std::string_view ros_topic);
/// "pkg/msg/Type" -> "pkg::msg::dds_::Type_"; InputError for another form.
std::string dds_type_name(std::string_view ros_type);

}  // namespace camstick::ros2
