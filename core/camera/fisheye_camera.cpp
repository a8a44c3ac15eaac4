#include "core/camera/fisheye_camera.h"

#include <fmt/format.h>

#include <cmath>

#include "core/camera/fisheye_projection.h"
#include "core/errors.h"

namespace camstick {
namespace {

double distorted_angle(const std::array<double, 4>& k, double theta) {
  const double t2 = theta * theta;
  return theta * (1.0 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
}

double distorted_angle_derivative(const std::array<double, 4>& k, double theta) {
  const double t2 = theta * theta;
  return 1.0 + t2 * (3.0 * k[0] + t2 * (5.0 * k[1] + t2 * (7.0 * k[2] + t2 * 9.0 * k[3])));
}

}  // namespace

std::optional<Eigen::Vector2d> FisheyeCamera::project_unbounded(const Eigen::Vector3d& p_C) const {
  if (!p_C.allFinite()) return std::nullopt;
  const double theta = std::atan2(std::hypot(p_C.x(), p_C.y()), p_C.z());
  if (theta > max_incidence_rad) return std::nullopt;
  Eigen::Vector2d pixel;
  if (!project_fisheye(*this, p_C.data(), pixel.data())) return std::nullopt;
  return pixel;
}

std::optional<Eigen::Vector2d> FisheyeCamera::project(const Eigen::Vector3d& p_C) const {
  auto pixel = project_unbounded(p_C);
  if (!pixel) return std::nullopt;
  if ((*pixel).x() < -0.5 || (*pixel).y() < -0.5 || (*pixel).x() > width_px - 0.5 ||
      (*pixel).y() > height_px - 0.5) {
    return std::nullopt;
  }
  return pixel;
}

Eigen::Vector3d FisheyeCamera::unproject(const Eigen::Vector2d& pixel) const {
  const double xd = (pixel.x() - cx_px) / fx_px;
  const double yd = (pixel.y() - cy_px) / fy_px;
  const double theta_d = std::hypot(xd, yd);
  if (theta_d < 1e-15) return Eigen::Vector3d::UnitZ();
  double theta = theta_d;
  for (int i = 0; i < 20; ++i) {
    const double step = (distorted_angle(distortion, theta) - theta_d) /
                        distorted_angle_derivative(distortion, theta);
    theta -= step;
    if (std::abs(step) < 1e-15) break;
  }
  const double s = std::sin(theta) / theta_d;
  return Eigen::Vector3d(xd * s, yd * s, std::cos(theta));
}

void FisheyeCamera::validate(const std::string& context) const {
  const auto fail = [&](const std::string& field, const std::string& what) {
    throw InputError(fmt::format("{}: camera.{} {}", context, field, what));
  };
  if (width_px <= 0) fail("width_px", fmt::format("is {} (expected > 0)", width_px));
  if (height_px <= 0) fail("height_px", fmt::format("is {} (expected > 0)", height_px));
  if (!(fx_px > 0.0)) fail("fx_px", fmt::format("is {} (expected > 0)", fx_px));
  if (!(fy_px > 0.0)) fail("fy_px", fmt::format("is {} (expected > 0)", fy_px));
  if (!(cx_px >= 0.0 && cx_px <= width_px)) {
    fail("cx_px", fmt::format("is {} (expected inside the image width [0, {}])", cx_px, width_px));
  }
  if (!(cy_px >= 0.0 && cy_px <= height_px)) {
    fail("cy_px",
         fmt::format("is {} (expected inside the image height [0, {}])", cy_px, height_px));
  }
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(distortion[i])) fail("distortion", "has a non-finite coefficient");
  }
  if (!(max_incidence_rad > 0.0 && max_incidence_rad < M_PI)) {
    fail("max_incidence_deg", "is out of range (expected in (0, 180))");
  }
  for (double theta = 0.0; theta <= max_incidence_rad; theta += 0.01) {
    if (distorted_angle_derivative(distortion, theta) <= 0.0) {
      fail("distortion", fmt::format("makes theta_d decrease at {:.1f} deg (expected a monotonic "
                                     "lens up to max_incidence_deg)",
                                     theta * 180.0 / M_PI));
    }
  }
}

}  // namespace camstick
