#pragma once
/// The local pose perturbation of the vision fits (board pose, target refinement): for
/// delta = [rho (m); phi (rad)], a point maps as p -> T0 (exp(phi) p + rho), which agrees
/// with T0 * Exp(delta) to first order. transform() is the form Ceres differentiates;
/// apply() applies a solved delta to the pose. Internal to the core/vision .cpp files.
#include <ceres/rotation.h>

#include <Eigen/Geometry>

#include "core/geometry/types.h"

namespace camstick::vision {

/// out = T0 (exp(phi) p + rho), for Ceres' automatic differentiation.
template <typename T>
void transform(const Pose& T0, const T* delta, const T* p, T* out) {
  T rotated[3];
  ceres::AngleAxisRotatePoint(delta + 3, p, rotated);
  for (int r = 0; r < 3; ++r) {
    out[r] = T(T0.translation()[r]);
    for (int c = 0; c < 3; ++c) out[r] += T(T0.linear()(r, c)) * (rotated[c] + delta[c]);
  }
}

/// T0 * [exp(phi), rho]: the pose whose transform() is the one above.
inline Pose apply(const Pose& T0, const Vector6d& delta) {
  Pose step = Pose::Identity();
  const Eigen::Vector3d phi = delta.tail<3>();
  if (phi.norm() > 0.0) step.linear() = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
  step.translation() = delta.head<3>();
  return T0 * step;
}

}  // namespace camstick::vision
