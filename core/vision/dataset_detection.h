#pragma once
/// `camstick detect`: the target pose T_C_B in every image of a dataset (its images and
/// their PNGs, simulated or recorded alike), as the contents of vision/
/// (core/io/vision_files.h, which writes them): the poses, their covariances, the counts
/// and, when asked, the refined target. Every frame without a pose is counted under its
/// reason; none is dropped silently.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/camera/fisheye_camera.h"
#include "core/eval/statistics.h"
#include "core/io/dataset.h"
#include "core/io/vision_files.h"
#include "core/vision/target_detector.h"
#include "core/vision/target_refinement.h"

namespace camstick::vision {

struct DatasetDetectionOptions {
  TargetDetectorOptions detection;
  bool refine_target = false;  ///< refine the markers' poses over the images first (target_refinement.h)
  TargetRefinementOptions refinement;
};

struct DatasetDetectionReport {
  io::VisionFiles files;  ///< what vision/ holds after the detection
  long images = 0, detected = 0;
  std::map<std::string, long> skipped;  ///< frames without a pose, by reason
  Statistics corner_rms_px;             ///< over the frames with a pose
  std::optional<TargetRefinement> refinement;
};

/// Runs the pipeline over the images of `dataset` (its images/ PNGs). InputError for a
/// missing or unreadable image, an image whose size is not the camera's, a dataset
/// without images, or a target seen in none of them.
DatasetDetectionReport detect_dataset(const Dataset& dataset, const TargetModel& target, const FisheyeCamera& camera,
                                      const DatasetDetectionOptions& options);

}  // namespace camstick::vision
