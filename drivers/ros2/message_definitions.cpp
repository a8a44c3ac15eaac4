#include "drivers/ros2/message_definitions.h"

#include <array>
#include <functional>
#include <set>
#include <sstream>

#include "core/errors.h"

namespace camstick::ros2 {

namespace {

struct Definition {
  std::string_view name;  ///< "pkg/Type"
  std::string_view text;
};

// The .msg files' field, constant and default lines (the upstream files' comments omitted).
constexpr std::array kDefinitions{
    Definition{"builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"},
    Definition{"std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
    Definition{"std_msgs/String", "string data\n"},
    Definition{"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
    Definition{"geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
    Definition{"geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
    Definition{"geometry_msgs/Pose", "Point position\nQuaternion orientation\n"},
    Definition{"geometry_msgs/PoseStamped", "std_msgs/Header header\nPose pose\n"},
    Definition{"geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n"},
    Definition{"geometry_msgs/PoseWithCovarianceStamped", "std_msgs/Header header\nPoseWithCovariance pose\n"},
    Definition{"geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"},
    Definition{"geometry_msgs/TransformStamped",
               "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"},
    Definition{"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
    Definition{"sensor_msgs/Imu",
               "std_msgs/Header header\n"
               "geometry_msgs/Quaternion orientation\n"
               "float64[9] orientation_covariance\n"
               "geometry_msgs/Vector3 angular_velocity\n"
               "float64[9] angular_velocity_covariance\n"
               "geometry_msgs/Vector3 linear_acceleration\n"
               "float64[9] linear_acceleration_covariance\n"},
    Definition{"sensor_msgs/RegionOfInterest",
               "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n"},
    Definition{"sensor_msgs/CameraInfo",
               "std_msgs/Header header\n"
               "uint32 height\n"
               "uint32 width\n"
               "string distortion_model\n"
               "float64[] d\n"
               "float64[9] k\n"
               "float64[9] r\n"
               "float64[12] p\n"
               "uint32 binning_x\n"
               "uint32 binning_y\n"
               "RegionOfInterest roi\n"},
    Definition{"sensor_msgs/Image",
               "std_msgs/Header header\n"
               "uint32 height\n"
               "uint32 width\n"
               "string encoding\n"
               "uint8 is_bigendian\n"
               "uint32 step\n"
               "uint8[] data\n"},
    Definition{"sensor_msgs/CompressedImage", "std_msgs/Header header\nstring format\nuint8[] data\n"},
    Definition{"diagnostic_msgs/KeyValue", "string key\nstring value\n"},
    Definition{"diagnostic_msgs/DiagnosticStatus",
               "byte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\n"
               "byte level\nstring name\nstring message\nstring hardware_id\nKeyValue[] values\n"},
    Definition{"diagnostic_msgs/DiagnosticArray", "std_msgs/Header header\nDiagnosticStatus[] status\n"},
};

const std::set<std::string_view> kPrimitives{"bool",   "byte",  "char",   "float32", "float64",
                                             "int8",   "uint8", "int16",  "uint16",  "int32",
                                             "uint32", "int64", "uint64", "string",  "wstring"};

/// "pkg/msg/Type" -> "pkg/Type"; "pkg/Type" unchanged.
std::string short_name(std::string_view type_name) {
  const std::size_t first = type_name.find('/');
  const std::size_t last = type_name.rfind('/');
  if (first != last && type_name.substr(first, last - first + 1) == "/msg/") {
    return std::string(type_name.substr(0, first)) + std::string(type_name.substr(last));
  }
  return std::string(type_name);
}

const Definition* find(std::string_view type_name) {
  const std::string name = short_name(type_name);
  for (const Definition& d : kDefinitions) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

}  // namespace

std::string_view message_text(std::string_view type_name) {
  const Definition* d = find(type_name);
  if (d == nullptr) {
    throw InputError("no message definition of '" + std::string(type_name) + "' in camstick (it has " + [] {
      std::string all;
      for (const std::string& t : defined_message_types()) all += (all.empty() ? "" : ", ") + t;
      return all;
    }() + ")");
  }
  return d->text;
}

std::vector<std::string> message_dependencies(std::string_view text, std::string_view package) {
  std::set<std::string> dependencies;
  std::istringstream lines{std::string(text)};
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t comment = line.find('#');
    if (comment != std::string::npos) line.erase(comment);
    const std::size_t begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos) continue;
    const std::size_t end = line.find_first_of(" \t[", begin);
    const std::string type = line.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    // A bounded string ("string<=10") is a primitive too.
    const std::string base = type.substr(0, type.find("<="));
    if (kPrimitives.count(base) != 0) continue;
    dependencies.insert(type.find('/') == std::string::npos ? std::string(package) + "/" + type : type);
  }
  return {dependencies.begin(), dependencies.end()};
}

std::string full_message_definition(std::string_view type_name) {
  std::set<std::string> seen;
  const std::function<std::string(const std::string&)> append = [&](const std::string& name) {
    std::string result(message_text(name));
    const std::string package = name.substr(0, name.find('/'));
    for (const std::string& dependency : message_dependencies(result, package)) {
      if (!seen.insert(dependency).second) continue;
      result += "\n" + std::string(80, '=') + "\nMSG: " + dependency + "\n";
      result += append(dependency);
    }
    return result;
  };
  return append(short_name(type_name));
}

std::vector<std::string> defined_message_types() {
  std::vector<std::string> names;
  for (const Definition& d : kDefinitions) {
    const std::size_t slash = d.name.find('/');
    names.push_back(std::string(d.name.substr(0, slash)) + "/msg" + std::string(d.name.substr(slash)));
  }
  return names;
}

}  // namespace camstick::ros2
