#include "core/eval/rigidity.h"

#include "core/stream/trajectory_lookup.h"
#include "core/geometry/so3.h"

namespace camstick {

RigiditySeries rigidity_series(const Trajectory& T_W_A, const Trajectory& T_W_B, double max_gap_s) {
  RigiditySeries series;
  for (const StampedPose& a : T_W_A) {
    const Lookup b = pose_at(T_W_B, a.t_s, max_gap_s);
    if (!b.ok()) {
      ++series.rejected[to_string(b.status)];
      continue;
    }
    const Pose T_A_B = a.pose.inverse() * b.T;
    series.t_s.push_back(a.t_s);
    series.distance_m.push_back(T_A_B.translation().norm());
    series.angle_rad.push_back(so3::angle(T_A_B.linear()));
  }
  return series;
}

RigidityStatistics rigidity_statistics(const RigiditySeries& series) {
  return {compute_statistics(series.distance_m), compute_statistics(series.angle_rad)};
}

}  // namespace camstick
