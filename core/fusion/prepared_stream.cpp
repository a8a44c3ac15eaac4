#include "core/fusion/prepared_stream.h"

#include <stdexcept>

#include "core/fusion/plausibility.h"

namespace camstick::fusion {

PreparedStream::PreparedStream(const std::vector<PoseSample>& stream, const Pose& T_H1_C, const Pose& T_H2_C,
                               const FusionOptions& options)
    : stream_(stream), T_H_C_{T_H1_C, T_H2_C}, options_(options) {
  options_.validate();
  // The same checks, in the same order and with the same arithmetic, as FilterDriver::push.
  const CameraMeasurementModel model(T_H1_C, T_H2_C, options.controller_noise);
  const Matrix6d default_covariance = controller_covariance(options.controller_noise);
  const double threshold = gate_threshold(options);
  OrderCheck order;
  const PoseSample* previous[2] = {nullptr, nullptr};
  samples_.reserve(stream.size());
  for (const PoseSample& sample : stream) {
    PreparedSample p;
    p.content = check_content(sample);
    if (!p.content) {
      p.z = model.convert(sample);
      p.admitted = !order.admit(sample.t_s, sample.device);
    }
    if (p.admitted) {
      const PoseSample*& last = previous[sample.device - 1];
      if (last) {
        p.continuous = continuous_with(*last, last->covariance ? *last->covariance : default_covariance, sample,
                                       sample.covariance ? *sample.covariance : default_covariance, options,
                                       threshold);
      }
      last = &sample;
    }
    samples_.push_back(p);
  }
}

void PreparedStream::require_made_for(const Pose& T_H1_C, const Pose& T_H2_C, const FusionOptions& options) const {
  const ControllerNoise &a = options.controller_noise, &b = options_.controller_noise;
  const bool same = T_H1_C.matrix() == T_H_C_[0].matrix() && T_H2_C.matrix() == T_H_C_[1].matrix() &&
                    a.translation_sigma_m == b.translation_sigma_m && a.rotation_sigma_rad == b.rotation_sigma_rad &&
                    a.sample_covariance_scale == b.sample_covariance_scale &&
                    options.max_speed_m_s == options_.max_speed_m_s &&
                    options.max_angular_speed_rad_s == options_.max_angular_speed_rad_s &&
                    gate_threshold(options) == gate_threshold(options_);
  if (!same) {
    throw std::invalid_argument(
        "prepared stream: made for other hand-eye transforms, controller noise, speed limits or gate than the run's");
  }
}

}  // namespace camstick::fusion
