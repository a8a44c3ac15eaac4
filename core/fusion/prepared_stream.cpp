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
  long previous[2] = {-1, -1};
  samples_.reserve(stream.size());
  for (size_t k = 0; k < stream.size(); ++k) {
    const PoseSample& sample = stream[k];
    PreparedSample p;
    p.index = static_cast<long>(k);
    p.content = check_content(sample);
    if (!p.content) {
      p.z = model.convert(sample);
      if (!order.admit(sample.t_s, sample.device)) {
        long& last = previous[sample.device - 1];
        p.previous = last;
        if (last >= 0) {
          const PoseSample& before = stream[static_cast<size_t>(last)];
          p.continuous = continuous_with(before, own_or_default_covariance(before, default_covariance), sample,
                                         own_or_default_covariance(sample, default_covariance), options, threshold);
        }
        last = p.index;
      }
    }
    samples_.push_back(p);
  }
}

void PreparedStream::require_made_for(const Pose& T_H1_C, const Pose& T_H2_C, const FusionOptions& options) const {
  // (The ROS targets build this header as C++17: no defaulted operator== on the options.)
  static_assert(sizeof(ControllerNoise) == 5 * sizeof(double), "compare every field of ControllerNoise here");
  const ControllerNoise &a = options.controller_noise, &b = options_.controller_noise;
  const bool same = T_H1_C.matrix() == T_H_C_[0].matrix() && T_H2_C.matrix() == T_H_C_[1].matrix() &&
                    a.translation_sigma_m == b.translation_sigma_m && a.rotation_sigma_rad == b.rotation_sigma_rad &&
                    a.sample_covariance_scale == b.sample_covariance_scale &&
                    a.correlation_time_s == b.correlation_time_s && a.white_fraction == b.white_fraction &&
                    options.max_speed_m_s == options_.max_speed_m_s &&
                    options.max_angular_speed_rad_s == options_.max_angular_speed_rad_s &&
                    gate_threshold(options) == gate_threshold(options_);
  if (!same) {
    throw std::invalid_argument(
        "prepared stream: made for other hand-eye transforms, controller noise, speed limits or gate than the run's");
  }
}

}  // namespace camstick::fusion
