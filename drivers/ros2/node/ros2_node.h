#pragma once
/// The live ROS 2 node behind `camstick node --ros2`: a ROS 2 participant on Cyclone DDS
/// (drivers/ros2/dds/ros2_participant.h) around the live core the ROS 1 node runs
/// (drivers/live/live_node_core.h), with the same configuration keys (NodeConfig) and the
/// same files. In: tf2_msgs/msg/TFMessage on /tf and /tf_static (the controllers' poses
/// composed along the tf tree, drivers/tf/tf_tracker_stream.h, as libsurvive_ros2
/// publishes them: libsurvive_world -> one frame per tracker serial, and a static world ->
/// libsurvive_world), or geometry_msgs/msg/PoseStamped / PoseWithCovarianceStamped topics;
/// sensor_msgs/msg/Imu; the camera's stamps (Image, CompressedImage or CameraInfo
/// headers). Out: geometry_msgs/msg/PoseWithCovarianceStamped, tf, and
/// diagnostic_msgs/msg/DiagnosticArray. Every input message passes the ROS 2 message
/// checks (drivers/ros2/message_checks.h); a refused one is counted by reason. The domain
/// is ROS_DOMAIN_ID. Plain C++ interface.
#include <string>

namespace camstick::drivers {

struct Ros2NodeArguments {
  std::string config_file;  ///< YAML with the keys of node_config.h (may be empty)
  std::string command;      ///< the command line, for the output set's manifest
};

/// Runs the node until it is stopped (Ctrl-C or SIGTERM through camstick's stop flag):
/// writes the outputs and returns 0. InputError for a bad configuration (a calibration
/// file named but missing included), or a bad ROS_DOMAIN_ID; std::runtime_error when
/// Cyclone DDS cannot start.
int run_ros2_node(const Ros2NodeArguments& arguments);

}  // namespace camstick::drivers
