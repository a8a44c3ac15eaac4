#pragma once
/// The camera model of camstick: OpenCV's fisheye (Kannala–Brandt, equidistant) model,
/// written here in Eigen so that core code without OpenCV can project. For a point
/// p_C = (x, y, z) in the camera optical frame C (x right, y down, z forward; m):
/// a = x/z, b = y/z, r = |(a, b)|, theta = atan(r),
/// theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
/// (x', y') = (theta_d / r) (a, b), u = fx x' + cx, v = fy y' + cy (px).
/// This equals cv::fisheye::projectPoints with alpha = 0 for points in front (z > 0).
#include <array>
#include <optional>
#include <string>

#include "core/geometry/types.h"

namespace camstick {

struct FisheyeCamera {
  int width_px = 1600;
  int height_px = 1200;
  double fx_px = 655.6;  ///< focal length (px): 2.95 mm / 4.5 um
  double fy_px = 655.6;
  double cx_px = 799.5;  ///< principal point (px)
  double cy_px = 599.5;
  std::array<double, 4> distortion{0.0, 0.0, 0.0, 0.0};  ///< k1..k4 (dimensionless)
  /// Largest angle from the optical axis that the lens images (rad); points beyond it
  /// are not visible even when they would project into the image.
  double max_incidence_rad = 1.5707963267948966;

  /// Pixel of the point p_C (m, camera frame), or nullopt when it is behind the lens,
  /// beyond max_incidence_rad or outside the image.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_C) const;
  /// Pixel of p_C without the image-bounds check (still nullopt when behind the lens).
  std::optional<Eigen::Vector2d> project_unbounded(const Eigen::Vector3d& p_C) const;
  /// Unit ray in C through pixel (u, v), by Newton iteration on theta_d(theta).
  Eigen::Vector3d unproject(const Eigen::Vector2d& pixel) const;
  /// Throws InputError naming the field when the intrinsics do not describe a camera
  /// (non-positive size or focal length, principal point outside the image, NaN, or a
  /// distortion polynomial that is not monotonic up to max_incidence_rad).
  void validate(const std::string& context) const;
};

}  // namespace camstick
