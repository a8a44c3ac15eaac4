#include "drivers/ros2/message_checks.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "drivers/ros1/covariance_convention.h"

namespace camstick::ros2 {

namespace {

Refusal refuse(std::string reason, std::string detail) { return Refusal{std::move(reason), std::move(detail)}; }

template <typename T>
Checked<T> refused(Refusal r) {
  Checked<T> c;
  c.refusal = std::move(r);
  return c;
}

template <typename T>
Checked<T> accepted(T value) {
  Checked<T> c;
  c.value = std::move(value);
  return c;
}

std::string number(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;  // shortest exact form
  return std::string(text, end);
}

std::optional<Refusal> check_position(double x, double y, double z, const char* field) {
  if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) return std::nullopt;
  return refuse("non_finite_position",
                std::string(field) + ": (" + number(x) + ", " + number(y) + ", " + number(z) + ") (expected finite)");
}

Checked<Eigen::Quaterniond> checked_rotation(const msg::Quaternion& q, const char* field) {
  if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w))) {
    return refused<Eigen::Quaterniond>(
        refuse("non_finite_orientation", std::string(field) + ": (" + number(q.x) + ", " + number(q.y) + ", " +
                                             number(q.z) + ", " + number(q.w) + ") (expected finite)"));
  }
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTolerance)) {
    return refused<Eigen::Quaterniond>(refuse("non_unit_quaternion", std::string(field) + ": |q| = " + number(norm) +
                                                                         " (expected 1 within " +
                                                                         number(kUnitQuaternionTolerance) + ")"));
  }
  return accepted(Eigen::Quaterniond(q.w / norm, q.x / norm, q.y / norm, q.z / norm));
}

Checked<Pose> make_pose(double x, double y, double z, const msg::Quaternion& q, const char* position_field,
                        const char* rotation_field) {
  if (auto bad = check_position(x, y, z, position_field)) return refused<Pose>(*bad);
  Checked<Eigen::Quaterniond> rotation = checked_rotation(q, rotation_field);
  if (!rotation) return refused<Pose>(rotation.refusal);
  Pose T = Pose::Identity();
  T.linear() = rotation.value->toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return accepted(T);
}

template <typename Message>
Checked<PoseSample> sample_at(const msg::Header& header, const Checked<Pose>& pose, int device,
                              std::int64_t origin_ns) {
  Checked<std::int64_t> stamp = stamp_ns(header.stamp);
  if (!stamp) return refused<PoseSample>(stamp.refusal);
  if (!pose) return refused<PoseSample>(pose.refusal);
  PoseSample s;
  s.t_s = static_cast<double>(*stamp.value - origin_ns) * 1e-9;
  s.device = device;
  s.T_W_H = *pose.value;
  return accepted(s);
}

}  // namespace

Checked<std::int64_t> stamp_ns(const msg::Time& stamp) {
  if (stamp.nanosec >= 1'000'000'000u) {
    return refused<std::int64_t>(refuse(
        "nanosec_out_of_range", "stamp.nanosec = " + std::to_string(stamp.nanosec) + " (expected < 1000000000)"));
  }
  return accepted(static_cast<std::int64_t>(stamp.sec) * 1'000'000'000 + stamp.nanosec);
}

msg::Time time_from_ns(std::int64_t ns) {
  // Floor division: a time before the epoch has a negative sec and 0 <= nanosec < 1e9.
  std::int64_t sec = ns / 1'000'000'000;
  std::int64_t rest = ns % 1'000'000'000;
  if (rest < 0) {
    rest += 1'000'000'000;
    sec -= 1;
  }
  if (sec < std::numeric_limits<std::int32_t>::min() || sec > std::numeric_limits<std::int32_t>::max()) {
    throw InputError("time " + std::to_string(ns) + " ns is beyond builtin_interfaces/Time (int32 seconds)");
  }
  return msg::Time{static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rest)};
}

Checked<Pose> pose_from_msg(const msg::Pose& pose) {
  return make_pose(pose.position.x, pose.position.y, pose.position.z, pose.orientation, "position", "orientation");
}

Checked<Pose> pose_from_msg(const msg::Transform& transform) {
  return make_pose(transform.translation.x, transform.translation.y, transform.translation.z, transform.rotation,
                   "translation", "rotation");
}

Checked<PoseSample> sample_from_msg(const msg::PoseStamped& m, int device, std::int64_t origin_ns) {
  return sample_at<msg::PoseStamped>(m.header, pose_from_msg(m.pose), device, origin_ns);
}

Checked<PoseSample> sample_from_msg(const msg::TransformStamped& m, int device, std::int64_t origin_ns) {
  return sample_at<msg::TransformStamped>(m.header, pose_from_msg(m.transform), device, origin_ns);
}

Checked<PoseSample> sample_from_msg(const msg::PoseWithCovarianceStamped& m, int device, std::int64_t origin_ns) {
  Checked<PoseSample> sample =
      sample_at<msg::PoseWithCovarianceStamped>(m.header, pose_from_msg(m.pose.pose), device, origin_ns);
  if (!sample) return sample;
  const Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> C(m.pose.covariance.data());
  if (C.isZero(0.0)) return sample;  // ROS's "covariance unknown"
  if (!C.allFinite())
    return refused<PoseSample>(refuse("non_finite_covariance", "pose.covariance: a non-finite element"));
  const double scale = std::max(1.0, C.cwiseAbs().maxCoeff());
  if ((C - C.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    return refused<PoseSample>(refuse("asymmetric_covariance", "pose.covariance: not symmetric (to 1e-9 relative)"));
  }
  for (int i = 0; i < 6; ++i) {
    if (C(i, i) < 0.0) {
      return refused<PoseSample>(refuse("negative_variance", "pose.covariance[" + std::to_string(7 * i) +
                                                                 "] = " + number(C(i, i)) + " (expected >= 0)"));
    }
  }
  sample.value->covariance = drivers::body_covariance_from_ros(sample.value->T_W_H, Matrix6d(C));
  return sample;
}

Checked<ImuSample> imu_from_msg(const msg::Imu& m, int device, std::int64_t origin_ns) {
  Checked<std::int64_t> stamp = stamp_ns(m.header.stamp);
  if (!stamp) return refused<ImuSample>(stamp.refusal);
  const Eigen::Vector3d gyro(m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z);
  const Eigen::Vector3d accel(m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z);
  if (!gyro.allFinite() || !accel.allFinite()) {
    return refused<ImuSample>(refuse("non_finite_imu", "angular_velocity or linear_acceleration not finite"));
  }
  ImuSample s;
  s.t_s = static_cast<double>(*stamp.value - origin_ns) * 1e-9;
  s.device = device;
  s.gyro_rad_s = gyro;
  s.accel_m_s2 = accel;
  return accepted(s);
}

Checked<FisheyeCamera> camera_from_msg(const msg::CameraInfo& m, double max_incidence_deg) {
  if (m.distortion_model != "equidistant") {
    return refused<FisheyeCamera>(refuse(
        "unsupported_distortion_model",
        "distortion_model '" + m.distortion_model + "' (expected equidistant, OpenCV's fisheye model camstick uses)"));
  }
  if (m.d.size() != 4) {
    return refused<FisheyeCamera>(
        refuse("distortion_size", "d has " + std::to_string(m.d.size()) + " coefficients (expected k1 k2 k3 k4)"));
  }
  for (double v : m.k) {
    if (!std::isfinite(v)) return refused<FisheyeCamera>(refuse("non_finite_intrinsics", "k: a non-finite element"));
  }
  for (double v : m.d) {
    if (!std::isfinite(v)) return refused<FisheyeCamera>(refuse("non_finite_intrinsics", "d: a non-finite element"));
  }
  if (m.k[1] != 0.0) {
    return refused<FisheyeCamera>(refuse("camera_skew", "k[1] = " + number(m.k[1]) + " (expected 0: no skew)"));
  }
  const bool whole_image = m.roi.width == 0 || (m.roi.x_offset == 0 && m.roi.y_offset == 0 && m.roi.width == m.width &&
                                                m.roi.height == m.height);
  if (m.binning_x > 1 || m.binning_y > 1 || !whole_image) {
    return refused<FisheyeCamera>(refuse("binning_or_roi", "binning " + std::to_string(m.binning_x) + " x " +
                                                               std::to_string(m.binning_y) +
                                                               " or a region of interest (expected the full image)"));
  }
  FisheyeCamera c;
  c.width_px = static_cast<int>(std::min<std::uint32_t>(m.width, 1u << 30));
  c.height_px = static_cast<int>(std::min<std::uint32_t>(m.height, 1u << 30));
  c.fx_px = m.k[0];
  c.cx_px = m.k[2];
  c.fy_px = m.k[4];
  c.cy_px = m.k[5];
  for (int i = 0; i < 4; ++i) c.distortion[i] = m.d[i];
  c.max_incidence_rad = max_incidence_deg * M_PI / 180.0;
  try {
    c.validate("CameraInfo");
  } catch (const InputError& e) {
    return refused<FisheyeCamera>(refuse("invalid_intrinsics", e.what()));
  }
  return accepted(c);
}

msg::Pose pose_to_msg(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  msg::Pose m;
  m.position = {T.translation().x(), T.translation().y(), T.translation().z()};
  m.orientation = {q.x(), q.y(), q.z(), q.w()};
  return m;
}

msg::Transform transform_to_msg(const Pose& T) {
  const msg::Pose p = pose_to_msg(T);
  return msg::Transform{{p.position.x, p.position.y, p.position.z}, p.orientation};
}

std::int64_t ns_at(double t_s, std::int64_t origin_ns) {
  return origin_ns + static_cast<std::int64_t>(std::llround(t_s * 1e9));
}

msg::PoseStamped pose_stamped_msg(const Pose& T_parent_child, double t_s, std::int64_t origin_ns,
                                  const std::string& parent_frame) {
  msg::PoseStamped m;
  m.header = {time_from_ns(ns_at(t_s, origin_ns)), parent_frame};
  m.pose = pose_to_msg(T_parent_child);
  return m;
}

msg::PoseWithCovarianceStamped pose_with_covariance_msg(const Pose& T_parent_child,
                                                        const std::optional<Matrix6d>& body_covariance, double t_s,
                                                        std::int64_t origin_ns, const std::string& parent_frame) {
  msg::PoseWithCovarianceStamped m;
  m.header = {time_from_ns(ns_at(t_s, origin_ns)), parent_frame};
  m.pose.pose = pose_to_msg(T_parent_child);
  if (body_covariance) {
    const Matrix6d C = drivers::ros_covariance_from_body(T_parent_child, *body_covariance);
    Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(m.pose.covariance.data()) = C;
  }
  return m;
}

msg::TransformStamped transform_stamped_msg(const Pose& T_parent_child, double t_s, std::int64_t origin_ns,
                                            const std::string& parent_frame, const std::string& child_frame) {
  msg::TransformStamped m;
  m.header = {time_from_ns(ns_at(t_s, origin_ns)), parent_frame};
  m.child_frame_id = child_frame;
  m.transform = transform_to_msg(T_parent_child);
  return m;
}

msg::Imu imu_msg(const ImuSample& sample, std::int64_t origin_ns, const std::string& frame_id) {
  msg::Imu m;
  m.header = {time_from_ns(ns_at(sample.t_s, origin_ns)), frame_id};
  m.orientation_covariance[0] = -1.0;
  m.angular_velocity = {sample.gyro_rad_s.x(), sample.gyro_rad_s.y(), sample.gyro_rad_s.z()};
  m.linear_acceleration = {sample.accel_m_s2.x(), sample.accel_m_s2.y(), sample.accel_m_s2.z()};
  return m;
}

msg::CameraInfo camera_info_msg(const FisheyeCamera& camera, double t_s, std::int64_t origin_ns,
                                const std::string& frame_id) {
  msg::CameraInfo m;
  m.header = {time_from_ns(ns_at(t_s, origin_ns)), frame_id};
  m.width = static_cast<std::uint32_t>(camera.width_px);
  m.height = static_cast<std::uint32_t>(camera.height_px);
  m.distortion_model = "equidistant";
  m.d.assign(camera.distortion.begin(), camera.distortion.end());
  m.k = {camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1};
  m.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.p = {camera.fx_px, 0, camera.cx_px, 0, 0, camera.fy_px, camera.cy_px, 0, 0, 0, 1, 0};
  return m;
}

}  // namespace camstick::ros2
