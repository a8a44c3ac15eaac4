#include "core/fusion/filter_driver.h"

namespace camstick::fusion {

FilterDriver::FilterDriver(PoseFilter& filter, const CameraMeasurementModel& model, const FusionOptions& options)
    : filter_(filter), model_(model), options_(options) {
  options_.validate();
}

PushResult FilterDriver::push(const PoseSample& sample) {
  ++counters_.received;
  PushResult result;
  result.rejection = check_content(sample);
  if (!result.rejection) result.rejection = order_.admit(sample.t_s, sample.device);
  if (result.rejection) {
    counters_.count(*result.rejection);
    return result;
  }
  const CameraMeasurement z = model_.convert(sample);
  const bool was_initialized = filter_.initialized();
  filter_.predict(z.t_s);
  if (was_initialized && !filter_.initialized()) ++counters_.divergences;
  result.outcome = filter_.update(z);
  switch (result.outcome.status) {
    case UpdateOutcome::Status::kNotUsed:
      ++counters_.not_used;
      return result;
    case UpdateOutcome::Status::kGated:
      if (!first_gated_s_) first_gated_s_ = z.t_s;
      if (z.t_s - *first_gated_s_ < options_.reinitialize_after_s) {
        result.rejection = Rejection::kOutlier;
        counters_.count(Rejection::kOutlier);
        return result;
      }
      filter_.reset();
      result.outcome = filter_.update(z);
      result.reinitialized = true;
      ++counters_.reinitializations;
      break;
    case UpdateOutcome::Status::kInitialized:
    case UpdateOutcome::Status::kAccepted:
      break;
  }
  ++counters_.accepted;
  last_accepted_s_ = z.t_s;
  first_gated_s_.reset();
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
