#pragma once
/// Estimates the offset between image stamps and tracking stamps from a calibration
/// recording (the camera sees the target while the stick rotates): image stamp =
/// exposure time + offset_s. The camera's orientation from vision, R_W_C = R_W_B R_C_B^T,
/// and from tracking, R_W_C = R_W_H(stamp - offset) R_H_C, agree only at the true offset,
/// and their disagreement grows with the angular rate times the offset error. For each
/// candidate offset the two unknown rotations R_H_C and R_W_B are solved in closed form
/// (axis alignment of relative rotations, then alternating chordal means), and the
/// offset minimises the sum of squared rotation residuals: a grid over the search range,
/// then golden-section refinement. No hand-eye calibration is needed; the rotations found
/// are a by-product. Its standard error follows from the residual variance and the
/// curvature of the cost. Units: s, rad.
#include <Eigen/Core>

#include "core/fusion/options.h"
#include "core/io/tum.h"

namespace camstick::sync {

struct TimeOffsetOptions {
  double max_offset_s = 0.05;   ///< search range [-max, +max] (s)
  double grid_step_s = 5e-4;    ///< coarse grid step (s)
  double pair_spacing_s = 1.0;  ///< image pairs this far apart initialise R_H_C (s)
  /// Smooth the controller's orientation with the RTS smoother before interpolating it
  /// (zero-phase, so no timing bias; removes most of the tracker's noise).
  bool smooth_tracking = true;
  fusion::FusionOptions smoothing;  ///< options of that smoother
  void validate() const;            ///< InputError naming the field
};

struct TimeOffsetEstimate {
  double offset_s = 0.0;       ///< image stamp - exposure time (s)
  double std_s = 0.0;          ///< standard error of offset_s (s)
  long images_used = 0;        ///< images with tracking around their shifted stamps
  double residual_rms_rad = 0.0;  ///< rms rotation residual per axis at the optimum
  Eigen::Matrix3d R_H_C = Eigen::Matrix3d::Identity();  ///< by-product (hand-eye rotation)
  Eigen::Matrix3d R_W_B = Eigen::Matrix3d::Identity();  ///< by-product (target in the world)
};

/// The offset from the tracked controller poses T_W_H (one controller, increasing stamps)
/// and the target in the camera T_C_B at the image stamps. DegenerateInputError when fewer
/// than 20 images overlap the tracking or the motion has no rotation to align.
TimeOffsetEstimate estimate_time_offset(const Trajectory& T_W_H, const Trajectory& T_C_B,
                                        const TimeOffsetOptions& options = {});

}  // namespace camstick::sync
