#pragma once
/// The unit that every backend (simulator, ROS driver, recording replay) produces and
/// every core module consumes: one timestamped pose of one tracked device.
#include <optional>

#include "core/geometry/types.h"

namespace camstick {

/// One tracked pose T_W_H of device `device` (1 or 2 for the controllers) at time
/// `t_s` (s, on the common clock of tracking and images). `covariance` is the 6x6
/// covariance of a body-frame perturbation [rho (m); phi (rad)] when the source
/// reports one. `valid` is false when the source flagged the sample (e.g. tracking
/// lost); such samples are counted and never used.
struct PoseSample {
  double t_s = 0.0;
  int device = 0;
  Pose T_W_H = Pose::Identity();
  std::optional<Matrix6d> covariance;
  bool valid = true;
};

}  // namespace camstick
