#pragma once
/// The fields of each message of messages.h, listed once in the order of its .msg
/// definition: fields(visitor, message) calls visitor(name, member) for each. The CDR
/// decoder and encoder (message_codec.cpp) are visitors over these lists, so reading and
/// writing a type cannot disagree on its layout. A visitor handles the member kinds used
/// here: integers, bool, double, std::string, std::array<double, N>, std::vector<double>,
/// std::vector<std::uint8_t>, nested messages and std::vector of messages.
#include <concepts>
#include <type_traits>

#include "drivers/ros2/messages.h"

namespace camstick::ros2 {

/// M is T, const or not (so one field list serves reading into and writing from).
template <typename M, typename T>
concept message_of = std::same_as<std::remove_const_t<M>, T>;

template <typename F, message_of<msg::Time> M>
void fields(F& f, M& m) {
  f("sec", m.sec);
  f("nanosec", m.nanosec);
}
template <typename F, message_of<msg::Header> M>
void fields(F& f, M& m) {
  f("stamp", m.stamp);
  f("frame_id", m.frame_id);
}
template <typename F, message_of<msg::String> M>
void fields(F& f, M& m) {
  f("data", m.data);
}
template <typename F, typename M>
requires message_of<M, msg::Vector3> || message_of<M, msg::Point>
void fields(F& f, M& m) {
  f("x", m.x);
  f("y", m.y);
  f("z", m.z);
}
template <typename F, message_of<msg::Quaternion> M>
void fields(F& f, M& m) {
  f("x", m.x);
  f("y", m.y);
  f("z", m.z);
  f("w", m.w);
}
template <typename F, message_of<msg::Pose> M>
void fields(F& f, M& m) {
  f("position", m.position);
  f("orientation", m.orientation);
}
template <typename F, message_of<msg::PoseStamped> M>
void fields(F& f, M& m) {
  f("header", m.header);
  f("pose", m.pose);
}
template <typename F, message_of<msg::PoseWithCovariance> M>
void fields(F& f, M& m) {
  f("pose", m.pose);
  f("covariance", m.covariance);
}
template <typename F, message_of<msg::PoseWithCovarianceStamped> M>
void fields(F& f, M& m) {
  f("header", m.header);
  f("pose", m.pose);
}
template <typename F, message_of<msg::Transform> M>
void fields(F& f, M& m) {
  f("translation", m.translation);
  f("rotation", m.rotation);
}
template <typename F, message_of<msg::TransformStamped> M>
void fields(F& f, M& m) {
  f("header", m.header);
  f("child_frame_id", m.child_frame_id);
  f("transform", m.transform);
}
template <typename F, message_of<msg::TFMessage> M>
void fields(F& f, M& m) {
  f("transforms", m.transforms);
}
template <typename F, message_of<msg::Imu> M>
void fields(F& f, M& m) {
  f("header", m.header);
  f("orientation", m.orientation);
  f("orientation_covariance", m.orientation_covariance);
  f("angular_velocity", m.angular_velocity);
  f("angular_velocity_covariance", m.angular_velocity_covariance);
  f("linear_acceleration", m.linear_acceleration);
  f("linear_acceleration_covariance", m.linear_acceleration_covariance);
}
template <typename F, message_of<msg::RegionOfInterest> M>
void fields(F& f, M& m) {
  f("x_offset", m.x_offset);
  f("y_offset", m.y_offset);
  f("height", m.height);
  f("width", m.width);
  f("do_rectify", m.do_rectify);
}
template <typename F, message_of<msg::CameraInfo> M>
void fields(F& f, M& m) {
  f("header", m.header);
  f("height", m.height);
  f("width", m.width);
  f("distortion_model", m.distortion_model);
  f("d", m.d);
  f("k", m.k);
  f("r", m.r);
  f("p", m.p);
  f("binning_x", m.binning_x);
  f("binning_y", m.binning_y);
  f("roi", m.roi);
}
template <typename F, message_of<msg::Image> M>
void fields(F& f, M& m) {
  f("header", m.header);
  f("height", m.height);
  f("width", m.width);
  f("encoding", m.encoding);
  f("is_bigendian", m.is_bigendian);
  f("step", m.step);
  f("data", m.data);
}
template <typename F, message_of<msg::CompressedImage> M>
void fields(F& f, M& m) {
  f("header", m.header);
  f("format", m.format);
  f("data", m.data);
}
template <typename F, message_of<msg::KeyValue> M>
void fields(F& f, M& m) {
  f("key", m.key);
  f("value", m.value);
}
template <typename F, message_of<msg::DiagnosticStatus> M>
void fields(F& f, M& m) {
  f("level", m.level);
  f("name", m.name);
  f("message", m.message);
  f("hardware_id", m.hardware_id);
  f("values", m.values);
}
template <typename F, message_of<msg::DiagnosticArray> M>
void fields(F& f, M& m) {
  f("header", m.header);
  f("status", m.status);
}

/// Whether T is a message of messages.h (has a field list).
template <typename T>
concept ros2_message = requires {
  T::kTypeName;
};

}  // namespace camstick::ros2
