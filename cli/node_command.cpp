// camstick node [--config FILE] [ROS remappings...]: the live ROS 1 node (drivers/ros1/
// live_node.h): fuses the Vive controllers from tf or pose topics into the camera pose,
// publishes it with tf and diagnostics, and writes camera.tum and groundtruth_per_image.csv.
// Parameters: docs/ros_node.md.
#include "cli/command.h"
#include "drivers/ros1/live_node.h"

namespace camstick::cli {
namespace {

void setup_node(CLI::App& app) {
  auto args = std::make_shared<drivers::NodeArguments>();
  CLI::App* sub = app.add_subcommand(
      "node", "Live ROS 1 node: Vive controllers (tf or pose topics) -> fused camera pose, tf, diagnostics, outputs");
  sub->add_option("--config", args->config_file,
                  "YAML file with the node's keys (docs/ros_node.md); private ROS parameters override it");
  sub->add_option("ros_args", args->ros_args, "ROS remappings and parameters, e.g. __name:=camstick ~filter:=eskf");
  sub->callback([args] {
    const int code = drivers::run_live_node(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("node", setup_node);

}  // namespace camstick::cli
