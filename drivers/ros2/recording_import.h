#pragma once
/// `camstick import` of a ROS 2 recording: an MCAP file, a rosbag2 sqlite3 .db3 or a
/// rosbag2 directory (split bags included; message_stream.h opens each), streamed into one
/// dataset directory (docs/dataset_format.md), written as one output set.
///
/// What becomes what:
///   - controllers: from tf, each tracker's pose in `world_frame` composed along the tree
///     of /tf and /tf_static at its own samples' stamps (drivers/tf/tf_tracker_stream.h,
///     the composition the ROS 1 import uses), or from PoseStamped /
///     PoseWithCovarianceStamped / TransformStamped topics (`controller_topics`) ->
///     tracking/controller_1.tum, controller_2.tum;
///   - IMUs: sensor_msgs/msg/Imu (ImuSource: a topic, optionally only the messages of one
///     header.frame_id, as libsurvive_ros2 puts every device's IMU on one topic) ->
///     tracking/imu_<d>.csv;
///   - the camera: Image, CompressedImage or CameraInfo header stamps are the image times
///     (images/images.csv), images become PNGs (image_files.h); CameraInfo gives the
///     intrinsics when they are a model camstick has (message_checks.h camera_from_msg);
///   - a camstick export's /camstick/dataset (drivers/ros1/carried_dataset.h) gives back
///     dataset.yaml and the time origin, and /camstick/image_file the image file names, so
///     that export -> import is exact.
/// Header stamps are the sample times (never the receive time). Every decoded value is
/// checked (message_checks.h) and every refused sample counted by topic and reason.
///
/// Memory does not grow with the recording: messages are read one at a time, the tf
/// composition holds its window, each stream is reordered within a window
/// (import_sinks.h) and written as it goes into the output set's staging directory.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/fisheye_camera.h"

namespace camstick::ros2 {

/// One IMU to import: the sensor_msgs/msg/Imu messages on `topic` whose header.frame_id is
/// `frame_id` (any when empty), as device `device` (1, 2: the controllers; 0: the camera).
/// Their values are taken in the frame they are published in (the dataset's IMU frame of
/// device d is H_d: a recording's IMU frame is not rotated into it). A `required` topic
/// must be in the recording (one the user named); a preset's is imported when present,
/// since a driver's IMU topic is often not recorded (libsurvive_ros2's launch file
/// records /tf and /tf_static only).
struct ImuSource {
  int device = 1;
  std::string topic;
  std::string frame_id;
  bool required = true;
};

struct RecordingImportOptions {
  std::string world_frame = "world";
  std::array<std::string, 2> tracker_frames = {"controller_1", "controller_2"};
  /// When set, the controllers come from these topics instead of tf.
  std::optional<std::array<std::string, 2>> controller_topics;
  /// When unset: /controller_1/imu, /controller_2/imu and /camera/imu, those the recording
  /// has (camstick's export). Each named topic must exist.
  std::optional<std::vector<ImuSource>> imus;
  /// Image, CompressedImage or CameraInfo topic; empty: the first the recording has of
  /// /camera/image_raw/compressed, /camera/image_raw, /camera/camera_info (else no images).
  std::string camera_topic;
  /// CameraInfo for the intrinsics; empty: /camera/camera_info when present.
  std::string camera_info_topic;
  /// The largest incidence angle of the lens (deg), which CameraInfo does not store.
  double max_incidence_deg = 90.0;
  /// The tf composition's window and each stream's reordering window (ns).
  std::int64_t window_ns = 10'000'000'000;
  /// Called now and then with the fraction of the recording read (0..1; < 0 unknown).
  std::function<void(double fraction)> progress;
};

struct RecordingImportSummary {
  std::string storage;  ///< "MCAP", "rosbag2 sqlite3", "rosbag2 directory of N files"
  std::int64_t time_origin_ns = 0;
  bool carried_dataset = false;  ///< a camstick export: dataset.yaml came from it
  std::array<long, 2> samples{};
  std::array<long, 2> out_of_order{};  ///< refused: stamp not after the previous
  std::map<int, long> imu_samples;     ///< by device
  std::map<int, long> imu_out_of_order;
  std::map<int, std::string> imu_topics;  ///< "TOPIC [frame F]" by device
  /// The IMUs asked for that gave no sample ("TOPIC [frame F]" by device).
  std::map<int, std::string> imus_without_samples;
  long images = 0, images_written = 0, images_out_of_order = 0;
  std::string camera_topic, camera_info_topic;
  std::string intrinsics;  ///< where the camera intrinsics came from ("" none)
  /// Samples refused for their values, by "topic [what]: reason" (message_checks.h reasons).
  std::map<std::string, long> refused;
  std::map<std::string, long> other_messages;              ///< messages of topics not used, by "topic [type]"
  std::array<std::map<std::string, long>, 2> tf_rejected;  ///< TfTrackerStream::rejected
  std::array<std::string, 2> tf_paths;
  std::map<std::string, long> tf_ignored;
  std::uint64_t messages = 0;    ///< read
  std::uint64_t bytes_lost = 0;  ///< at the end of a cut file
  std::vector<std::string> warnings;
};

/// Imports `recording` into the dataset directory `out_dir`, one output set of `command`
/// (its kind is the set's) whose inputs are the recording and `other_inputs` (a camera
/// file), checked before anything is read. `camera` (with `camera_source` naming it)
/// sets the intrinsics instead of CameraInfo. InputError (nothing written) for damage the
/// storage layer finds (naming file, record, topic), a named topic that is missing or of
/// another type (listing the recording's topics), a tracker without a tf path from the
/// world frame (listing the tree's frames and the recording's topics), a controller
/// without one usable sample, an undecodable image.
RecordingImportSummary import_recording(const std::filesystem::path& recording, const std::filesystem::path& out_dir,
                                        const RecordingImportOptions& options,
                                        const std::optional<FisheyeCamera>& camera = std::nullopt,
                                        const std::string& camera_source = "",
                                        const std::string& command = "camstick import",
                                        const std::vector<std::filesystem::path>& other_inputs = {});

/// Whether `path` is something import_recording reads: a .mcap or .db3 file, or a
/// directory holding metadata.yaml or .db3 / .mcap files.
bool is_ros2_recording(const std::filesystem::path& path);

}  // namespace camstick::ros2
