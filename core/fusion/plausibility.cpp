#include "core/fusion/plausibility.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/errors.h"
#include "core/fusion/chi_square.h"
#include "core/fusion/sample_check.h"
#include "core/geometry/se3.h"

namespace camstick::fusion {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto middle = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}

void require_finite_bounded(const Pose& T_H_C, const std::string& key, const std::string& calibration_name) {
  if (!T_H_C.matrix().allFinite() || !se3::is_valid(T_H_C, 1e-6)) {
    throw InputError(fmt::format("{}: {} is not a finite rigid transform", calibration_name, key));
  }
  const double t = T_H_C.translation().lpNorm<Eigen::Infinity>();  // norm() overflows for 1e300
  if (t > kMaxHandEyeTranslationM) {
    throw InputError(fmt::format("{}: {} translation is {:.3g} m (expected at most {} m per axis: the "
                                 "controller-to-camera lever arm of a stick)",
                                 calibration_name, key, t, kMaxHandEyeTranslationM));
  }
}

}  // namespace

double gate_threshold(const FusionOptions& options) {
  return options.eskf.gate_probability >= 1.0 ? std::numeric_limits<double>::infinity()
                                              : chi_square_quantile(options.eskf.gate_probability, 6.0);
}

double agreement_mahalanobis2(const Pose& T_W_C_a, const Matrix6d& covariance_a, const Pose& T_W_C_b,
                              const Matrix6d& covariance_b) {
  const Vector6d xi = se3::log(T_W_C_a.inverse() * T_W_C_b);
  const Matrix6d S = covariance_a + covariance_b;
  if (!xi.allFinite() || !S.allFinite()) return std::numeric_limits<double>::infinity();
  // Two samples with the profile's diagonal covariance (the driver's continuity check on
  // every sample): LDLT of a diagonal S is D = diag(S) with L = I and its solve divides by
  // D, so this is the same number, bit for bit, without the factorisation. (LDLT drops a
  // pivot at or below the smallest normal double; such an S takes the general path.)
  if (S.isDiagonal(0.0) && (S.diagonal().array() > std::numeric_limits<double>::min()).all()) {
    const Vector6d solved = xi.cwiseQuotient(S.diagonal());  // evaluated: dot() then reduces the same way
    const double d2 = xi.dot(solved);
    return std::isfinite(d2) ? d2 : std::numeric_limits<double>::infinity();
  }
  const Eigen::LDLT<Matrix6d> ldlt(S);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return std::numeric_limits<double>::infinity();
  const double d2 = xi.dot(ldlt.solve(xi));
  return std::isfinite(d2) ? d2 : std::numeric_limits<double>::infinity();
}

bool continuous_with(const PoseSample& previous, const Matrix6d& covariance_previous, const PoseSample& sample,
                     const Matrix6d& covariance, const FusionOptions& options, double gate_threshold) {
  const double dt = sample.t_s - previous.t_s;
  Matrix6d allowance = Matrix6d::Zero();
  allowance.diagonal().head<3>().setConstant(std::pow(options.max_speed_m_s * dt, 2));
  allowance.diagonal().tail<3>().setConstant(std::pow(options.max_angular_speed_rad_s * dt, 2));
  return agreement_mahalanobis2(previous.T_W_H, covariance_previous + allowance, sample.T_W_H, covariance) <=
         gate_threshold;
}

void apply_validity_bounds(CameraEstimate& estimate, const FusionOptions& options) {
  if (!estimate.valid) return;
  const Matrix6d& P = estimate.covariance;
  bool ok = P.allFinite() && estimate.T_W_C.matrix().allFinite();
  for (int i = 0; ok && i < 3; ++i) {
    ok = P(i, i) >= 0.0 && std::sqrt(P(i, i)) <= options.max_position_sigma_m && P(i + 3, i + 3) >= 0.0 &&
         std::sqrt(P(i + 3, i + 3)) <= options.max_rotation_sigma_rad;
  }
  if (!ok) {
    estimate.valid = false;
    estimate.status = CameraEstimate::Status::kUncertain;
  }
}

CalibrationAgreement calibration_agreement(const std::vector<PoseSample>& stream, const Pose& T_H1_C,
                                           const Pose& T_H2_C, const FusionOptions& options) {
  const CameraMeasurementModel model(T_H1_C, T_H2_C, options.controller_noise);
  CalibrationAgreement out;
  std::vector<double> translation, rotation, d2s;
  std::optional<CameraMeasurement> latest[2];
  const double threshold = gate_threshold(options);
  for (const PoseSample& sample : stream) {
    if (sample.device != 1 && sample.device != 2) continue;
    if (check_content(sample)) continue;  // the driver counts these; they say nothing of the calibration
    const CameraMeasurement z = model.convert(sample);
    const auto& other = latest[2 - sample.device];
    if (other && std::abs(z.t_s - other->t_s) <= options.agreement_window_s) {
      const double d2 = agreement_mahalanobis2(other->T_W_C, other->covariance, z.T_W_C, z.covariance);
      const Vector6d xi = se3::log(other->T_W_C.inverse() * z.T_W_C);
      ++out.pairs;
      if (!(d2 <= threshold)) ++out.beyond_gate;
      translation.push_back((other->T_W_C.translation() - z.T_W_C.translation()).norm());
      rotation.push_back(xi.tail<3>().norm());
      d2s.push_back(d2);
    }
    latest[sample.device - 1] = z;
  }
  out.median_translation_m = median(translation);
  out.median_rotation_rad = median(rotation);
  out.median_mahalanobis2 = median(d2s);
  return out;
}

void check_calibration_against_data(const std::vector<PoseSample>& stream, const Pose& T_H1_C, const Pose& T_H2_C,
                                    const FusionOptions& options, const std::string& calibration_name,
                                    const std::string& data_name) {
  require_finite_bounded(T_H1_C, "T_H1_C", calibration_name);
  require_finite_bounded(T_H2_C, "T_H2_C", calibration_name);
  const CalibrationAgreement a = calibration_agreement(stream, T_H1_C, T_H2_C, options);
  // Fewer than 10 pairs cannot tell a bad calibration from bad luck.
  if (a.pairs >= 10 && 2 * a.beyond_gate > a.pairs) {
    throw InputError(fmt::format(
        "{}: does not fit {}: the camera poses through T_H1_C and T_H2_C differ by {:.1f} mm / {:.2f} deg (median "
        "over {} sample pairs, {} beyond the gate; expected agreement within the controllers' noise)",
        calibration_name, data_name, 1e3 * a.median_translation_m, a.median_rotation_rad * 180.0 / M_PI, a.pairs,
        a.beyond_gate));
  }
}

}  // namespace camstick::fusion
