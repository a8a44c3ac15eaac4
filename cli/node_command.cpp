// camstick node [--ros2] [--config FILE] [ROS remappings...]: the live ROS 1 node (drivers/ros1/
// live_node.h), or with --ros2 the ROS 2 node on Cyclone DDS (drivers/ros2/node/ros2_node.h): fuses the Vive
// controllers from tf or pose topics into the camera pose, publishes it with tf and diagnostics, and writes camera.tum
// and groundtruth_per_image.csv. Parameters: docs/ros_node.md, docs/ros2_node.md.
#include <fmt/format.h>

#include "cli/command.h"
#include "core/errors.h"
#include "drivers/ros1/live_node.h"
#include "drivers/ros2/node/ros2_node.h"

namespace camstick::cli {
namespace {

void setup_node(CLI::App& app) {
  auto args = std::make_shared<drivers::NodeArguments>();
  auto ros2 = std::make_shared<bool>(false);
  CLI::App* sub =
      app.add_subcommand("node",
                         "Live ROS 1 (or --ros2: ROS 2) node: Vive controllers (tf or pose topics) -> fused "
                         "camera pose, tf, diagnostics, outputs");
  sub->add_flag("--ros2", *ros2,
                "Run as a ROS 2 node on Cyclone DDS (domain ROS_DOMAIN_ID; docs/ros2_node.md) instead of ROS 1");
  sub->add_option("--config", args->config_file,
                  "YAML file with the node's keys (docs/ros_node.md); private ROS parameters override it");
  sub->add_option("ros_args", args->ros_args, "ROS remappings and parameters, e.g. __name:=camstick ~filter:=eskf");
  sub->callback([args, ros2] {
    args->command = invoked_command_line();
    if (*ros2) {
      if (!args->ros_args.empty()) {
        throw InputError(
            fmt::format("camstick node --ros2: unexpected argument '{}' (a ROS 2 node takes its keys "
                        "from --config only)",
                        args->ros_args.front()));
      }
      const int code = drivers::run_ros2_node({args->config_file, args->command});
      if (code != 0) throw CLI::RuntimeError(code);
      return;
    }
    const int code = drivers::run_live_node(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("node", setup_node);

}  // namespace camstick::cli
