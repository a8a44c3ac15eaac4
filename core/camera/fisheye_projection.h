#pragma once
/// The projection of OpenCV's fisheye model (core/camera/fisheye_camera.h describes it)
/// as a template, so that Ceres' automatic differentiation and FisheyeCamera::project
/// share one formula.
#include "core/camera/fisheye_camera.h"

namespace camstick {

/// Pixel (px) of the point p_C (m, camera frame) through `camera`; false for a point on
/// or behind the lens plane's axis (rho = 0 and z <= 0).
template <typename T>
bool project_fisheye(const FisheyeCamera& camera, const T* p_C, T* uv) {
  using std::atan2;
  using std::sqrt;
  const T rho2 = p_C[0] * p_C[0] + p_C[1] * p_C[1];
  T sx, sy;
  if (rho2 < T(1e-24)) {
    if (!(p_C[2] > T(0.0))) return false;
    sx = p_C[0] / p_C[2];
    sy = p_C[1] / p_C[2];
  } else {
    const T rho = sqrt(rho2);
    const T theta = atan2(rho, p_C[2]);
    const T t2 = theta * theta;
    const auto& k = camera.distortion;
    const T theta_d = theta * (T(1.0) + t2 * (T(k[0]) + t2 * (T(k[1]) + t2 * (T(k[2]) + t2 * T(k[3])))));
    const T scale = theta_d / rho;
    sx = scale * p_C[0];
    sy = scale * p_C[1];
  }
  uv[0] = T(camera.fx_px) * sx + T(camera.cx_px);
  uv[1] = T(camera.fy_px) * sy + T(camera.cy_px);
  return true;
}

}  // namespace camstick
