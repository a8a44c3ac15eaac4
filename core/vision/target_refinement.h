#pragma once
/// The paper's refinement of the three markers' relative poses by least squares over
/// many images (Ceres), so that a target built slightly off its drawing is measured,
/// not assumed. Unknowns: T_C_B of every image and T_B_M of every marker but the
/// reference one, which stays at its drawn pose and so fixes the frame B (the markers'
/// known size fixes the scale). Cost: the squared corner reprojection errors in distorted
/// pixels of all markers in all images that see at least two markers (only those couple
/// the markers). The covariance of each refined T_B_M is that of the fit,
/// s^2 (J^T J)^-1 marginalised, in the body-frame perturbation T_B_M * Exp([rho; phi]).
#include <map>
#include <string>
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "core/geometry/types.h"
#include "core/vision/marker_detector.h"
#include "core/vision/target_model.h"

namespace camstick::vision {

struct TargetRefinementOptions {
  int reference_marker = -1;  ///< id of the marker held at its drawn pose; -1 = the first listed
  int max_images = 300;       ///< at most this many images, evenly spread over the input
  int min_images = 5;         ///< fewer usable images: DegenerateInputError
  /// Throws InputError "<context>: refinement.<field> ..." for a value out of range.
  void validate(const std::string& context) const;
};

/// One image's refined marker corners and a starting T_C_B (e.g. the board pose).
struct RefinementImage {
  std::vector<MarkerObservation> markers;
  Pose T_C_B = Pose::Identity();
};

struct TargetRefinement {
  TargetModel target;  ///< the input model with the refined T_B_M of every marker
  std::map<int, Matrix6d> covariance;  ///< per marker id (zero for the reference), m and rad
  int images_used = 0;
  double rms_px_before = 0.0;  ///< corner RMS with the drawn target and the starting poses
  double rms_px_after = 0.0;
};

/// Refines `target` from the images; throws DegenerateInputError when fewer than
/// options.min_images images show two or more of its markers.
TargetRefinement refine_target(const std::vector<RefinementImage>& images, const TargetModel& target,
                               const FisheyeCamera& camera, const TargetRefinementOptions& options = {});

}  // namespace camstick::vision
