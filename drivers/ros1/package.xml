<?xml version="1.0"?>
<!-- Makes drivers/ros1 a ROS package (camstick_ros) so that roslaunch finds the node's
     wrapper script and launch files: add this directory to ROS_PACKAGE_PATH. Nothing is
     built here by catkin; camstick's own CMake build makes the `camstick` program. -->
<package format="2">
  <name>camstick_ros</name>
  <version>0.1.0</version>
  <description>camstick's live ROS 1 node: two Vive controllers fused into an underwater camera's ground-truth pose.</description>
  <maintainer email="camstick@example.org">camstick</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
</package>
