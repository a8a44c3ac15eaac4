#pragma once
/// Relative motion pairs of one controller for A X = X B, X = T_H_C: for samples i < j,
/// A = T_Hj_Hi = T_W_Hj^-1 T_W_Hi (the controller's motion, in its own frame) and
/// B = T_Cj_Ci = T_C_Bj T_C_Bi^-1 (the camera's motion, from the fixed target). Both
/// sides describe one rigid motion of the stick, so A X = X B holds exactly without
/// noise. OpenCV's calibrateHandEye forms the same pairs (every i < j).
///
/// Pairs whose controller rotation is below MotionCheckOptions::min_pair_rotation_deg
/// carry almost no information about the rotation of X and are dropped and counted;
/// then check_motion() rejects motions that cannot determine X (see degeneracy.h).
#include <string>
#include <vector>

#include "core/geometry/types.h"

namespace camstick::handeye {

struct MotionPair {
  Pose A = Pose::Identity();  ///< T_Hj_Hi (m)
  Pose B = Pose::Identity();  ///< T_Cj_Ci (m)
  int i = 0, j = 0;           ///< sample indices, i < j
};

/// Which pairs of samples become motion pairs.
enum class PairSelection {
  kAll,          ///< every i < j (as OpenCV and Tsai-Lenz do); n(n-1)/2 pairs
  kConsecutive,  ///< only (i, i+1); for long sample lists
};

struct MotionCheckOptions {
  PairSelection pair_selection = PairSelection::kAll;
  /// Fewest samples one calibration accepts (two pairs with non-parallel axes need 3).
  int min_samples = 3;
  /// Pairs rotating less than this are dropped (deg). The paper's noise is 0.1 deg per
  /// axis on each pose, so a 1 deg pair still has its axis to within about 10 deg.
  double min_pair_rotation_deg = 1.0;
  /// The largest rotation between two samples must reach this (deg).
  double min_rotation_deg = 5.0;
  /// The rotation axes must spread at least this much about a second axis (deg): the
  /// angle atan(sqrt(l2 / l1)) of the two largest eigenvalues of sum(a a^T) over the
  /// pairs' rotation vectors a (rad).
  double min_axis_spread_deg = 5.0;
  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// The pairs kept and what was dropped.
struct PairSet {
  std::vector<MotionPair> pairs;
  long small_rotation = 0;       ///< pairs dropped below min_pair_rotation_deg
  double max_rotation_rad = 0.0; ///< largest controller rotation of any pair (rad)
};

/// Validates the inputs (equal sizes; finite poses with orthonormal rotations:
/// InputError naming the sample) and forms the pairs, dropping small rotations. Does
/// not check for degeneracy.
PairSet make_motion_pairs(const std::vector<Pose>& T_W_H, const std::vector<Pose>& T_C_B,
                          const MotionCheckOptions& options);

}  // namespace camstick::handeye
