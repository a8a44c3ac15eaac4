#pragma once
/// The live ROS 1 node behind `camstick node`: the two controllers from tf or pose
/// topics and the image stamps from a camera topic, through LiveFusion (causal; the
/// answers `camstick fuse` gives on the same samples), published as the fused camera
/// PoseWithCovarianceStamped at the tracking rate, tf world -> camera, and a
/// diagnostic_msgs/DiagnosticArray (rates, rejections by reason, valid/invalid, latency);
/// camera.tum, groundtruth_per_image.csv and node.yaml (a summary) are rewritten
/// atomically every write_period_s and on shutdown. Plain C++ interface: no ROS type.
/// Loss of the ROS master: the node writes its outputs, says so in one line and fails
/// (exit 1); roscpp cannot re-register with a restarted master, so a launch file that
/// wants it back uses respawn="true".
#include <string>
#include <vector>

namespace camstick::drivers {

struct NodeArguments {
  std::string config_file;            ///< YAML with the keys of node_config.h (may be empty)
  std::vector<std::string> ros_args;  ///< ROS remappings and special keys (`__name:=x`, `~calibration:=f`)
};

/// Runs the node until ROS shuts it down (Ctrl-C, rosnode kill): returns 0. Throws
/// InputError for a bad configuration, std::runtime_error when the master is unreachable
/// at start or goes away (after writing the outputs).
int run_live_node(const NodeArguments& arguments);

}  // namespace camstick::drivers
