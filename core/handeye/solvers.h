#pragma once
/// The closed-form solvers of A X = X B for one controller, X = T_H_C (m), from motion
/// pairs (see motion_pairs.h). Each is written here from its paper:
/// - Tsai and Lenz (1989): the rotation from the modified Rodrigues vectors
///   2 sin(theta/2) n of A and B by linear least squares, then the translation;
/// - Park and Martin (1994): the rotation as the orthogonal polar factor of
///   M = sum(log(R_B) log(R_A)^T), then the translation;
/// - Daniilidis (1999): rotation and translation together from the null space of the
///   stacked dual-quaternion equations.
/// Tsai-Lenz and Park-Martin share the translation step: the least-squares solution of
/// (R_A - I) t_X = R_X t_B - t_A over all pairs. Inputs must come from
/// make_motion_pairs and pass check_motion; the solvers do not re-check.
#include <vector>

#include "core/handeye/motion_pairs.h"

namespace camstick::handeye {

Pose solve_tsai_lenz(const std::vector<MotionPair>& pairs);
Pose solve_park_martin(const std::vector<MotionPair>& pairs);
Pose solve_daniilidis(const std::vector<MotionPair>& pairs);

/// The translation of X (m) given its rotation R_H_C, by linear least squares.
Eigen::Vector3d solve_translation(const std::vector<MotionPair>& pairs, const Eigen::Matrix3d& R_H_C);

}  // namespace camstick::handeye
