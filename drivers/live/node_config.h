#pragma once
/// The configuration of a live node (`camstick node`, drivers/ros1/live_node.h), read
/// from a YAML file and/or the node's private ROS parameters (same keys; a private
/// parameter overrides the file's key). Every key is optional except `calibration`
/// (without it the node runs, fuses nothing and says so in its diagnostics). Unknown and
/// duplicate keys are InputErrors naming the file (or "ROS parameter ~key") and key.
/// The keys, their defaults and units are documented in docs/ros_node.md.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/fusion/options.h"

namespace camstick::drivers {

struct NodeConfig {
  enum class Input { kTf, kPoseStamped, kPoseWithCovariance };
  enum class CameraKind { kImage, kCompressedImage, kCameraInfo };

  Input input = Input::kTf;
  std::string world_frame = "world";  ///< tf parent of the controllers, and of the camera output
  /// tf child frames of controller 1 and 2 (vive_ros names them after the device serial).
  std::array<std::string, 2> controller_frames = {"controller_1", "controller_2"};
  /// Pose topics of controller 1 and 2 (input pose / pose_with_covariance).
  std::array<std::string, 2> controller_topics = {"controller_1/pose", "controller_2/pose"};
  /// sensor_msgs/Imu topics of controller 1 and 2 (empty: none), for the filters that take
  /// IMU samples (imu-eskf, imu-eskf-gm; the other filters only count them).
  std::array<std::string, 2> imu_topics = {"", ""};
  std::string camera_topic;                          ///< empty: no images (no groundtruth_per_image.csv)
  CameraKind camera_kind = CameraKind::kCameraInfo;  ///< which message's header stamps an image
  std::string calibration;                           ///< path of the file `camstick calibrate` writes
  std::string filter = "eskf";
  fusion::FusionOptions fusion;  ///< the `fusion:` mapping (core/fusion/fusion_yaml.h)
  /// image stamp = exposure time + offset (core/sync/time_offset.h): images are fused at
  /// stamp - offset (s).
  double time_offset_s = 0.0;
  /// ROS time (integer s) that camstick's t = 0 s is; nullopt: the whole second of the
  /// first message received. All outputs are in seconds since this origin.
  std::optional<std::int64_t> time_origin_s;
  std::string camera_frame = "camera";                ///< tf child of the fused camera
  std::string output_topic = "camstick/camera_pose";  ///< PoseWithCovarianceStamped
  bool publish_tf = true;
  std::string diagnostics_topic = "/diagnostics";
  double diagnostics_period_s = 1.0;
  std::string out_dir;           ///< empty: no files
  double write_period_s = 10.0;  ///< incremental (atomic) rewrites of the output files (s)
  /// Wall time (s) after start, or after the last sample of a controller, at which the
  /// node says the controller's frames or topic do not arrive.
  double input_wait_s = 3.0;
  /// Longest wall time (s) a sample is held to put the connections (the pose input and
  /// the IMU topics) back into fuse's order (stamp_order_merge.h); also how long a silent
  /// connection is waited for. Only a node with more than one input connection holds.
  double merge_max_wait_s = 0.02;
  int queue_size = 2000;  ///< subscriber and publisher queues (messages)

  /// How many of imu_topics are set.
  int imu_topic_count() const;
  /// fusion.history_size when the file does not set it: about 2 s of past states.
  long default_history_size() const;

  /// The configuration file of these fields, every key (the HIL writes its node's through
  /// it); from_yaml reads it back to the same configuration (fusion: fusion_yaml.h).
  std::string to_yaml() const;

  /// The fields named by the mapping `node`; `source` names the file in messages.
  static NodeConfig from_yaml(const YAML::Node& node, const std::string& source);
  /// The fields of `file` (may be empty) overridden key by key by `overrides` (may be null).
  static NodeConfig load(const std::string& file, const YAML::Node& overrides, const std::string& overrides_source);
};

}  // namespace camstick::drivers
