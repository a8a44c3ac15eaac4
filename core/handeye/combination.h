#pragma once
/// The paper's combination of N single hand-eye results (Winkel et al. 2023, Sec. 3.4):
/// a Ceres least-squares problem over one pose (translation + Eigen quaternion on
/// ceres::ProductManifold<EuclideanManifold<3>, EigenQuaternionManifold>) with one
/// residual per result, all with the same uncertainty ("each result has compensated its
/// outliers already"). The residual of result k is [t - t_k (m); 2 vec(q_k^-1 q) (rad)];
/// translation and rotation decouple, so equal weights need no choice of a metre-radian
/// ratio. The covariance is the spread of the inputs about the result divided by N
/// (the covariance of a mean of N independent results), in the body frame of the result,
/// tangent order [rho (m); phi (rad)].
#include <optional>
#include <vector>

#include "core/geometry/types.h"

namespace camstick::handeye {

struct CombinedPose {
  Pose T = Pose::Identity();            ///< the combined pose (m)
  std::optional<Matrix6d> covariance;   ///< (m^2, rad^2); absent for a single input
  long count = 0;                       ///< number of inputs
  double translation_spread_m = 0.0;    ///< rms distance of the inputs from the result (m)
  double rotation_spread_rad = 0.0;     ///< rms angle of the inputs from the result (rad)
};

/// Combines the poses (at least one; InputError otherwise or for non-finite poses).
CombinedPose combine_poses(const std::vector<Pose>& poses);

}  // namespace camstick::handeye
