#pragma once
/// `camstick detect`: the target pose T_C_B in every image of a dataset directory
/// (images/images.csv and its PNGs, simulated or recorded alike). Writes
///   vision/target_in_camera.tum             T_C_B per image with a pose (TUM; m)
///   vision/target_in_camera_covariance.csv  t_s and the 36 row-major entries of each
///                                           pose's covariance ([rho (m); phi (rad)] of
///                                           T_C_B * Exp(.))
///   vision/detection.yaml                   counts: images, detected, skipped by reason,
///                                           corner RMS statistics
///   vision/target_refined.yaml              the refined target, when asked
/// Every frame without a pose is counted under its reason; none is dropped silently.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/camera/fisheye_camera.h"
#include "core/eval/statistics.h"
#include "core/vision/target_detector.h"
#include "core/vision/target_refinement.h"

namespace camstick::vision {

struct DatasetDetectionOptions {
  TargetDetectorOptions detection;
  bool refine_target = false;  ///< refine the markers' poses over the images first (target_refinement.h)
  TargetRefinementOptions refinement;
};

struct DatasetDetectionReport {
  long images = 0, detected = 0;
  std::map<std::string, long> skipped;  ///< frames without a pose, by reason
  Statistics corner_rms_px;             ///< over the frames with a pose
  std::optional<TargetRefinement> refinement;
};

/// Runs the pipeline over the images of the dataset `directory` and writes the files above
/// into `vision_directory` (the CLI passes the staging directory of the dataset's vision/
/// output set, core/io/output_set.h, so that they appear together). InputError for a
/// missing or unreadable image, an image whose size is not the camera's, a dataset
/// without images, or a target seen in none of them.
DatasetDetectionReport detect_dataset(const std::filesystem::path& directory, const TargetModel& target,
                                      const FisheyeCamera& camera, const DatasetDetectionOptions& options,
                                      const std::filesystem::path& vision_directory);

/// The covariance CSV text for stamped 6x6 covariances (io::format_covariance_csv).
std::string format_covariance_csv(const std::vector<std::pair<double, Matrix6d>>& covariances);

}  // namespace camstick::vision
