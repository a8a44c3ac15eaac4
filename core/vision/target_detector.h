#pragma once
/// The per-image target pipeline: ArUco detection, corner refinement on the marker
/// edges (exact for the fisheye model), and the joint board pose of all detected target
/// markers with its covariance. One object per target and camera; detect() is const and
/// may run on several threads at once.
#include <memory>
#include <string>
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "core/vision/board_pose.h"
#include "core/vision/edge_refinement.h"
#include "core/vision/gray_image.h"
#include "core/vision/marker_detector.h"
#include "core/vision/target_model.h"

namespace camstick::vision {

struct TargetDetectorOptions {
  DetectorOptions detector;
  EdgeRefinementOptions edges;
  BoardPoseOptions board;
  /// Throws InputError naming the field.
  void validate(const std::string& context) const;
};

struct FrameDetection {
  std::vector<MarkerObservation> markers;  ///< target markers, corners refined (px)
  BoardPoseResult board;                   ///< the pose, or the reason there is none
};

class TargetDetector {
 public:
  /// Validates the target, camera and options (InputError).
  TargetDetector(const TargetModel& target, const FisheyeCamera& camera, const TargetDetectorOptions& options = {});

  /// Throws InputError when the image size differs from the camera's (naming `source`).
  FrameDetection detect(const GrayImage& image, const std::string& source = "image") const;

  const TargetModel& target() const { return target_; }
  const FisheyeCamera& camera() const { return camera_; }
  const TargetDetectorOptions& options() const { return options_; }

 private:
  TargetModel target_;
  FisheyeCamera camera_;
  TargetDetectorOptions options_;
  MarkerDetector detector_;
  int cells_ = 6;
};

}  // namespace camstick::vision
