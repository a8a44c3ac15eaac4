#include "core/fusion/imu_eskf.h"

#include "core/errors.h"
#include "core/fusion/chi_square.h"

#include <string>
#include "core/geometry/se3.h"

namespace camstick::fusion {

ImuEskf::ImuEskf(const FusionOptions& options)
    : noise_(options.imu),
      nav_(options.imu),
      gate_threshold_(options.eskf.gate_probability >= 1.0 ? 1e300
                                                           : chi_square_quantile(options.eskf.gate_probability, 6)) {}

void ImuEskf::reset() {
  // The IMU and its mounting stay known; the state starts again from the next measurement.
  nav_ = ImuNavigation(noise_);
}

void ImuEskf::predict(double t_s) {
  if (t_s > t_s_) t_s_ = t_s;
  nav_.propagate(t_s);
}

bool ImuEskf::update_imu(const ImuSample& sample, const Pose& T_C_I) {
  if (!imu_device_) {
    imu_device_ = sample.device;
    T_I_C_ = T_C_I.inverse();
  }
  if (sample.device != *imu_device_) return false;
  predict(sample.t_s);
  nav_.set_imu(sample);
  last_imu_ = sample;
  return true;
}

UpdateOutcome ImuEskf::update(const CameraMeasurement& z) {
  UpdateOutcome out;
  if (!imu_device_) {
    // A stream without IMU samples cannot drive this filter: say so rather than answer
    // "invalid" for ever (a live stream's first IMU sample comes within milliseconds).
    if (++poses_without_imu_ > kMaxPosesWithoutImu) {
      // No count in the text: reports quote this message, and their numbers come from runs.
      throw InputError("filter 'imu-eskf' needs IMU samples, and the pose stream came without any");
    }
    out.status = UpdateOutcome::Status::kNotUsed;
    return out;
  }
  t_s_ = std::max(t_s_, z.t_s);
  if (!nav_.initialized()) {
    // The camera pose and its covariance, moved to the IMU frame: T_W_I = T_W_C T_C_I.
    const Pose T_C_I = T_I_C_.inverse();
    const Matrix6d Ad = se3::adjoint(T_I_C_);
    nav_.initialize(z.t_s, z.T_W_C * T_C_I, Ad * z.covariance * Ad.transpose());
    if (last_imu_) nav_.set_imu(*last_imu_);
    out.status = UpdateOutcome::Status::kInitialized;
    return out;
  }
  out.mahalanobis2 = nav_.mahalanobis2(z.T_W_C, z.covariance, T_I_C_);
  if (out.mahalanobis2 > gate_threshold_) {
    out.status = UpdateOutcome::Status::kGated;
    return out;
  }
  nav_.update(z.T_W_C, z.covariance, T_I_C_);
  out.status = UpdateOutcome::Status::kAccepted;
  return out;
}

CameraEstimate ImuEskf::estimate(double t_s) const {
  CameraEstimate e;
  e.t_s = t_s;
  if (!nav_.initialized()) return e;
  const ImuNavigation at = nav_.predicted(t_s);
  e.T_W_C = at.T_W_I() * T_I_C_;
  e.covariance = at.pose_covariance(T_I_C_);
  e.valid = true;
  e.status = CameraEstimate::Status::kValid;
  return e;
}

}  // namespace camstick::fusion
