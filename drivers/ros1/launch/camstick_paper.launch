<launch>
  <!-- The paper's setup (Winkel et al., PFG 2023): an HTC Vive tracking two controllers on a
       stick above the water, the camera 0.9 m below them, SteamVR poses through vive_ros
       (tf world_vive -> controller_<serial>, one transform per controller at ~250 Hz) and
       the camera's images on a sensor_msgs/Image topic. Needs: ROS_PACKAGE_PATH containing
       camstick's drivers/ros1, `camstick` on PATH (or CAMSTICK_BIN), vive_ros running, and
       the hand-eye calibration that `camstick calibrate` wrote. Parameters: docs/ros_node.md.
         roslaunch camstick_ros camstick_paper.launch calibration:=/data/handeye.yaml \
           controller_1:=controller_LHR_1F2A3B4C controller_2:=controller_LHR_5D6E7F80 -->
  <arg name="calibration" doc="handeye.yaml written by camstick calibrate (T_H1_C, T_H2_C)"/>
  <arg name="controller_1" default="controller_1" doc="tf child frame of controller 1 (vive_ros: controller_SERIAL)"/>
  <arg name="controller_2" default="controller_2" doc="tf child frame of controller 2"/>
  <arg name="world_frame" default="world_vive" doc="tf parent of the controllers (vive_ros: world_vive)"/>
  <arg name="camera_topic" default="/camera/image_raw" doc="the camera's images; their header stamps are the image times"/>
  <arg name="camera_type" default="image" doc="image (sensor_msgs/Image) or camera_info (sensor_msgs/CameraInfo)"/>
  <arg name="filter" default="eskf" doc="any filter of camstick fuse --filter"/>
  <arg name="time_offset_s" default="0.0" doc="image stamp - exposure time (s), from camstick's time-offset estimate"/>
  <arg name="out_dir" default="$(env HOME)/camstick_live" doc="camera.tum, groundtruth_per_image.csv, node.yaml"/>
  <arg name="fusion_config" default="" doc="optional YAML with the node's keys (e.g. a fusion: section)"/>

  <node name="camstick" pkg="camstick_ros" type="camstick_node" output="screen" required="false" respawn="true"
        respawn_delay="2" args="$(eval '--config ' + arg('fusion_config') if arg('fusion_config') else '')">
    <param name="input" value="tf"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <rosparam param="controller_frames" subst_value="true">[$(arg controller_1), $(arg controller_2)]</rosparam>
    <param name="camera_topic" value="$(arg camera_topic)"/>
    <param name="camera_type" value="$(arg camera_type)"/>
    <param name="calibration" value="$(arg calibration)"/>
    <param name="filter" value="$(arg filter)"/>
    <param name="time_offset_s" value="$(arg time_offset_s)"/>
    <param name="camera_frame" value="camera"/>
    <param name="output_topic" value="camstick/camera_pose"/>
    <param name="out_dir" value="$(arg out_dir)"/>
  </node>
</launch>
