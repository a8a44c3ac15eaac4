#include "core/fusion/sample_check.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace camstick::fusion {

const char* to_string(Rejection reason) {
  switch (reason) {
    case Rejection::kFlaggedInvalid: return "flagged_invalid";
    case Rejection::kUnknownDevice: return "unknown_device";
    case Rejection::kNonFinite: return "non_finite";
    case Rejection::kInvalidRotation: return "invalid_rotation";
    case Rejection::kBadCovariance: return "bad_covariance";
    case Rejection::kRepeatedTimestamp: return "repeated_timestamp";
    case Rejection::kOutOfOrder: return "out_of_order";
    case Rejection::kOutlier: return "outlier";
    case Rejection::kUnconfirmed: return "unconfirmed";
    case Rejection::kDiscontinuous: return "discontinuous";
  }
  return "unknown";
}

std::optional<Rejection> check_content(const PoseSample& s) {
  if (!s.valid) return Rejection::kFlaggedInvalid;
  if (s.device != 1 && s.device != 2) return Rejection::kUnknownDevice;
  if (!std::isfinite(s.t_s) || !s.T_W_H.matrix().allFinite()) return Rejection::kNonFinite;
  if (s.covariance && !s.covariance->allFinite()) return Rejection::kNonFinite;
  const Eigen::Matrix3d R = s.T_W_H.linear();
  // 1e-6 passes any quaternion normalised in single precision and catches a quaternion
  // whose norm is off by more than about 5e-7.
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0.0) {
    return Rejection::kInvalidRotation;
  }
  if (s.covariance) {
    const Matrix6d& C = *s.covariance;
    if (!C.isApprox(C.transpose(), 1e-9)) return Rejection::kBadCovariance;
    Eigen::LLT<Matrix6d> llt(C);
    if (llt.info() != Eigen::Success) return Rejection::kBadCovariance;
  }
  return std::nullopt;
}

long FusionCounters::total_rejected() const {
  long total = 0;
  for (long n : rejected) total += n;
  return total;
}

std::map<std::string, long> FusionCounters::rejected_by_reason() const {
  std::map<std::string, long> out;
  for (int i = 0; i < kRejectionCount; ++i) out[to_string(static_cast<Rejection>(i))] = rejected[i];
  return out;
}

std::optional<Rejection> OrderCheck::admit(double t_s, int device) {
  double& last = last_s_[device - 1];
  if (t_s == last) return Rejection::kRepeatedTimestamp;
  if (t_s < last || t_s < newest_s_) return Rejection::kOutOfOrder;
  last = t_s;
  newest_s_ = t_s;
  return std::nullopt;
}

}  // namespace camstick::fusion
