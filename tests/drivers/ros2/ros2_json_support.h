#pragma once
// ROS 2 messages as JSON objects with the field names of their .msg definitions, the
// form the independent clients (tests/drivers/ros2/js) print, so that values compare
// exactly (doubles survive JSON in both directions: shortest round-trip text).
#include <nlohmann/json.hpp>

#include "drivers/ros2/decoded_message.h"

namespace camstick::ros2::testing {

using nlohmann::json;

inline json to_json(const msg::Time& v) { return {{"sec", v.sec}, {"nanosec", v.nanosec}}; }
inline json to_json(const msg::Header& v) { return {{"stamp", to_json(v.stamp)}, {"frame_id", v.frame_id}}; }
inline json to_json(const msg::Vector3& v) { return {{"x", v.x}, {"y", v.y}, {"z", v.z}}; }
inline json to_json(const msg::Point& v) { return {{"x", v.x}, {"y", v.y}, {"z", v.z}}; }
inline json to_json(const msg::Quaternion& v) { return {{"x", v.x}, {"y", v.y}, {"z", v.z}, {"w", v.w}}; }
inline json to_json(const msg::Pose& v) {
  return {{"position", to_json(v.position)}, {"orientation", to_json(v.orientation)}};
}
inline json to_json(const msg::PoseStamped& v) { return {{"header", to_json(v.header)}, {"pose", to_json(v.pose)}}; }
inline json to_json(const msg::PoseWithCovariance& v) {
  return {{"pose", to_json(v.pose)}, {"covariance", v.covariance}};
}
inline json to_json(const msg::PoseWithCovarianceStamped& v) {
  return {{"header", to_json(v.header)}, {"pose", to_json(v.pose)}};
}
inline json to_json(const msg::Transform& v) {
  return {{"translation", to_json(v.translation)}, {"rotation", to_json(v.rotation)}};
}
inline json to_json(const msg::TransformStamped& v) {
  return {{"header", to_json(v.header)}, {"child_frame_id", v.child_frame_id}, {"transform", to_json(v.transform)}};
}
inline json to_json(const msg::TFMessage& v) {
  json transforms = json::array();
  for (const auto& t : v.transforms) transforms.push_back(to_json(t));
  return {{"transforms", transforms}};
}
inline json to_json(const msg::Imu& v) {
  return {{"header", to_json(v.header)},
          {"orientation", to_json(v.orientation)},
          {"orientation_covariance", v.orientation_covariance},
          {"angular_velocity", to_json(v.angular_velocity)},
          {"angular_velocity_covariance", v.angular_velocity_covariance},
          {"linear_acceleration", to_json(v.linear_acceleration)},
          {"linear_acceleration_covariance", v.linear_acceleration_covariance}};
}
inline json to_json(const msg::RegionOfInterest& v) {
  return {{"x_offset", v.x_offset},
          {"y_offset", v.y_offset},
          {"height", v.height},
          {"width", v.width},
          {"do_rectify", v.do_rectify}};
}
inline json to_json(const msg::CameraInfo& v) {
  return {{"header", to_json(v.header)},
          {"height", v.height},
          {"width", v.width},
          {"distortion_model", v.distortion_model},
          {"d", v.d},
          {"k", v.k},
          {"r", v.r},
          {"p", v.p},
          {"binning_x", v.binning_x},
          {"binning_y", v.binning_y},
          {"roi", to_json(v.roi)}};
}
inline json to_json(const msg::Image& v) {
  return {{"header", to_json(v.header)},    {"height", v.height}, {"width", v.width}, {"encoding", v.encoding},
          {"is_bigendian", v.is_bigendian}, {"step", v.step},     {"data", v.data}};
}
inline json to_json(const msg::CompressedImage& v) {
  return {{"header", to_json(v.header)}, {"format", v.format}, {"data", v.data}};
}
inline json to_json(const msg::KeyValue& v) { return {{"key", v.key}, {"value", v.value}}; }
inline json to_json(const msg::DiagnosticStatus& v) {
  json values = json::array();
  for (const auto& kv : v.values) values.push_back(to_json(kv));
  return {
      {"level", v.level}, {"name", v.name}, {"message", v.message}, {"hardware_id", v.hardware_id}, {"values", values}};
}
inline json to_json(const msg::DiagnosticArray& v) {
  json status = json::array();
  for (const auto& s : v.status) status.push_back(to_json(s));
  return {{"header", to_json(v.header)}, {"status", status}};
}
inline json to_json(const DecodedMessage& m) {
  return std::visit([](const auto& v) { return to_json(v); }, m);
}

}  // namespace camstick::ros2::testing
