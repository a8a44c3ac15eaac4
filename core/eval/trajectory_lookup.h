#pragma once
/// Pose of a timestamped trajectory at an arbitrary time, by interpolation between the
/// two neighbouring samples (linear translation, slerp rotation). Used wherever two
/// streams with different stamps meet (controllers vs. images, controller vs. controller).
#include <optional>
#include <string>

#include "core/io/tum.h"

namespace camstick {

/// Why a lookup gave no pose.
enum class LookupFailure { kBeforeStart, kAfterEnd, kGapTooLarge };

std::string to_string(LookupFailure failure);

struct LookupResult {
  std::optional<Pose> pose;
  LookupFailure failure = LookupFailure::kGapTooLarge;  ///< meaningful when !pose
};

/// Pose at t_s (s) of `trajectory` (strictly increasing stamps). An exact stamp returns
/// that sample; otherwise the two neighbours must be at most `max_gap_s` apart.
LookupResult lookup_pose(const Trajectory& trajectory, double t_s, double max_gap_s);

}  // namespace camstick
