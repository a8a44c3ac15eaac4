#include "core/fusion/options.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"

namespace camstick::fusion {
namespace {

void require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (!ok) throw InputError(fmt::format("fusion option '{}' is {} (expected {})", field, value, rule));
}

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

void FusionOptions::validate() const {
  require(finite_positive(controller_noise.translation_sigma_m), "controller_noise.translation_sigma_m",
          controller_noise.translation_sigma_m, "> 0");
  require(finite_positive(controller_noise.rotation_sigma_rad), "controller_noise.rotation_sigma_rad",
          controller_noise.rotation_sigma_rad, "> 0");
  require(std::isfinite(controller_noise.correlation_time_s) && controller_noise.correlation_time_s >= 0.0,
          "controller_noise.correlation_time_s", controller_noise.correlation_time_s, ">= 0");
  require(std::isfinite(controller_noise.white_fraction) && controller_noise.white_fraction >= 0.0 &&
              controller_noise.white_fraction < 1.0,
          "controller_noise.white_fraction", controller_noise.white_fraction, "in [0, 1)");
  require(finite_positive(initial_sigma.velocity_m_s), "initial_sigma.velocity_m_s", initial_sigma.velocity_m_s,
          "> 0");
  require(finite_positive(initial_sigma.angular_velocity_rad_s), "initial_sigma.angular_velocity_rad_s",
          initial_sigma.angular_velocity_rad_s, "> 0");
  require(finite_positive(initial_sigma.acceleration_m_s2), "initial_sigma.acceleration_m_s2",
          initial_sigma.acceleration_m_s2, "> 0");
  require(finite_positive(timeout_s), "timeout_s", timeout_s, "> 0");
  require(finite_positive(reinitialize_after_s), "reinitialize_after_s", reinitialize_after_s, "> 0");
  require(std::isfinite(average_max_skew_s) && average_max_skew_s >= 0.0, "average_max_skew_s",
          average_max_skew_s, ">= 0");
  require(finite_positive(max_position_sigma_m), "max_position_sigma_m", max_position_sigma_m, "> 0");
  require(finite_positive(max_rotation_sigma_rad), "max_rotation_sigma_rad", max_rotation_sigma_rad, "> 0");
  require(std::isfinite(agreement_window_s) && agreement_window_s >= 0.0, "agreement_window_s", agreement_window_s,
          ">= 0");
  require(finite_positive(max_speed_m_s), "max_speed_m_s", max_speed_m_s, "> 0");
  require(finite_positive(max_angular_speed_rad_s), "max_angular_speed_rad_s", max_angular_speed_rad_s, "> 0");
  require(history_size >= 0 && history_size <= 1000000, "history_size", static_cast<double>(history_size),
          "0..1000000");
  require(smoother_segment_stamps >= 0 && smoother_segment_stamps <= 1000000000, "smoother_segment_stamps",
          static_cast<double>(smoother_segment_stamps), "0..1000000000");
  require(finite_positive(paper_ukf.alpha) && paper_ukf.alpha <= 1.0, "paper_ukf.alpha", paper_ukf.alpha,
          "in (0, 1]");
  require(std::isfinite(paper_ukf.beta) && paper_ukf.beta >= 0.0, "paper_ukf.beta", paper_ukf.beta, ">= 0");
  // n + lambda = alpha^2 (n + kappa) must be positive for the sigma points to exist.
  require(std::isfinite(paper_ukf.kappa) && paper_ukf.kappa > -15.0, "paper_ukf.kappa", paper_ukf.kappa,
          "> -15 (n + kappa > 0 for the 15-D state)");
  for (size_t i = 0; i < paper_ukf.process_noise_per_s.size(); ++i) {
    require(std::isfinite(paper_ukf.process_noise_per_s[i]) && paper_ukf.process_noise_per_s[i] >= 0.0,
            fmt::format("paper_ukf.process_noise_per_s[{}]", i), paper_ukf.process_noise_per_s[i], ">= 0");
  }
  require(finite_positive(eskf.jerk_psd_m2_s5), "eskf.jerk_psd_m2_s5", eskf.jerk_psd_m2_s5, "> 0");
  require(finite_positive(eskf.angular_acceleration_psd_rad2_s3), "eskf.angular_acceleration_psd_rad2_s3",
          eskf.angular_acceleration_psd_rad2_s3, "> 0");
  require(eskf.gate_probability > 0.0 && eskf.gate_probability <= 1.0, "eskf.gate_probability",
          eskf.gate_probability, "in (0, 1]");
}

void require_correlated_error_model(const FusionOptions& options, const std::string& filter,
                                    const std::string& white_filter) {
  if (!(options.controller_noise.correlation_time_s > 0.0)) {
    throw InputError(fmt::format(
        "filter {}: fusion: controller_noise: correlation_time_s must be > 0 (the correlation time of the "
        "tracker's error, s); for a tracker with white noise use {}",
        filter, white_filter));
  }
  if (options.controller_noise.sample_covariance_scale != 1.0) {
    throw InputError(fmt::format(
        "filter {}: fusion: controller_noise: sample_covariance_scale must be 1 (it stands in for the "
        "correlation of the tracker's error, which {} models itself: counted twice otherwise)",
        filter, filter));
  }
}

}  // namespace camstick::fusion
