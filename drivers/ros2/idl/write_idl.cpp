// camstick_ros2_idl OUT.idl: writes the IDL of the ROS 2 messages (drivers/ros2/message_idl.h)
// for the build, which generates the Fast DDS and Cyclone DDS types from it.
#include <cstdio>
#include <fstream>

#include "drivers/ros2/message_idl.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.idl\n", argv[0]);
    return 2;
  }
  std::ofstream out(argv[1], std::ios::binary);
  out << camstick::ros2::ros2_messages_idl();
  out.close();
  if (!out) {
    std::fprintf(stderr, "%s: writing %s failed\n", argv[0], argv[1]);
    return 1;
  }
  return 0;
}
