#pragma once
/// The pose T_C_B of the three-marker target from one image: all detected markers of the
/// target at once (never one marker at a time). The corners are undistorted through the
/// fisheye model and a single PnP over all of them (SQPnP; IPPE for one marker) gives the
/// start, which Gauss–Newton on the reprojection error in distorted pixels then refines.
/// The covariance is that of the fit, s^2 (J^T J)^-1, with J the Jacobian of the pixel
/// residuals with respect to the body-frame perturbation T_C_B * Exp([rho; phi]) (m, rad)
/// and s^2 the residual variance (floored by options.corner_sigma_floor_px).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "core/geometry/types.h"
#include "core/vision/marker_detector.h"
#include "core/vision/target_model.h"

namespace camstick::vision {

struct BoardPoseOptions {
  int min_markers = 2;        ///< fewer target markers in the image: frame skipped
  double max_rms_px = 1.0;    ///< larger RMS reprojection error after the fit: frame skipped (px)
  double corner_sigma_floor_px = 0.03;  ///< smallest corner noise the covariance assumes (px)
  /// When a marker's corners reproject worse than this (RMS, px), each marker is checked
  /// against the fit of the others: one that this fit predicts worse than this and four
  /// times worse than the fit's own RMS is dropped and the pose fitted again without it,
  /// while at least min_markers remain (a marker seen nearly edge-on can be detected with
  /// corners off by pixels). 0 disables the check.
  double marker_outlier_px = 0.5;
  /// A marker whose normal is turned further than this from the ray to it (deg) is seen
  /// nearly edge-on; its corners are unreliable, so it is dropped while at least
  /// min_markers remain.
  double max_marker_incidence_deg = 70.0;
  /// Pose-consistency gate: a pose whose own covariance (the fit's, below) has a
  /// principal standard deviation above these is rejected as "covariance_bound". The
  /// reprojection RMS alone does not catch a pose pulled off by one marker's biased
  /// corners (the joint fit spreads their error over all corners, e.g. 10.6 mm / 1.86
  /// deg off at 1.2 m and 45 deg with 0.44 px RMS); its covariance, scaled by that
  /// residual, does (4.8 mm / 0.36 deg there). The bounds are the accuracy a target
  /// pose must have to serve as a reference for a tracker of 1 mm / 0.1 deg.
  double max_translation_sigma_m = 1e-3;  ///< (m)
  double max_rotation_sigma_deg = 0.1;    ///< (deg)
  /// Throws InputError "<context>: board.<field> ..." for a value out of range.
  void validate(const std::string& context) const;
};

struct BoardPose {
  Pose T_C_B = Pose::Identity();
  Matrix6d covariance = Matrix6d::Zero();  ///< of [rho (m); phi (rad)] in T_C_B * Exp(.)
  double rms_px = 0.0;                     ///< RMS of the corner reprojection residuals (px)
  std::vector<int> marker_ids;             ///< target markers used
  std::vector<int> dropped_ids;            ///< target markers detected but dropped as outliers
};

/// A frame's outcome: the pose, or why there is none ("no_markers", "too_few_markers",
/// "pose_failed", "reprojection_error", "covariance_bound").
struct BoardPoseResult {
  std::optional<BoardPose> pose;
  std::string rejection;
};

/// The board pose from the markers detected in one image (markers not in the target are
/// ignored; a repeated id is used once).
BoardPoseResult estimate_board_pose(const std::vector<MarkerObservation>& observations, const TargetModel& target,
                                    const FisheyeCamera& camera, const BoardPoseOptions& options);

/// True when the largest standard deviations of the pose's translation and rotation
/// (square roots of the largest eigenvalues of the two 3x3 blocks of its covariance)
/// are within options.max_translation_sigma_m and max_rotation_sigma_deg.
bool within_covariance_bound(const BoardPose& pose, const BoardPoseOptions& options);

/// RMS distance (px) between observed corners and the projection of the target's
/// corners through T_C_B, over the target markers in `observations`.
double corner_rms_px(const std::vector<MarkerObservation>& observations, const TargetModel& target,
                     const FisheyeCamera& camera, const Pose& T_C_B);

}  // namespace camstick::vision
