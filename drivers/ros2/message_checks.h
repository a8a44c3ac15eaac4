#pragma once
/// Decoded ROS 2 messages -> camstick's core types, and back. Nothing is passed on
/// unchecked: a conversion either gives a value or a Refusal whose `reason` is a stable
/// key for counting ("non_finite_position", ...) and whose `detail` names the field and
/// value. The checks:
///   - stamps: nanosec < 1e9 (reason "nanosec_out_of_range");
///   - positions / translations: x, y, z finite ("non_finite_position");
///   - quaternions: x, y, z, w finite ("non_finite_orientation") and | |q| - 1 | <=
///     kUnitQuaternionTolerance ("non_unit_quaternion"); a quaternion within the tolerance
///     is normalised (the rotation it stands for is unchanged, the matrix exactly
///     orthonormal); one beyond it is refused, never repaired;
///   - pose covariance (PoseWithCovarianceStamped): all 36 zeros is ROS's "unknown" (no
///     covariance); otherwise every element finite ("non_finite_covariance"), symmetric to
///     1e-9 relative ("asymmetric_covariance"), no negative variance on the diagonal
///     ("negative_variance"); positive definiteness is the fusion's sample check
///     (core/fusion/sample_check.h). The ROS covariance of [x y z rx ry rz] in the parent
///     frame becomes camstick's body-frame [rho; phi] (drivers/ros1/covariance_convention.h);
///   - IMU: angular_velocity (rad/s) and linear_acceleration (m/s^2) finite
///     ("non_finite_imu"); the orientation field is not used (REP 145 allows none);
///   - CameraInfo -> camstick's FisheyeCamera (OpenCV's fisheye = ROS's "equidistant"
///     model, d = [k1 k2 k3 k4]): another distortion_model ("unsupported_distortion_model",
///     e.g. plumb_bob), d not of 4 ("distortion_size"), a non-finite k or d
///     ("non_finite_intrinsics"), skew k[1] != 0 ("camera_skew"), binning above 1 or a
///     region of interest other than the whole image ("binning_or_roi"), and intrinsics
///     that FisheyeCamera::validate refuses ("invalid_intrinsics") are refused.
/// Times: camstick's t_s is seconds after an origin of integer nanoseconds, so stamps near
/// 1.7e9 s keep ns resolution; stamp <-> ns conversions are exact.
#include <cstdint>
#include <optional>
#include <string>

#include "core/camera/fisheye_camera.h"
#include "core/geometry/types.h"
#include "core/stream/imu_sample.h"
#include "core/stream/pose_sample.h"
#include "drivers/ros2/messages.h"

namespace camstick::ros2 {

/// Largest accepted | |q| - 1 |: passes a quaternion normalised in single precision
/// (|q| within ~1e-7 of 1) and refuses one off by more, as core's rotation check does.
inline constexpr double kUnitQuaternionTolerance = 1e-6;

struct Refusal {
  std::string reason;  ///< stable snake_case key
  std::string detail;  ///< "orientation: |q| = 1.02 (expected 1 within 1e-06)"
};

template <typename T>
struct Checked {
  std::optional<T> value;
  Refusal refusal;  ///< set when value is empty
  explicit operator bool() const { return value.has_value(); }
};

/// ns since the epoch of a stamp (sec * 1e9 + nanosec).
Checked<std::int64_t> stamp_ns(const msg::Time& stamp);
/// The stamp of `ns` (ns since the epoch); InputError beyond builtin_interfaces/Time's
/// int32 seconds.
msg::Time time_from_ns(std::int64_t ns);

Checked<Pose> pose_from_msg(const msg::Pose& pose);
Checked<Pose> pose_from_msg(const msg::Transform& transform);

/// A controller sample (device 1 or 2) at header.stamp, t_s relative to origin_ns.
Checked<PoseSample> sample_from_msg(const msg::PoseStamped& m, int device, std::int64_t origin_ns);
Checked<PoseSample> sample_from_msg(const msg::PoseWithCovarianceStamped& m, int device, std::int64_t origin_ns);
Checked<PoseSample> sample_from_msg(const msg::TransformStamped& m, int device, std::int64_t origin_ns);
/// An IMU sample of `device` (its IMU frame is that device's frame).
Checked<ImuSample> imu_from_msg(const msg::Imu& m, int device, std::int64_t origin_ns);

/// The camera of a CameraInfo; max_incidence_deg (deg), which ROS does not store, is
/// the lens's field-of-view limit.
Checked<FisheyeCamera> camera_from_msg(const msg::CameraInfo& m, double max_incidence_deg = 90.0);

msg::Pose pose_to_msg(const Pose& T);
msg::Transform transform_to_msg(const Pose& T);
/// ns after origin_ns of t_s (s), rounded to the ns.
std::int64_t ns_at(double t_s, std::int64_t origin_ns);
msg::PoseStamped pose_stamped_msg(const Pose& T_parent_child, double t_s, std::int64_t origin_ns,
                                  const std::string& parent_frame);
/// `body_covariance` is camstick's [rho; phi] (m^2, rad^2); written in ROS's convention,
/// all zeros when absent.
msg::PoseWithCovarianceStamped pose_with_covariance_msg(const Pose& T_parent_child,
                                                        const std::optional<Matrix6d>& body_covariance, double t_s,
                                                        std::int64_t origin_ns, const std::string& parent_frame);
msg::TransformStamped transform_stamped_msg(const Pose& T_parent_child, double t_s, std::int64_t origin_ns,
                                            const std::string& parent_frame, const std::string& child_frame);
/// orientation unknown (orientation_covariance[0] = -1, REP 145), other covariances
/// unknown (zeros).
msg::Imu imu_msg(const ImuSample& sample, std::int64_t origin_ns, const std::string& frame_id);
/// `camera` as CameraInfo (distortion_model "equidistant", r = identity, p = [k | 0]).
msg::CameraInfo camera_info_msg(const FisheyeCamera& camera, double t_s, std::int64_t origin_ns,
                                const std::string& frame_id);

}  // namespace camstick::ros2
