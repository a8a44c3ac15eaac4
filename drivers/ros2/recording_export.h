#pragma once
/// `camstick export DATASET --mcap OUT.mcap | --rosbag2 DIR`: a dataset as a ROS 2
/// recording that Foxglove and `ros2 bag play` open as it is (each channel with its full
/// message definition, message_definitions.h), and that `camstick import` turns back into
/// the same dataset (stamps to the ns, poses to 1e-9):
///
///   /camstick/dataset (std_msgs/msg/String): dataset.yaml and the time origin
///     (drivers/ros1/carried_dataset.h), first;
///   /tf (tf2_msgs/msg/TFMessage): world -> controller_1, world -> controller_2 per sample,
///     world -> camera at the fused poses;
///   /camstick/controller_1/pose, _2/pose (geometry_msgs/msg/PoseStamped): the same samples;
///   /controller_1/imu, /controller_2/imu, /camera/imu (sensor_msgs/msg/Imu):
///     tracking/imu_<d>.csv (frames controller_1, controller_2, camera);
///   /camera/camera_info (sensor_msgs/msg/CameraInfo): at each image stamp, the intrinsics
///     (equidistant), or zeros when the dataset has none;
///   /camera/image_raw/compressed (sensor_msgs/msg/CompressedImage): each image's PNG, byte
///     for byte (format "png");
///   /camstick/image_file (std_msgs/msg/String): each image's file name, just before it;
///   /camstick/camera_pose (geometry_msgs/msg/PoseWithCovarianceStamped): the valid rows of
///     fused/groundtruth_per_image.csv, T_world_camera with its covariance.
/// docs/ros2_recordings.md shows the same as a table.
///
/// Header stamps and log times are time_origin_ns + round(t_s * 1e9) (the origin 1 s when
/// the dataset has none, as ROS time 0 means "not set"); messages are written in log-time
/// order, so that an MCAP's chunks follow each other in time and a reader holds one.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/fusion/groundtruth_csv.h"
#include "core/io/dataset.h"
#include "drivers/ros2/message_stream.h"

namespace camstick::ros2 {

/// What the dataset adds besides its own directory: camstick fuse's results.
struct FusedOutputs {
  Trajectory camera;                              ///< fused/camera.tum, T_W_C (empty: none)
  std::vector<fusion::GroundTruthRow> per_image;  ///< fused/groundtruth_per_image.csv (empty: none)
};

struct RecordingExportSummary {
  std::map<std::string, long> messages;  ///< by topic
  long images_with_pixels = 0;
  std::int64_t time_origin_ns = 0;
};

/// Writes `dataset` (and `fused`) into `writer` and closes it. InputError for a stamp
/// before the ROS time origin, an image file that is not a PNG or JPEG. `progress` (when
/// set) is called now and then with the fraction written.
RecordingExportSummary export_recording(const Dataset& dataset, const FusedOutputs& fused, BagWriter& writer,
                                        const std::function<void(double)>& progress = {});

/// Writes OUT.mcap (zstd chunks) beside its target and renames it into place when whole.
RecordingExportSummary export_mcap(const Dataset& dataset, const FusedOutputs& fused,
                                   const std::filesystem::path& out_mcap,
                                   const std::function<void(double)>& progress = {});

/// Writes the rosbag2 directory (sqlite3 storage, metadata.yaml) as one output set of
/// `command`, replacing only an earlier set of its kind (core/io/output_set.h).
RecordingExportSummary export_rosbag2(const Dataset& dataset, const FusedOutputs& fused,
                                      const std::filesystem::path& out_dir, const std::string& command,
                                      const std::function<void(double)>& progress = {});

/// True when `path` is an MCAP file that camstick's export wrote (its first message, or its
/// summary, is on /camstick/dataset): the one kind of existing file --mcap may replace.
bool is_exported_mcap(const std::filesystem::path& path);

/// fused/camera.tum and fused/groundtruth_per_image.csv of the dataset when present
/// (`camera_tum` instead of fused/camera.tum when given).
FusedOutputs read_fused_outputs(const Dataset& dataset, const std::filesystem::path& camera_tum = {});

}  // namespace camstick::ros2
