#include "drivers/ros2/ros2_names.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdlib>

#include "core/errors.h"

namespace camstick::ros2 {

int domain_id_from_environment() {
  const char* value = std::getenv("ROS_DOMAIN_ID");
  if (value == nullptr || *value == '\0') return 0;
  const std::string text(value);
  char* end = nullptr;
  const long id = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || id < 0 || id > 232) {
    throw InputError(fmt::format("ROS_DOMAIN_ID='{}': expected an integer in 0..232", text));
  }
  return static_cast<int>(id);
}

std::string dds_topic_name(std::string_view ros_topic) {
  const std::string name(ros_topic);
  const std::string relative = !name.empty() && name[0] == '/' ? name.substr(1) : name;
  const bool bad_char = [&] {
    for (const char c : relative) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '/') return true;
    }
    return false;
  }();
  if (relative.empty() || relative.find("//") != std::string::npos || relative.back() == '/' || bad_char ||
      std::isdigit(static_cast<unsigned char>(relative[0]))) {
    throw InputError(
        fmt::format("'{}' is not a ROS 2 topic name (expected e.g. /tf or camstick/camera_pose: "
                    "letters, digits, '_', '/' separators)",
                    name));
  }
  return "rt/" + relative;
}

std::string dds_type_name(std::string_view ros_type) {
  const std::size_t first = ros_type.find('/'), last = ros_type.rfind('/');
  if (first == std::string_view::npos || first == last) {
    throw InputError(fmt::format("'{}' is not a ROS 2 type name (expected pkg/msg/Type)", ros_type));
  }
  return fmt::format("{}::{}::dds_::{}_", ros_type.substr(0, first), ros_type.substr(first + 1, last - first - 1),
                     ros_type.substr(last + 1));
}

}  // namespace camstick::ros2
