#pragma once
/// The ROS 2 messages camstick reads and writes, as plain C++ values with the fields of
/// their .msg definitions (no ROS headers: Debian 12 has no rclcpp). Units are ROS's
/// (REP 103): metres, radians, seconds, m/s^2, rad/s; quaternions are (x, y, z, w).
/// Each struct names its ROS 2 type (kTypeName) as rosbag2 and MCAP channels spell it.
/// Decoding and encoding: message_codec.h; checks and conversion to core types:
/// message_checks.h.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace camstick::ros2::msg {

struct Time {  ///< builtin_interfaces/Time: sec (s) + nanosec (ns, < 1e9 when valid)
  static constexpr std::string_view kTypeName = "builtin_interfaces/msg/Time";
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  bool operator==(const Time&) const = default;
};

struct Header {
  static constexpr std::string_view kTypeName = "std_msgs/msg/Header";
  Time stamp;
  std::string frame_id;
  bool operator==(const Header&) const = default;
};

struct String {  ///< std_msgs/String: one UTF-8 text (camstick carries its dataset.yaml in one)
  static constexpr std::string_view kTypeName = "std_msgs/msg/String";
  std::string data;
  bool operator==(const String&) const = default;
};

struct Vector3 {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Vector3";
  double x = 0, y = 0, z = 0;
  bool operator==(const Vector3&) const = default;
};

struct Point {  ///< m
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Point";
  double x = 0, y = 0, z = 0;
  bool operator==(const Point&) const = default;
};

struct Quaternion {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Quaternion";
  double x = 0, y = 0, z = 0, w = 1;
  bool operator==(const Quaternion&) const = default;
};

struct Pose {  ///< the pose of a child frame in the header's frame
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Pose";
  Point position;
  Quaternion orientation;
  bool operator==(const Pose&) const = default;
};

struct PoseStamped {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/PoseStamped";
  Header header;
  Pose pose;
  bool operator==(const PoseStamped&) const = default;
};

struct PoseWithCovariance {  ///< covariance: row-major 6x6 of [x y z rx ry rz] (m^2, rad^2)
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/PoseWithCovariance";
  Pose pose;
  std::array<double, 36> covariance{};
  bool operator==(const PoseWithCovariance&) const = default;
};

struct PoseWithCovarianceStamped {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/PoseWithCovarianceStamped";
  Header header;
  PoseWithCovariance pose;
  bool operator==(const PoseWithCovarianceStamped&) const = default;
};

struct Transform {  ///< T_parent_child: translation (m), rotation
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Transform";
  Vector3 translation;
  Quaternion rotation;
  bool operator==(const Transform&) const = default;
};

struct TransformStamped {  ///< header.frame_id is the parent, child_frame_id the child
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/TransformStamped";
  Header header;
  std::string child_frame_id;
  Transform transform;
  bool operator==(const TransformStamped&) const = default;
};

struct TFMessage {  ///< /tf and /tf_static
  static constexpr std::string_view kTypeName = "tf2_msgs/msg/TFMessage";
  std::vector<TransformStamped> transforms;
  bool operator==(const TFMessage&) const = default;
};

struct Imu {  ///< covariances row-major 3x3; element 0 = -1 means "not provided" (REP 145)
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/Imu";
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 angular_velocity;  ///< rad/s
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;  ///< m/s^2, specific force (+9.81 up at rest)
  std::array<double, 9> linear_acceleration_covariance{};
  bool operator==(const Imu&) const = default;
};

struct RegionOfInterest {  ///< px
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/RegionOfInterest";
  std::uint32_t x_offset = 0, y_offset = 0, height = 0, width = 0;
  bool do_rectify = false;
  bool operator==(const RegionOfInterest&) const = default;
};

struct CameraInfo {  ///< k, r, p row-major (3x3, 3x3, 3x4); px
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/CameraInfo";
  Header header;
  std::uint32_t height = 0, width = 0;
  std::string distortion_model;
  std::vector<double> d;
  std::array<double, 9> k{};
  std::array<double, 9> r{};
  std::array<double, 12> p{};
  std::uint32_t binning_x = 0, binning_y = 0;
  RegionOfInterest roi;
  bool operator==(const CameraInfo&) const = default;
};

struct Image {
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/Image";
  Header header;
  std::uint32_t height = 0, width = 0;
  std::string encoding;  ///< "mono8", "bgr8", ... (sensor_msgs/image_encodings)
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;  ///< bytes per row
  std::vector<std::uint8_t> data;
  bool operator==(const Image&) const = default;
};

struct CompressedImage {
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/CompressedImage";
  Header header;
  std::string format;  ///< "jpeg", "png", ...
  std::vector<std::uint8_t> data;
  bool operator==(const CompressedImage&) const = default;
};

struct KeyValue {
  static constexpr std::string_view kTypeName = "diagnostic_msgs/msg/KeyValue";
  std::string key;
  std::string value;
  bool operator==(const KeyValue&) const = default;
};

struct DiagnosticStatus {
  static constexpr std::string_view kTypeName = "diagnostic_msgs/msg/DiagnosticStatus";
  static constexpr std::uint8_t kOk = 0, kWarn = 1, kError = 2, kStale = 3;
  std::uint8_t level = kOk;
  std::string name;
  std::string message;
  std::string hardware_id;
  std::vector<KeyValue> values;
  bool operator==(const DiagnosticStatus&) const = default;
};

struct DiagnosticArray {
  static constexpr std::string_view kTypeName = "diagnostic_msgs/msg/DiagnosticArray";
  Header header;
  std::vector<DiagnosticStatus> status;
  bool operator==(const DiagnosticArray&) const = default;
};

}  // namespace camstick::ros2::msg
