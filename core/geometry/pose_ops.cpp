#include "core/geometry/pose_ops.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick {

Pose interpolate(const Pose& T_W_A, const Pose& T_W_B, double alpha) {
  return T_W_A * se3::exp(alpha * se3::log(T_W_A.inverse() * T_W_B));
}

Pose interpolate_decoupled(const Pose& T_W_A, const Pose& T_W_B, double alpha) {
  const Eigen::Quaterniond q_a(T_W_A.linear());
  const Eigen::Quaterniond q_b(T_W_B.linear());
  const Eigen::Vector3d t = (1.0 - alpha) * T_W_A.translation() + alpha * T_W_B.translation();
  return se3::from_tq(t, q_a.slerp(alpha, q_b));
}

Pose weighted_mean(const std::vector<Pose>& poses, const std::vector<double>& weights) {
  if (poses.empty()) throw InputError("weighted_mean: no poses given (expected at least one)");
  if (weights.size() != poses.size()) {
    throw InputError("weighted_mean: " + std::to_string(weights.size()) + " weights for " +
                     std::to_string(poses.size()) + " poses (expected one weight per pose)");
  }
  double weight_sum = 0.0;
  for (double w : weights) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      throw InputError("weighted_mean: weight " + std::to_string(w) + " (expected finite, >= 0)");
    }
    weight_sum += w;
  }
  if (weight_sum <= 0.0) throw InputError("weighted_mean: weights sum to 0 (expected > 0)");

  Pose mean_pose = poses.front();
  for (int iteration = 0; iteration < 50; ++iteration) {
    Vector6d step = Vector6d::Zero();
    for (size_t i = 0; i < poses.size(); ++i) {
      step += weights[i] * se3::log(mean_pose.inverse() * poses[i]);
    }
    step /= weight_sum;
    mean_pose = mean_pose * se3::exp(step);
    if (step.norm() < 1e-14) break;
  }
  return mean_pose;
}

Pose mean(const std::vector<Pose>& poses) {
  return weighted_mean(poses, std::vector<double>(poses.size(), 1.0));
}

PoseError pose_error(const Pose& reference, const Pose& estimate) {
  PoseError error;
  error.translation_m = (estimate.translation() - reference.translation()).norm();
  error.rotation_rad = so3::angle(reference.linear().transpose() * estimate.linear());
  return error;
}

}  // namespace camstick
