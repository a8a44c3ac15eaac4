#pragma once
/// Operations on sets and pairs of poses: interpolation, weighted means and the error
/// between two poses as (translation norm in m, rotation angle in rad).
#include <vector>

#include "core/geometry/types.h"

namespace camstick {

/// Interpolates between T_W_A (alpha = 0) and T_W_B (alpha = 1) along the SE(3)
/// geodesic of the body-frame difference: T_W_A * exp(alpha * log(T_W_A^-1 T_W_B)).
/// Note this couples translation and rotation (a screw motion); use
/// interpolate_decoupled for independent linear translation and slerp.
Pose interpolate(const Pose& T_W_A, const Pose& T_W_B, double alpha);

/// Linear interpolation of the translation and slerp of the rotation; what tracking
/// streams sampled at 250 Hz need between neighbouring samples.
Pose interpolate_decoupled(const Pose& T_W_A, const Pose& T_W_B, double alpha);

/// Weighted mean on SE(3) by Gauss–Newton on the body-frame residuals
/// log(mean^-1 T_i), starting from the first pose. Weights must be >= 0 with a
/// positive sum; throws InputError otherwise. Converges for poses within a
/// hemisphere of rotations (well within the noise of any tracker).
Pose weighted_mean(const std::vector<Pose>& poses, const std::vector<double>& weights);

/// Unweighted mean, as weighted_mean with equal weights.
Pose mean(const std::vector<Pose>& poses);

/// Error between two poses: the norm of the translation of T_a^-1 T_b (m) and the
/// rotation angle of R_a^T R_b (rad, in [0, pi]).
struct PoseError {
  double translation_m = 0.0;
  double rotation_rad = 0.0;
};

/// Error of `estimate` against `reference`, in the frame of the reference:
/// translation = |t_est - t_ref| (m), rotation = angle(R_ref^T R_est) (rad).
PoseError pose_error(const Pose& reference, const Pose& estimate);

}  // namespace camstick
