#pragma once
/// The checks that make a fused pose trustworthy, shared by every filter:
/// - agreement of two camera measurements (from controller 1 and 2, or a measurement and
///   a filter's prediction): the squared Mahalanobis distance of their body-frame
///   difference under the sum of their covariances, against the chi-square(6) gate;
/// - the calibration against the data, before fusing: over every pair of samples of the
///   two controllers at (nearly) the same stamp, the camera poses through T_H1_C and
///   T_H2_C must agree as their covariances allow — more than half of the pairs beyond the
///   gate means the calibration (or the noise model) does not fit the data;
/// - the validity bound of an estimate: finite covariance, per-axis standard deviation
///   at most FusionOptions::max_position_sigma_m / max_rotation_sigma_rad.
/// Units: m, rad, s; covariances of body-frame [rho (m); phi (rad)].
#include <string>
#include <vector>

#include "core/fusion/camera_measurement.h"
#include "core/fusion/filter.h"
#include "core/fusion/options.h"
#include "core/stream/pose_sample.h"

namespace camstick::fusion {

/// The gate of FusionOptions::eskf.gate_probability (used by every filter): the
/// chi-square(6) quantile, +infinity when the probability is 1 (gating disabled).
double gate_threshold(const FusionOptions& options);

/// Squared Mahalanobis distance between two camera poses with their covariances (the
/// body-frame difference log(T_a^-1 T_b) under cov_a + cov_b); +infinity when not finite.
double agreement_mahalanobis2(const Pose& T_W_C_a, const Matrix6d& covariance_a, const Pose& T_W_C_b,
                              const Matrix6d& covariance_b);

/// The covariance a sample carries, or `default_covariance` (the profile's) when none.
inline const Matrix6d& own_or_default_covariance(const PoseSample& sample, const Matrix6d& default_covariance) {
  return sample.covariance ? *sample.covariance : default_covariance;
}

/// Whether `sample` is continuous with `previous`, the same controller's previous
/// admitted sample: their poses agree within `gate_threshold` under the sum of their
/// covariances (body frame, each its own or the profile's) plus the motion that
/// options.max_speed_m_s and max_angular_speed_rad_s allow in the time between them, so
/// that a tracker's jump is refused whatever a filter's covariance. `sample` is later.
bool continuous_with(const PoseSample& previous, const Matrix6d& covariance_previous, const PoseSample& sample,
                     const Matrix6d& covariance, const FusionOptions& options, double gate_threshold);

/// Marks `estimate` invalid (status kUncertain) when its covariance is not finite or a
/// per-axis standard deviation exceeds the bounds of `options`; otherwise unchanged.
void apply_validity_bounds(CameraEstimate& estimate, const FusionOptions& options);

struct CalibrationAgreement {
  long pairs = 0;             ///< sample pairs of both controllers within the agreement window
  long beyond_gate = 0;       ///< of them, disagreeing beyond the gate
  double median_translation_m = 0.0;  ///< median |t_1 - t_2| of the two camera poses (m)
  double median_rotation_rad = 0.0;   ///< median rotation angle between them (rad)
  double median_mahalanobis2 = 0.0;
};

/// The agreement of the camera poses of both controllers over `stream` (arrival order),
/// pairing each sample with the other controller's latest within options.agreement_window_s.
CalibrationAgreement calibration_agreement(const std::vector<PoseSample>& stream, const Pose& T_H1_C,
                                           const Pose& T_H2_C, const FusionOptions& options);

/// Throws InputError naming `calibration_name` when the calibration is not plausible:
/// non-finite, a hand-eye translation beyond 10 m (a stick is about 1 m), or (with at
/// least 10 pairs) more than half of the pairs beyond the gate.
void check_calibration_against_data(const std::vector<PoseSample>& stream, const Pose& T_H1_C, const Pose& T_H2_C,
                                    const FusionOptions& options, const std::string& calibration_name,
                                    const std::string& data_name);

/// Largest hand-eye translation accepted (m).
inline constexpr double kMaxHandEyeTranslationM = 10.0;

}  // namespace camstick::fusion
