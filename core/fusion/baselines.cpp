#include "core/fusion/baselines.h"

#include <cmath>

#include "core/geometry/pose_ops.h"

namespace camstick::fusion {
namespace {

CameraEstimate held(double t_s, const Pose& T_W_C, const Matrix6d& covariance) {
  CameraEstimate e;
  e.t_s = t_s;
  e.T_W_C = T_W_C;
  e.covariance = covariance;
  e.valid = true;
  e.status = CameraEstimate::Status::kValid;
  return e;
}

}  // namespace

UpdateOutcome SingleControllerFilter::update(const CameraMeasurement& z) {
  if (z.device != device_) return {UpdateOutcome::Status::kNotUsed, 0.0};
  const bool first = !last_;
  last_ = z;
  t_s_ = z.t_s;
  return {first ? UpdateOutcome::Status::kInitialized : UpdateOutcome::Status::kAccepted, 0.0};
}

CameraEstimate SingleControllerFilter::estimate(double t_s) const {
  if (!last_) return held(t_s, Pose::Identity(), Matrix6d::Identity());
  return held(t_s, last_->T_W_C, last_->covariance);
}

UpdateOutcome AverageFilter::update(const CameraMeasurement& z) {
  const bool first = !initialized();
  last_[z.device - 1] = z;
  t_s_ = z.t_s;
  return {first ? UpdateOutcome::Status::kInitialized : UpdateOutcome::Status::kAccepted, 0.0};
}

CameraEstimate AverageFilter::estimate(double t_s) const {
  if (!last_[0] && !last_[1]) return held(t_s, Pose::Identity(), Matrix6d::Identity());
  if (!last_[0] || !last_[1]) {
    const CameraMeasurement& only = last_[0] ? *last_[0] : *last_[1];
    return held(t_s, only.T_W_C, only.covariance);
  }
  const CameraMeasurement& a = *last_[0];
  const CameraMeasurement& b = *last_[1];
  if (std::abs(a.t_s - b.t_s) > max_skew_s_) {
    const CameraMeasurement& newest = a.t_s >= b.t_s ? a : b;
    return held(t_s, newest.T_W_C, newest.covariance);
  }
  return held(t_s, interpolate_decoupled(a.T_W_C, b.T_W_C, 0.5), 0.25 * (a.covariance + b.covariance));
}

}  // namespace camstick::fusion
