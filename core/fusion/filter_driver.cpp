#include "core/fusion/filter_driver.h"

#include <algorithm>
#include <cmath>

#include "core/fusion/filter_registry.h"
#include "core/fusion/plausibility.h"
#include "core/fusion/prepared_stream.h"

namespace camstick::fusion {

FilterDriver::FilterDriver(PoseFilter& filter, const CameraMeasurementModel& model, const FusionOptions& options)
    : filter_(filter),
      model_(model),
      options_(options),
      gate_threshold_(gate_threshold(options)),
      default_covariance_(controller_covariance(options.controller_noise)) {
  options_.validate();
  const FilterDescriptor& descriptor = filter_descriptor(filter.name());
  holds_last_measurement_ = descriptor.role == FilterRole::kBaseline;
  filter_gates_itself_ = descriptor.gates_itself && options.eskf.gate_probability < 1.0;
  uses_imu_ = descriptor.uses_imu;
}

FilterDriver::ImuPush FilterDriver::push(const ImuSample& sample) {
  // The filter's time only moves forward; an IMU sample older than it is out of order.
  if (!uses_imu_ || (filter_.initialized() && sample.t_s < filter_.time_s()) || sample.device < 0 ||
      sample.device > 2) {
    ++imu_not_used_;
    return ImuPush::kRefused;
  }
  const Pose T_C_I = sample.device == 0 ? Pose::Identity() : model_.T_H_C(sample.device).inverse();
  filter_.predict(sample.t_s);
  if (filter_.update_imu(sample, T_C_I)) return ImuPush::kUsed;
  ++imu_not_used_;
  return ImuPush::kNotUsed;
}

bool FilterDriver::confirmed_by_other(const CameraMeasurement& z) const {
  if (options_.single_device) return true;
  const auto& other = latest_[2 - z.device];
  if (!other || std::abs(z.t_s - other->t_s) > options_.agreement_window_s) return false;
  return agreement_mahalanobis2(other->T_W_C, other->covariance, z.T_W_C, z.covariance) <= gate_threshold_;
}

bool FilterDriver::passes_driver_gate(const CameraMeasurement& z) const {
  const CameraEstimate predicted = filter_.estimate(z.t_s);
  Matrix6d allowance = Matrix6d::Zero();
  // The baselines hold their last measurement (no motion model, a covariance that does
  // not grow with time): only for them the gate must allow for the stick's motion.
  if (!holds_last_measurement_) {
    return agreement_mahalanobis2(predicted.T_W_C, predicted.covariance, z.T_W_C, z.covariance) <= gate_threshold_;
  }
  // Capped at the agreement window: a longer gap is a resumption, which needs the other
  // controller anyway, and an allowance growing with the gap would let any jump through.
  const double dt = std::clamp(z.t_s - last_accepted_s_, 0.0, options_.agreement_window_s);
  // The distance the stick can move in dt at max speed counts as one standard deviation.
  allowance.diagonal().head<3>().setConstant(std::pow(options_.max_speed_m_s * dt, 2));
  allowance.diagonal().tail<3>().setConstant(std::pow(options_.max_angular_speed_rad_s * dt, 2));
  return agreement_mahalanobis2(predicted.T_W_C, predicted.covariance + allowance, z.T_W_C, z.covariance) <=
         gate_threshold_;
}

bool FilterDriver::continuous_with_previous(const PoseSample& sample) const {
  const std::optional<PoseSample>& previous = previous_sample_[sample.device - 1];
  if (!previous) return true;  // its controller's first admitted sample
  return continuous_with(*previous, own_or_default_covariance(*previous, default_covariance_), sample,
                         own_or_default_covariance(sample, default_covariance_), options_, gate_threshold_);
}

PushResult FilterDriver::push(const PoseSample& sample, const PreparedSample* prepared) {
  ++counters_.received;
  if (sample.device == 1 || sample.device == 2) ++counters_.received_by_device[sample.device - 1];
  PushResult result;
  result.rejection = prepared ? prepared->content : check_content(sample);
  if (!result.rejection) result.rejection = order_.admit(sample.t_s, sample.device);
  if (result.rejection) {
    counters_.count(*result.rejection);
    return result;
  }
  CameraMeasurement converted;
  if (!prepared) converted = model_.convert(sample);
  const CameraMeasurement& z = prepared ? prepared->z : converted;
  // The prepared continuity is against the previous sample the stream's own order check
  // admitted; a query time that moved this driver's order check (the smoother advances it)
  // can make this driver's previous admitted sample another one.
  long& previous_index = previous_index_[sample.device - 1];
  const bool continuous =
      prepared && previous_index == prepared->previous ? prepared->continuous : continuous_with_previous(sample);
  previous_index = prepared ? prepared->index : kNotPrepared;
  previous_sample_[sample.device - 1] = sample;
  const auto reject = [&](Rejection reason) {
    result.rejection = reason;
    counters_.count(reason);
    latest_[z.device - 1] = z;
    return result;
  };
  const bool was_initialized = filter_.initialized();
  filter_.predict(z.t_s);
  if (was_initialized && !filter_.initialized()) ++counters_.divergences;
  // Starting, or resuming after the timeout, from one controller's word alone would let
  // a jump of that controller (while the other is missing) become a confident pose: the
  // other controller must agree first.
  const bool resuming = !filter_.initialized() || z.t_s - last_accepted_s_ > options_.timeout_s;
  if (resuming && !confirmed_by_other(z)) return reject(Rejection::kUnconfirmed);
  // A jump of this controller: refused, and the streak it starts lasts until the other
  // controller agrees with this one again.
  if (!continuous) {
    if (!first_gated_s_) first_gated_s_ = z.t_s;
    return reject(Rejection::kDiscontinuous);
  }
  // After outliers, the first measurement that would pass may be where a jump settled
  // (the gate widens while the filter coasts): only the other controller's agreement ends
  // the streak; until then every sample counts as an outlier, unseen by the filter.
  if (first_gated_s_ && !confirmed_by_other(z)) {
    return reject(Rejection::kOutlier);
  }
  if (filter_.initialized() && !filter_gates_itself_) {
    ++counters_.driver_gated_checks;
    if (!passes_driver_gate(z)) {
      result.outcome = {UpdateOutcome::Status::kGated, 0.0};
    } else {
      result.outcome = filter_.update(z);
    }
  } else {
    result.outcome = filter_.update(z);
  }
  switch (result.outcome.status) {
    case UpdateOutcome::Status::kNotUsed:
      ++counters_.not_used;
      latest_[z.device - 1] = z;
      return result;
    case UpdateOutcome::Status::kGated:
      if (!first_gated_s_) first_gated_s_ = z.t_s;
      if (z.t_s - *first_gated_s_ < options_.reinitialize_after_s) return reject(Rejection::kOutlier);
      // Every measurement for reinitialize_after_s was gated: the state is wrong; this
      // sample is confirmed by the other controller (checked above), so restart from it.
      filter_.reset();
      result.outcome = filter_.update(z);
      result.reinitialized = true;
      ++counters_.reinitializations;
      break;
    case UpdateOutcome::Status::kInitialized:
    case UpdateOutcome::Status::kAccepted: break;
  }
  ++counters_.accepted;
  ++counters_.accepted_by_device[z.device - 1];
  last_accepted_s_ = z.t_s;
  first_gated_s_.reset();
  latest_[z.device - 1] = z;
  return result;
}

void FilterDriver::advance(double t_s) {
  if (filter_.initialized() && t_s > filter_.time_s()) {
    filter_.predict(t_s);
    if (!filter_.initialized()) ++counters_.divergences;
  }
  order_.advance(t_s);
}

}  // namespace camstick::fusion
