#include "core/eval/trajectory_lookup.h"

#include <algorithm>

#include "core/geometry/pose_ops.h"

namespace camstick {

std::string to_string(LookupFailure failure) {
  switch (failure) {
    case LookupFailure::kBeforeStart: return "before_tracking_start";
    case LookupFailure::kAfterEnd: return "after_tracking_end";
    case LookupFailure::kGapTooLarge: return "tracking_gap";
  }
  return "unknown";
}

LookupResult lookup_pose(const Trajectory& trajectory, double t_s, double max_gap_s) {
  LookupResult result;
  if (trajectory.empty() || t_s < trajectory.front().t_s) {
    result.failure = LookupFailure::kBeforeStart;
    return result;
  }
  if (t_s > trajectory.back().t_s) {
    result.failure = LookupFailure::kAfterEnd;
    return result;
  }
  const auto upper = std::lower_bound(trajectory.begin(), trajectory.end(), t_s,
                                      [](const StampedPose& s, double t) { return s.t_s < t; });
  if (upper->t_s == t_s) {
    result.pose = upper->pose;
    return result;
  }
  const auto lower = upper - 1;
  if (upper->t_s - lower->t_s > max_gap_s) {
    result.failure = LookupFailure::kGapTooLarge;
    return result;
  }
  const double alpha = (t_s - lower->t_s) / (upper->t_s - lower->t_s);
  result.pose = interpolate_decoupled(lower->pose, upper->pose, alpha);
  return result;
}

}  // namespace camstick
