#include "core/stream/trajectory_lookup.h"

#include <algorithm>

#include "core/geometry/pose_ops.h"

namespace camstick {

std::string to_string(LookupStatus status) {
  switch (status) {
    case LookupStatus::kOk: return "ok";
    case LookupStatus::kMissing: return "no_tracking";
    case LookupStatus::kGap: return "tracking_gap";
    case LookupStatus::kNonFinite: return "non_finite";
  }
  return "unknown";
}

Lookup pose_at(const Trajectory& trajectory, double t_s, double max_gap_s) {
  const auto finite = [](const Pose& T) { return T.matrix().allFinite(); };
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), t_s,
                                      [](const StampedPose& s, double t) { return s.t_s < t; });
  if (after != trajectory.end() && after->t_s == t_s) {
    return {finite(after->pose) ? LookupStatus::kOk : LookupStatus::kNonFinite, after->pose, 0.0};
  }
  if (after == trajectory.begin() || after == trajectory.end()) return {LookupStatus::kMissing, Pose::Identity(), 0.0};
  const StampedPose& before = *(after - 1);
  if (after->t_s - before.t_s > max_gap_s) return {LookupStatus::kGap, Pose::Identity(), 0.0};
  if (!finite(before.pose) || !finite(after->pose)) return {LookupStatus::kNonFinite, Pose::Identity(), 0.0};
  const double alpha = (t_s - before.t_s) / (after->t_s - before.t_s);
  return {LookupStatus::kOk, interpolate_decoupled(before.pose, after->pose, alpha), alpha};
}

}  // namespace camstick
