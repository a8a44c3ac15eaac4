#pragma once
/// Recordings in and out as rosbags (librosbag's C++ API), with plain C++ types.
/// Import: the two controllers from tf or from PoseStamped / PoseWithCovarianceStamped
/// topics. From tf, each controller's pose in `world_frame` is composed along the tf tree
/// of /tf and /tf_static at the stamps of its own samples (drivers/tf/tf_tracker_stream.h):
/// a direct world -> controller edge as vive_ros records it, or a chain such as
/// world -> odom (/tf_static), odom -> base_footprint (/tf), base_footprint -> base_link
/// (/tf_static) for a tracker base_link. Every decoded value is checked where it becomes a
/// sample (drivers/ros1/decoded_values.h): a non-finite number, a quaternion that is not a
/// rotation or an invalid stamp is refused and counted by topic and reason. The
/// image stamps from a sensor_msgs/Image or CameraInfo topic (header stamps), and the
/// images themselves as PNG when the camera topic carries Images (mono8, rgb8, bgr8,
/// rgba8, bgra8, mono16). Times become seconds since a time origin: the one a camstick
/// export carried in its /camstick/dataset message, else the whole second of the first
/// stamp; it is kept in dataset.yaml (recording.time_origin_ns).
/// Export: both controllers as tf and as PoseStamped topics, a fused trajectory as
/// PoseStamped, the image stamps as CameraInfo (and Image when the dataset holds PNGs),
/// and /camstick/dataset (std_msgs/String: a line with the time origin, then dataset.yaml
/// verbatim), so that an
/// import gives back the dataset exactly: stamps to the ns, poses to 1e-12.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/camera/fisheye_camera.h"
#include "core/io/dataset.h"

namespace camstick::drivers {

/// Topic and frame names; the defaults are what export_bag writes.
struct BagTopics {
  std::string world_frame = "world";
  std::array<std::string, 2> controller_frames = {"controller_1", "controller_2"};
  /// When set, the controllers come from these pose topics instead of tf.
  std::optional<std::array<std::string, 2>> controller_topics;
  /// Image or CameraInfo topic; empty: "/camera/image_raw" when present, else
  /// "/camera/camera_info" when present, else no images.
  std::string camera_topic;
  /// How long a tf sample waits for the other edges of its path, and so the memory the
  /// tf tree holds (ns; TfTrackerStream::Options::window_ns).
  std::int64_t tf_window_ns = 10'000'000'000;
};

struct BagImportSummary {
  std::int64_t time_origin_ns = 0;
  std::array<long, 2> samples{};              ///< per controller, as imported
  std::array<long, 2> repeated_or_older{};    ///< per controller: stamp not after the previous (refused)
  long images = 0, images_written = 0, images_refused = 0;
  std::string camera_topic;                   ///< the one used ("" when none)
  std::map<std::string, long> other_messages;  ///< messages of topics not used, by topic
  /// Samples refused for their decoded values, by "topic [edge]: reason" (decoded_values.h).
  std::map<std::string, long> rejected;
  /// tf: per controller, the driving samples that gave no pose, by reason
  /// (TfTrackerStream::rejected), its path ("world -> ... -> frame") and the /tf
  /// transforms the tree ignored (repeated stamps), by reason.
  std::array<std::map<std::string, long>, 2> tf_rejected;
  std::array<std::string, 2> tf_paths;
  std::map<std::string, long> tf_ignored;
};

/// Reads `bag` into an in-memory dataset; with `png_directory` set, writes the images
/// there as PNG (file names of dataset.images). InputError when the bag cannot be read or
/// a record or message is damaged (naming the topic and message), when a named topic is
/// missing (listing what the bag has), when a controller frame has no tf path from
/// world_frame (listing the tree's frames and their parents), when the tf edges form no
/// tree (a cycle, two parents), or for an image encoding not listed above.
Dataset read_bag(const std::filesystem::path& bag, const BagTopics& topics, BagImportSummary& summary,
                 const std::filesystem::path& png_directory = {});

/// read_bag into the dataset directory `out_dir` (dataset.yaml, tracking/, images/).
/// `camera` (optional): intrinsics to put into dataset.yaml (the CLI reads them from any
/// format camstick knows: drivers/formats/camera_intrinsics.h), so that `camstick detect`
/// can run on the import; `camera_source` names where they came from.
/// The directory is written as one output set (core/io/output_set.h); `command` goes into
/// its manifest.
BagImportSummary import_bag(const std::filesystem::path& bag, const std::filesystem::path& out_dir,
                            const BagTopics& topics, const std::optional<FisheyeCamera>& camera = std::nullopt,
                            const std::string& camera_source = "",
                            const std::string& command = "camstick import");

/// Writes `dataset` (and `fused`, a T_W_C trajectory, when non-empty) to `out_bag`.
void export_bag(const Dataset& dataset, const Trajectory& fused, const std::filesystem::path& out_bag);

/// True when `bag` opens as a rosbag that export_bag wrote (it has the /camstick/dataset
/// topic): the one kind of existing file `export --bag` may replace.
bool is_exported_bag(const std::filesystem::path& bag);

}  // namespace camstick::drivers
