#include "core/fusion/imu_eskf.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/errors.h"
#include "core/fusion/chi_square.h"
#include "core/geometry/se3.h"

namespace camstick::fusion {

Eigen::Vector3d centroid_of(std::span<const Pose> T_C_I) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Pose& T : T_C_I) sum += T.translation();
  return sum / static_cast<double>(T_C_I.size());
}

ImuSample combined_imu_sample(std::span<const ImuSample> samples, std::span<const Pose> T_C_I, const Pose& T_C_V) {
  if (samples.empty() || samples.size() != T_C_I.size()) {
    throw std::invalid_argument("combined_imu_sample: one mounting per sample, at least one sample");
  }
  if (samples.size() == 1) return moved_imu_sample(samples[0], T_C_I[0], T_C_V);
  ImuSample v = samples[0];
  v.gyro_rad_s.setZero();
  v.accel_m_s2.setZero();
  for (size_t i = 0; i < samples.size(); ++i) {
    // An IMU with V's axes needs no rotation (and keeps its bits: R^T R is not exactly I).
    if (T_C_I[i].linear() == T_C_V.linear()) {
      v.gyro_rad_s += samples[i].gyro_rad_s;
      v.accel_m_s2 += samples[i].accel_m_s2;
    } else {
      const Eigen::Matrix3d R_V_I = T_C_V.linear().transpose() * T_C_I[i].linear();
      v.gyro_rad_s += R_V_I * samples[i].gyro_rad_s;
      v.accel_m_s2 += R_V_I * samples[i].accel_m_s2;
    }
  }
  const double n = static_cast<double>(samples.size());
  v.gyro_rad_s /= n;
  v.accel_m_s2 /= n;
  // The mean is the IMU with V's axes at the centroid; V elsewhere: move it there.
  Pose T_C_M = T_C_V;
  T_C_M.translation() = centroid_of(T_C_I);
  if (T_C_M.translation() == T_C_V.translation()) return v;
  return moved_imu_sample(v, T_C_M, T_C_V);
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

template <int K>
BasicImuEskf<K>::BasicImuEskf(const FusionOptions& options)
    : noise_(options.imu),
      tau_s_(options.controller_noise.correlation_time_s),
      white_fraction_(options.controller_noise.white_fraction),
      nav_(options.imu, tau_s_),
      gate_threshold_(options.eskf.gate_probability >= 1.0 ? 1e300
                                                           : chi_square_quantile(options.eskf.gate_probability, 6)) {
  if constexpr (K > 0) require_correlated_error_model(options, "imu-eskf-gm", "imu-eskf");
}

template <int K>
ImuNoise BasicImuEskf<K>::state_noise() const {
  if (combined_.empty()) return noise_;
  // The mean of n independent IMUs: each noise and bias term's standard deviation / sqrt(n).
  const double s = 1.0 / std::sqrt(static_cast<double>(combined_.size()));
  ImuNoise n = noise_;
  n.gyro_noise_density *= s;
  n.gyro_bias_walk *= s;
  n.accel_noise_density *= s;
  n.accel_bias_walk *= s;
  n.initial_gyro_bias_sigma *= s;
  n.initial_accel_bias_sigma *= s;
  return n;
}

template <int K>
void BasicImuEskf<K>::reset() {
  // The IMUs and their mounting stay known; the state starts again from the next measurement.
  nav_ = Navigation(state_noise(), tau_s_);
  seen_ = {};
}

template <int K>
void BasicImuEskf<K>::predict(double t_s) {
  if (t_s > t_s_) t_s_ = t_s;
  nav_.propagate(t_s, transition_);
}

template <int K>
void BasicImuEskf<K>::hold(const ImuSample& sample) {
  nav_.set_imu(sample);
  last_imu_ = sample;
}

template <int K>
ImuSample BasicImuEskf<K>::virtual_sample(int device) const {
  const ImuSample& own = *latest_[device];
  // In V's order, the newest sample of each of V's devices that is recent enough (the
  // arriving device's always).
  std::array<ImuSample, 3> samples;
  std::array<Pose, 3> mountings;
  size_t n = 0;
  for (int d : combined_) {
    const std::optional<ImuSample>& s = latest_[d];
    if (d != device && (!s || own.t_s - s->t_s > kPairWindow_s)) continue;
    samples[n] = *s;
    mountings[n] = T_C_I_[d];
    ++n;
  }
  ImuSample v = combined_imu_sample(std::span(samples.data(), n), std::span(mountings.data(), n), T_C_V_);
  v.t_s = own.t_s;
  v.device = own.device;
  return v;
}

template <int K>
bool BasicImuEskf<K>::update_imu(const ImuSample& sample, const Pose& T_C_I) {
  if (sample.device < 0 || sample.device > 2) return false;
  latest_[sample.device] = sample;
  T_C_I_[sample.device] = T_C_I;
  predict(sample.t_s);
  if (!combined_.empty()) {
    if (std::find(combined_.begin(), combined_.end(), sample.device) == combined_.end()) return false;
    hold(virtual_sample(sample.device));
    return true;
  }
  if (!imu_device_) {
    imu_device_ = sample.device;
    T_I_C_ = T_C_I.inverse();
  }
  // Another device's sample before the first pose is kept for it: the first pose
  // combines every device that has sent one (combine_present_imus).
  if (sample.device != *imu_device_) return !nav_.initialized();
  hold(sample);
  return true;
}

template <int K>
void BasicImuEskf<K>::combine_present_imus() {
  // Only the devices still sending at the first pose: one that stopped before it would
  // divide V's noise by its count for nothing.
  double newest_s = -std::numeric_limits<double>::infinity();
  for (const std::optional<ImuSample>& s : latest_) {
    if (s) newest_s = std::max(newest_s, s->t_s);
  }
  std::vector<int> devices;
  for (int d : {1, 2, 0}) {
    if (latest_[d] && newest_s - latest_[d]->t_s <= kPairWindow_s) devices.push_back(d);
  }
  if (devices.size() == 1 && imu_device_ != devices[0]) {
    // The first device seen has stopped: follow the one that sends.
    imu_device_ = devices[0];
    T_I_C_ = T_C_I_[devices[0]].inverse();
    hold(*latest_[devices[0]]);
  }
  if (devices.size() < 2) return;
  combined_ = devices;
  imu_device_.reset();
  std::array<Pose, 3> mountings;
  for (size_t i = 0; i < devices.size(); ++i) mountings[i] = T_C_I_[devices[i]];
  T_C_V_ = mountings[0];
  T_C_V_.translation() = centroid_of(std::span(mountings.data(), devices.size()));
  T_I_C_ = T_C_V_.inverse();
  nav_ = Navigation(state_noise(), tau_s_);
  // The device whose sample came last renews V's sample (the others' are at most as new).
  int newest = devices[0];
  for (int d : devices) {
    if (latest_[d]->t_s > latest_[newest]->t_s) newest = d;
  }
  hold(virtual_sample(newest));
}

template <int K>
void BasicImuEskf<K>::initialize(const CameraMeasurement& z) {
  // Two or more IMUs are here: the state follows their virtual IMU V.
  if (combined_.empty()) combine_present_imus();
  if constexpr (K > 0) {
    // Both errors start at this sample's stationary covariance; the other controller's
    // restarts from its own at its first sample (prepare_measurement).
    for (int k = 0; k < K; ++k) nav_.set_error_sigma(k, (1.0 - white_fraction_) * z.covariance);
  }
  // The camera pose and its covariance, moved to the IMU frame: T_W_I = T_W_C T_C_I.
  const Pose T_C_I = T_I_C_.inverse();
  const Matrix6d Ad = se3::adjoint(T_I_C_);
  nav_.initialize(z.t_s, z.T_W_C * T_C_I, Ad * z.covariance * Ad.transpose());
  if constexpr (K > 0) {
    seen_ = {};
    seen_[z.device - 1] = true;
    nav_.correlate_start_with_error(z.device - 1, T_I_C_);
  }
  if (last_imu_) nav_.set_imu(*last_imu_);
}

template <int K>
std::pair<Matrix6d, int> BasicImuEskf<K>::prepare_measurement(const CameraMeasurement& z) {
  if constexpr (K == 0) {
    return {z.covariance, Navigation::kNoError};
  } else {
    const int k = z.device - 1;
    if (!seen_[k]) {
      // Its first sample: its error, in no measurement so far, is uncorrelated with the rest.
      nav_.restart_error(k, (1.0 - white_fraction_) * z.covariance, transition_);
      seen_[k] = true;
    }
    return {white_fraction_ * z.covariance, k};
  }
}

template <int K>
UpdateOutcome BasicImuEskf<K>::update(const CameraMeasurement& z) {
  UpdateOutcome out;
  if (!imu_device_ && combined_.empty()) {
    // A stream without IMU samples cannot drive this filter: say so rather than answer
    // "invalid" for ever (a live stream's first IMU sample comes within milliseconds).
    if (++poses_without_imu_ > kMaxPosesWithoutImu) {
      // No count in the text: reports quote this message, and their numbers come from runs.
      throw InputError(fmt::format("filter '{}' needs IMU samples, and the pose stream came without any", name()));
    }
    out.status = UpdateOutcome::Status::kNotUsed;
    return out;
  }
  t_s_ = std::max(t_s_, z.t_s);
  if (!nav_.initialized()) {
    initialize(z);
    out.status = UpdateOutcome::Status::kInitialized;
    return out;
  }
  const auto [white, error] = prepare_measurement(z);
  out.mahalanobis2 = nav_.mahalanobis2(z.T_W_C, white, T_I_C_, error);
  if (!(out.mahalanobis2 <= gate_threshold_)) {  // a NaN distance too
    out.status = UpdateOutcome::Status::kGated;
    return out;
  }
  nav_.update(z.T_W_C, white, T_I_C_, error, transition_);
  // The process noise of this controller's error from now on.
  if constexpr (K > 0) nav_.set_error_sigma(error, (1.0 - white_fraction_) * z.covariance);
  out.status = UpdateOutcome::Status::kAccepted;
  return out;
}

template <int K>
CameraEstimate BasicImuEskf<K>::estimate(double t_s) const {
  CameraEstimate e;
  e.t_s = t_s;
  if (!nav_.initialized()) return e;
  const Navigation at = nav_.predicted(t_s);
  e.T_W_C = at.T_W_I() * T_I_C_;
  e.covariance = at.pose_covariance(T_I_C_);
  e.valid = true;
  e.status = CameraEstimate::Status::kValid;
  return e;
}

template class BasicImuEskf<0>;
template class BasicImuEskf<2>;

}  // namespace camstick::fusion
