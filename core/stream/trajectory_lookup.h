#pragma once
/// The pose of a timestamped trajectory at an arbitrary time: the sample itself at an
/// exact stamp, otherwise linear translation and slerp between the samples just before
/// and just after (interpolate_decoupled), provided they are at most max_gap_s apart.
/// Used wherever two streams with different stamps meet (controllers and images,
/// controller and controller, truth and estimates).
#include <string>

#include "core/io/tum.h"

namespace camstick {

enum class LookupStatus {
  kOk,
  kMissing,    ///< t_s before the first or after the last sample
  kGap,        ///< the neighbours are more than max_gap_s apart
  kNonFinite,  ///< a neighbour has non-finite entries
};

/// "ok", "no_tracking", "tracking_gap", "non_finite": the reasons in rejection counts.
std::string to_string(LookupStatus status);

struct Lookup {
  LookupStatus status = LookupStatus::kMissing;
  Pose T = Pose::Identity();  ///< valid when status == kOk (m)
  /// Interpolation weight of the later neighbour (0 at an exact stamp). With independent
  /// noise on the two neighbours, the interpolated pose's noise variance is
  /// (1 - alpha)^2 + alpha^2 times one sample's, to first order.
  double alpha = 0.0;
  bool ok() const { return status == LookupStatus::kOk; }
};

/// Looks up `trajectory` (strictly increasing stamps, s) at t_s (s).
Lookup pose_at(const Trajectory& trajectory, double t_s, double max_gap_s);

}  // namespace camstick
