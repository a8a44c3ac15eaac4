#include "core/fusion/streaming_fusion.h"

#include <cmath>

#include "core/fusion/filter_registry.h"
#include "core/fusion/plausibility.h"

namespace camstick::fusion {

StreamingFusion::StreamingFusion(std::unique_ptr<PoseFilter> filter, const Pose& T_H1_C, const Pose& T_H2_C,
                                 const FusionOptions& options)
    : options_(options),
      filter_(std::move(filter)),
      model_(T_H1_C, T_H2_C, options.controller_noise),
      driver_(*filter_, model_, options_),
      gate_threshold_(gate_threshold(options)) {
  history_.resize(static_cast<size_t>(options_.history_size));
  for (Snapshot& s : history_) s.filter = filter_->clone();
  // With gating off (gate probability 1) no pose is checked, the reference's included.
  const FilterDescriptor& reference = filter_descriptor(kBestFilter);
  if (!filter_descriptor(filter_->name()).gates_itself && std::isfinite(gate_threshold_) &&
      filter_->name() != reference.name) {
    reference_ = std::make_unique<StreamingFusion>(reference.make(options), T_H1_C, T_H2_C, options);
  }
}

PushResult StreamingFusion::push(const PoseSample& sample, const PreparedSample* prepared) {
  // The reference takes every sample under its own checks. A prepared entry depends on the
  // sample, the transforms and the options only, so it serves both drivers.
  if (reference_) reference_->push(sample, prepared);
  const PushResult result = driver_.push(sample, prepared);
  if (!result.rejection || result.rejection == Rejection::kOutlier) remember();
  return result;
}

bool StreamingFusion::push(const ImuSample& sample) {
  const FilterDriver::ImuPush result = driver_.push(sample);
  if (result == FilterDriver::ImuPush::kRefused) return false;
  // The state moved (the prediction to the sample's time, and its update when used): a
  // past query between it and the next pose sample must see it, as offline (where the
  // query is answered before the next sample).
  remember();
  return result == FilterDriver::ImuPush::kUsed;
}

void StreamingFusion::remember() {
  if (history_.empty() || !filter_->initialized()) return;
  // A second sample at the same stamp replaces the state kept for that stamp.
  if (history_count_ > 0) {
    Snapshot& newest = history_[(history_next_ + history_.size() - 1) % history_.size()];
    if (newest.filter->time_s() == filter_->time_s()) {
      newest.filter->assign(*filter_);
      newest.last_accepted_s = driver_.last_accepted_s();
      return;
    }
  }
  Snapshot& slot = history_[history_next_];
  slot.filter->assign(*filter_);
  slot.last_accepted_s = driver_.last_accepted_s();
  history_next_ = (history_next_ + 1) % history_.size();
  if (history_count_ < history_.size()) ++history_count_;
}

CameraEstimate StreamingFusion::checked(CameraEstimate e, double last_accepted_s) const {
  if (e.t_s - last_accepted_s > options_.timeout_s) {
    e.valid = false;
    e.status = CameraEstimate::Status::kTimedOut;
  }
  apply_validity_bounds(e, options_);  // finite covariance below the stated bound, or invalid
  return e;
}

CameraEstimate StreamingFusion::plausible(CameraEstimate e) const {
  if (!reference_ || !e.valid) return e;
  const CameraEstimate r = reference_->estimate(e.t_s);
  if (!r.valid || agreement_mahalanobis2(e.T_W_C, e.covariance, r.T_W_C, r.covariance) > gate_threshold_) {
    e.valid = false;
    e.status = CameraEstimate::Status::kImplausible;
  }
  return e;
}

CameraEstimate StreamingFusion::estimate(double t_s) const {
  CameraEstimate none;
  none.t_s = t_s;
  if (!filter_->initialized()) return none;
  if (t_s >= filter_->time_s()) return plausible(checked(filter_->estimate(t_s), driver_.last_accepted_s()));
  // Newest kept state at or before t_s.
  for (size_t k = 1; k <= history_count_; ++k) {
    const Snapshot& s = history_[(history_next_ + history_.size() - k) % history_.size()];
    if (s.filter->time_s() <= t_s) return plausible(checked(s.filter->estimate(t_s), s.last_accepted_s));
  }
  none.status = CameraEstimate::Status::kBeyondHistory;
  return none;
}

}  // namespace camstick::fusion
