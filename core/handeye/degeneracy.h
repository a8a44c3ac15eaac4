#pragma once
/// Degeneracy checks before a hand-eye solve. A X = X B determines X only when the
/// controller rotates about at least two non-parallel axes; a pure translation, too
/// little rotation, a rotation about one axis or too few samples leave a family of
/// solutions that a solver would pick from by noise. Each case is a DegenerateInputError
/// that says which motion is missing.
#include "core/handeye/motion_pairs.h"

namespace camstick::handeye {

/// What the motion offers, for messages and reports.
struct MotionSummary {
  long samples = 0;
  long pairs = 0;                 ///< pairs kept
  double max_rotation_rad = 0.0;  ///< largest pair rotation (rad)
  double axis_spread_rad = 0.0;   ///< atan(sqrt(l2 / l1)) of the rotation-vector scatter (rad)
  Eigen::Vector3d main_axis_H = Eigen::Vector3d::UnitZ();  ///< dominant rotation axis, in H
};

/// Summarises the kept pairs of `pairs` formed from `sample_count` samples.
MotionSummary summarize_motion(const PairSet& pairs, long sample_count);

/// Throws DegenerateInputError, checking in this order: too few samples, pure
/// translation (no pair above min_pair_rotation_deg), too little rotation (largest pair
/// below min_rotation_deg), rotation about one axis (spread below min_axis_spread_deg).
/// Returns the summary when the motion determines X.
MotionSummary check_motion(const PairSet& pairs, long sample_count, const MotionCheckOptions& options);

}  // namespace camstick::handeye
