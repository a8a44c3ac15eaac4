#include "core/fusion/imu_eskf.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/fusion/chi_square.h"
#include "core/geometry/se3.h"

namespace camstick::fusion {

ImuSample midpoint_imu_sample(const ImuSample& first, const ImuSample& second, const Pose& T_C_I1, const Pose& T_C_I2) {
  const Eigen::Matrix3d R_V_I2 = T_C_I1.linear().transpose() * T_C_I2.linear();  // V has I1's axes
  ImuSample v = first;
  v.gyro_rad_s = 0.5 * (first.gyro_rad_s + R_V_I2 * second.gyro_rad_s);
  v.accel_m_s2 = 0.5 * (first.accel_m_s2 + R_V_I2 * second.accel_m_s2);
  return v;
}

ImuSample moved_imu_sample(const ImuSample& sample, const Pose& T_C_I, const Pose& T_C_V) {
  const Pose T_V_I = T_C_V.inverse() * T_C_I;
  ImuSample v = sample;
  v.gyro_rad_s = T_V_I.linear() * sample.gyro_rad_s;
  const Eigen::Vector3d r_V = -T_V_I.translation();  // from the IMU to V's origin, in V's axes
  const Eigen::Vector3d& w = v.gyro_rad_s;
  v.accel_m_s2 = T_V_I.linear() * sample.accel_m_s2 + w.cross(w.cross(r_V));
  return v;
}

ImuEskf::ImuEskf(const FusionOptions& options)
    : noise_(options.imu),
      nav_(options.imu),
      gate_threshold_(options.eskf.gate_probability >= 1.0 ? 1e300
                                                           : chi_square_quantile(options.eskf.gate_probability, 6)) {}

ImuNoise ImuEskf::state_noise() const {
  if (!paired_) return noise_;
  // The mean of two independent IMUs: each noise and bias term's standard deviation / sqrt(2).
  const double s = 1.0 / std::sqrt(2.0);
  ImuNoise n = noise_;
  n.gyro_noise_density *= s;
  n.gyro_bias_walk *= s;
  n.accel_noise_density *= s;
  n.accel_bias_walk *= s;
  n.initial_gyro_bias_sigma *= s;
  n.initial_accel_bias_sigma *= s;
  return n;
}

void ImuEskf::reset() {
  // The IMUs and their mounting stay known; the state starts again from the next measurement.
  nav_ = ImuNavigation(state_noise());
}

void ImuEskf::predict(double t_s) {
  if (t_s > t_s_) t_s_ = t_s;
  nav_.propagate(t_s);
}

void ImuEskf::hold(const ImuSample& sample) {
  nav_.set_imu(sample);
  last_imu_ = sample;
}

ImuSample ImuEskf::virtual_sample(int device) const {
  const ImuSample& own = *latest_[device - 1];
  const std::optional<ImuSample>& other = latest_[2 - device];
  if (!other || own.t_s - other->t_s > kPairWindow_s) {
    return moved_imu_sample(own, T_C_H_[device - 1], T_C_V_);
  }
  ImuSample v = device == 1 ? midpoint_imu_sample(own, *other, T_C_H_[0], T_C_H_[1])
                            : midpoint_imu_sample(*other, own, T_C_H_[0], T_C_H_[1]);
  v.t_s = own.t_s;
  v.device = own.device;
  return v;
}

bool ImuEskf::update_imu(const ImuSample& sample, const Pose& T_C_I) {
  const bool controller = sample.device == 1 || sample.device == 2;
  if (controller) {
    latest_[sample.device - 1] = sample;
    T_C_H_[sample.device - 1] = T_C_I;
  }
  predict(sample.t_s);
  if (paired_) {
    if (!controller) return false;
    hold(virtual_sample(sample.device));
    return true;
  }
  if (!imu_device_) {
    imu_device_ = sample.device;
    T_I_C_ = T_C_I.inverse();
  }
  if (sample.device != *imu_device_) return false;
  hold(sample);
  return true;
}

UpdateOutcome ImuEskf::update(const CameraMeasurement& z) {
  UpdateOutcome out;
  if (!imu_device_ && !paired_) {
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
    if (!paired_ && latest_[0] && latest_[1]) {
      // Both controllers' IMUs are here: the virtual IMU at their midpoint, axes of IMU 1.
      paired_ = true;
      imu_device_.reset();
      T_C_V_ = T_C_H_[0];
      T_C_V_.translation() = 0.5 * (T_C_H_[0].translation() + T_C_H_[1].translation());
      T_I_C_ = T_C_V_.inverse();
      nav_ = ImuNavigation(state_noise());
      hold(virtual_sample(latest_[0]->t_s >= latest_[1]->t_s ? 1 : 2));
    }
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
