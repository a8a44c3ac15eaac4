#pragma once
/// vision/ of a dataset directory (docs/dataset_format.md): the target's pose T_C_B in every
/// image that showed it, with its covariance, and what the detection counted. One struct
/// with its one writer and its one reader: `camstick detect` writes it through
/// write_vision_files, the dataset module (dataset_io.h) reads and writes its poses through
/// the same functions. Poses in m, covariances of [rho (m); phi (rad)] of T_C_B * Exp(.).
///   vision/target_in_camera.tum             T_C_B per image with a pose (TUM)
///   vision/target_in_camera_covariance.csv  t_s and the 36 row-major entries of each
///                                           pose's covariance
///   vision/detection.yaml                   counts: images, detected, skipped by reason,
///                                           corner RMS statistics (px)
///   vision/target_refined.yaml              the refined target (core/vision/target_yaml.h)
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/types.h"
#include "core/io/tum.h"

namespace camstick::io {

/// What the detection counted (detection.yaml).
struct DetectionCounts {
  long images = 0, detected = 0;
  std::map<std::string, long> skipped;  ///< frames without a pose, by reason
  double corner_rms_px_mean = 0, corner_rms_px_median = 0, corner_rms_px_max = 0;
  bool target_refined = false;  ///< the poses are of the refined target (target_refined.yaml)
  struct Refinement {
    long images_used = 0;
    double rms_px_before = 0, rms_px_after = 0;
  };
  std::optional<Refinement> refinement;
};

struct VisionFiles {
  Trajectory target_in_camera;          ///< T_C_B per image with a pose
  std::string target_in_camera_header;  ///< the TUM file's header comment (who made the poses)
  /// Stamp (s) and covariance of each pose; empty when the source gives none (the
  /// simulator's oracle): then no covariance file.
  std::vector<std::pair<double, Matrix6d>> covariances;
  std::optional<DetectionCounts> detection;        ///< detection.yaml (detect's)
  std::optional<std::string> refined_target_yaml;  ///< target_refined.yaml text
};

/// The file names write_vision_files writes (relative to vision/), every one it may write.
const std::vector<std::string>& vision_file_names();

/// Writes the parts `files` holds into `vision_directory`, each file atomically.
void write_vision_files(const VisionFiles& files, const std::filesystem::path& vision_directory);

/// Reads vision/ (absent files: empty parts; InputError naming the file and line of a
/// malformed one). The header comment is not kept.
VisionFiles load_vision_files(const std::filesystem::path& vision_directory);

/// The covariance CSV text, and back.
std::string format_covariance_csv(const std::vector<std::pair<double, Matrix6d>>& covariances);
std::vector<std::pair<double, Matrix6d>> parse_covariance_csv(const std::string& text, const std::string& source_name);

}  // namespace camstick::io
