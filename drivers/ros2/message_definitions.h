#pragma once
/// The ROS 2 message definitions (ros2msg) of the types camstick writes, as rosbag2
/// embeds them in an MCAP Schema record (encoding "ros2msg") and in the sqlite3
/// message_definitions table: the type's .msg text first, then each type it uses, depth
/// first, every dependency once, a type's dependencies in sorted order, each preceded by
/// a line of 80 '=' and a line "MSG: pkg/Type" (rosbag2_cpp's LocalMessageDefinitionSource
/// and the MCAP registry's ros2msg encoding describe this layout).
/// The .msg texts are the fields, constants and defaults of the upstream files
/// (common_interfaces, rcl_interfaces, geometry2); their comments are left out, as they
/// carry no meaning for a parser.
#include <string>
#include <string_view>
#include <vector>

namespace camstick::ros2 {

/// The full definition of `type_name` ("geometry_msgs/msg/PoseStamped"); InputError for
/// a type camstick has no definition of.
std::string full_message_definition(std::string_view type_name);
/// The .msg text of one type ("geometry_msgs/msg/Pose" or "geometry_msgs/Pose"), without
/// its dependencies; InputError when unknown.
std::string_view message_text(std::string_view type_name);
/// The types, "pkg/Type", that a .msg text of package `package` uses, sorted.
std::vector<std::string> message_dependencies(std::string_view text, std::string_view package);
/// Every type with a definition ("pkg/msg/Type").
std::vector<std::string> defined_message_types();

}  // namespace camstick::ros2
