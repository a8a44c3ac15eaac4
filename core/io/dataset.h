#pragma once
/// The dataset directory of DESIGN.md, as every command reads it:
///   dataset.yaml                  metadata (scenario, seed, rates, stick, camera, noise, version)
///   tracking/controller_1.tum     measured T_W_H1 at the tracking rate
///   tracking/controller_2.tum     measured T_W_H2
///   vision/target_in_camera.tum   T_C_B per image in which the target was found
///   images/images.csv             image timestamps (s) and file names (PNG optional)
///   truth/                        simulation only: controller_1.tum, controller_2.tum,
///                                 camera.tum, camera_at_images.tum, handeye.yaml, target.yaml
/// Missing required files are InputErrors naming the path; optional parts are empty.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "core/io/tum.h"
#include "core/stream/pose_sample.h"

namespace camstick {

/// One image of the dataset: its timestamp (s) and file name relative to images/.
struct ImageStamp {
  double t_s = 0.0;
  std::string file;
};

/// The truth of a simulated dataset (absent for recordings).
struct DatasetTruth {
  Trajectory controller_1, controller_2, camera, camera_at_images;
  Pose T_H1_C = Pose::Identity(), T_H2_C = Pose::Identity(), T_W_B = Pose::Identity();
};

struct Dataset {
  std::filesystem::path directory;
  std::string metadata_yaml;  ///< dataset.yaml as text
  std::optional<FisheyeCamera> camera;  ///< intrinsics from dataset.yaml, when given
  double tracking_hz = 0.0;   ///< nominal rates from dataset.yaml (0 when not given)
  double camera_hz = 0.0;
  Trajectory controller_1, controller_2;  ///< measured T_W_H1, T_W_H2
  Trajectory target_in_camera;            ///< measured T_C_B
  std::vector<ImageStamp> images;
  std::optional<DatasetTruth> truth;

  /// Both controllers' samples merged in time order (device 1 first at equal stamps):
  /// the PoseStream that fusion consumes.
  std::vector<PoseSample> pose_stream() const;
};

namespace io {

/// Loads a dataset directory (InputError naming the missing or malformed file).
Dataset load_dataset(const std::filesystem::path& directory);
/// Parses images.csv text ("timestamp_s,file" header, one image a line, increasing stamps).
std::vector<ImageStamp> parse_images_csv(const std::string& text, const std::string& source_name);
std::string format_images_csv(const std::vector<ImageStamp>& images);

}  // namespace io
}  // namespace camstick
