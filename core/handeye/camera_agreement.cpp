#include "core/handeye/camera_agreement.h"

#include "core/geometry/so3.h"
#include "core/stream/trajectory_lookup.h"

namespace camstick::handeye {

CameraAgreement camera_agreement(const Trajectory& controller_1, const Trajectory& controller_2, const Pose& X_1,
                                 const Pose& X_2, double max_gap_s) {
  CameraAgreement out;
  for (const StampedPose& s : controller_1) {
    const Lookup h2 = pose_at(controller_2, s.t_s, max_gap_s);
    if (h2.status != LookupStatus::kOk || !s.pose.matrix().allFinite()) {
      ++out.unmatched;
      continue;
    }
    const Pose T_C1_C2 = (s.pose * X_1).inverse() * (h2.T * X_2);
    out.t_s.push_back(s.t_s);
    out.translation_m.push_back(T_C1_C2.translation().norm());
    out.rotation_rad.push_back(so3::angle(T_C1_C2.linear()));
  }
  out.translation = compute_statistics(out.translation_m);
  out.rotation = compute_statistics(out.rotation_rad);
  return out;
}

}  // namespace camstick::handeye
