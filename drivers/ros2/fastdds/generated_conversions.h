#pragma once
// camstick's message values (drivers/ros2/messages.h) <-> the C++ types fastddsgen generates
// from camstick's message IDL, field by field. Private to camstick_ros2_fastdds (the
// generated headers live in the build tree).
#include <ros2_messages.h>

#include "drivers/ros2/messages.h"

namespace camstick::ros2::fastdds {

namespace gen {
namespace bi = builtin_interfaces::msg::dds_;
namespace sm = std_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace tm = tf2_msgs::msg::dds_;
namespace sn = sensor_msgs::msg::dds_;
namespace dm = diagnostic_msgs::msg::dds_;
}  // namespace gen

inline gen::bi::Time_ to_dds(const msg::Time& m) {
  gen::bi::Time_ g;
  g.sec(m.sec);
  g.nanosec(m.nanosec);
  return g;
}
inline msg::Time from_dds(const gen::bi::Time_& g) { return {g.sec(), g.nanosec()}; }

inline gen::sm::Header_ to_dds(const msg::Header& m) {
  gen::sm::Header_ g;
  g.stamp(to_dds(m.stamp));
  g.frame_id(m.frame_id);
  return g;
}
inline msg::Header from_dds(const gen::sm::Header_& g) { return {from_dds(g.stamp()), g.frame_id()}; }

template <typename G, typename M>
G xyz_to_dds(const M& m) {
  G g;
  g.x(m.x);
  g.y(m.y);
  g.z(m.z);
  return g;
}
inline gen::gm::Vector3_ to_dds(const msg::Vector3& m) { return xyz_to_dds<gen::gm::Vector3_>(m); }
inline gen::gm::Point_ to_dds(const msg::Point& m) { return xyz_to_dds<gen::gm::Point_>(m); }
inline msg::Vector3 from_dds(const gen::gm::Vector3_& g) { return {g.x(), g.y(), g.z()}; }
inline msg::Point from_dds(const gen::gm::Point_& g) { return {g.x(), g.y(), g.z()}; }

inline gen::gm::Quaternion_ to_dds(const msg::Quaternion& m) {
  gen::gm::Quaternion_ g;
  g.x(m.x);
  g.y(m.y);
  g.z(m.z);
  g.w(m.w);
  return g;
}
inline msg::Quaternion from_dds(const gen::gm::Quaternion_& g) { return {g.x(), g.y(), g.z(), g.w()}; }

inline gen::gm::Pose_ to_dds(const msg::Pose& m) {
  gen::gm::Pose_ g;
  g.position(to_dds(m.position));
  g.orientation(to_dds(m.orientation));
  return g;
}
inline msg::Pose from_dds(const gen::gm::Pose_& g) { return {from_dds(g.position()), from_dds(g.orientation())}; }

inline gen::gm::Transform_ to_dds(const msg::Transform& m) {
  gen::gm::Transform_ g;
  g.translation(to_dds(m.translation));
  g.rotation(to_dds(m.rotation));
  return g;
}
inline msg::Transform from_dds(const gen::gm::Transform_& g) {
  return {from_dds(g.translation()), from_dds(g.rotation())};
}

inline gen::gm::TransformStamped_ to_dds(const msg::TransformStamped& m) {
  gen::gm::TransformStamped_ g;
  g.header(to_dds(m.header));
  g.child_frame_id(m.child_frame_id);
  g.transform(to_dds(m.transform));
  return g;
}
inline msg::TransformStamped from_dds(const gen::gm::TransformStamped_& g) {
  return {from_dds(g.header()), g.child_frame_id(), from_dds(g.transform())};
}

inline gen::tm::TFMessage_ to_dds(const msg::TFMessage& m) {
  gen::tm::TFMessage_ g;
  for (const msg::TransformStamped& t : m.transforms) g.transforms().push_back(to_dds(t));
  return g;
}
inline msg::TFMessage from_dds(const gen::tm::TFMessage_& g) {
  msg::TFMessage m;
  for (const auto& t : g.transforms()) m.transforms.push_back(from_dds(t));
  return m;
}

inline gen::gm::PoseStamped_ to_dds(const msg::PoseStamped& m) {
  gen::gm::PoseStamped_ g;
  g.header(to_dds(m.header));
  g.pose(to_dds(m.pose));
  return g;
}
inline msg::PoseStamped from_dds(const gen::gm::PoseStamped_& g) { return {from_dds(g.header()), from_dds(g.pose())}; }

inline gen::gm::PoseWithCovarianceStamped_ to_dds(const msg::PoseWithCovarianceStamped& m) {
  gen::gm::PoseWithCovariance_ p;
  p.pose(to_dds(m.pose.pose));
  p.covariance(m.pose.covariance);
  gen::gm::PoseWithCovarianceStamped_ g;
  g.header(to_dds(m.header));
  g.pose(p);
  return g;
}
inline msg::PoseWithCovarianceStamped from_dds(const gen::gm::PoseWithCovarianceStamped_& g) {
  return {from_dds(g.header()), {from_dds(g.pose().pose()), g.pose().covariance()}};
}

inline gen::sn::Imu_ to_dds(const msg::Imu& m) {
  gen::sn::Imu_ g;
  g.header(to_dds(m.header));
  g.orientation(to_dds(m.orientation));
  g.orientation_covariance(m.orientation_covariance);
  g.angular_velocity(to_dds(m.angular_velocity));
  g.angular_velocity_covariance(m.angular_velocity_covariance);
  g.linear_acceleration(to_dds(m.linear_acceleration));
  g.linear_acceleration_covariance(m.linear_acceleration_covariance);
  return g;
}
inline msg::Imu from_dds(const gen::sn::Imu_& g) {
  return {from_dds(g.header()),
          from_dds(g.orientation()),
          g.orientation_covariance(),
          from_dds(g.angular_velocity()),
          g.angular_velocity_covariance(),
          from_dds(g.linear_acceleration()),
          g.linear_acceleration_covariance()};
}

inline gen::sn::CameraInfo_ to_dds(const msg::CameraInfo& m) {
  gen::sn::CameraInfo_ g;
  g.header(to_dds(m.header));
  g.height(m.height);
  g.width(m.width);
  g.distortion_model(m.distortion_model);
  g.d(m.d);
  g.k(m.k);
  g.r(m.r);
  g.p(m.p);
  g.binning_x(m.binning_x);
  g.binning_y(m.binning_y);
  gen::sn::RegionOfInterest_ roi;
  roi.x_offset(m.roi.x_offset);
  roi.y_offset(m.roi.y_offset);
  roi.height(m.roi.height);
  roi.width(m.roi.width);
  roi.do_rectify(m.roi.do_rectify);
  g.roi(roi);
  return g;
}
inline msg::CameraInfo from_dds(const gen::sn::CameraInfo_& g) {
  msg::CameraInfo m;
  m.header = from_dds(g.header());
  m.height = g.height();
  m.width = g.width();
  m.distortion_model = g.distortion_model();
  m.d = g.d();
  m.k = g.k();
  m.r = g.r();
  m.p = g.p();
  m.binning_x = g.binning_x();
  m.binning_y = g.binning_y();
  m.roi = {g.roi().x_offset(), g.roi().y_offset(), g.roi().height(), g.roi().width(), g.roi().do_rectify()};
  return m;
}

inline gen::dm::DiagnosticArray_ to_dds(const msg::DiagnosticArray& m) {
  gen::dm::DiagnosticArray_ g;
  g.header(to_dds(m.header));
  for (const msg::DiagnosticStatus& s : m.status) {
    gen::dm::DiagnosticStatus_ gs;
    gs.level(s.level);
    gs.name(s.name);
    gs.message(s.message);
    gs.hardware_id(s.hardware_id);
    for (const msg::KeyValue& kv : s.values) {
      gen::dm::KeyValue_ gkv;
      gkv.key(kv.key);
      gkv.value(kv.value);
      gs.values().push_back(gkv);
    }
    g.status().push_back(gs);
  }
  return g;
}
inline msg::DiagnosticArray from_dds(const gen::dm::DiagnosticArray_& g) {
  msg::DiagnosticArray m;
  m.header = from_dds(g.header());
  for (const auto& gs : g.status()) {
    msg::DiagnosticStatus s;
    s.level = gs.level();
    s.name = gs.name();
    s.message = gs.message();
    s.hardware_id = gs.hardware_id();
    for (const auto& gkv : gs.values()) s.values.push_back({gkv.key(), gkv.value()});
    m.status.push_back(s);
  }
  return m;
}

}  // namespace camstick::ros2::fastdds
