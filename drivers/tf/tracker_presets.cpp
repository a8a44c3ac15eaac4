#include "drivers/tf/tracker_presets.h"

#include <fmt/format.h>

#include "core/errors.h"

namespace camstick::drivers {

const std::vector<TrackerPreset>& tracker_presets() {
  static const std::vector<TrackerPreset> presets{
      {"camstick",
       "ROS 1 and ROS 2",
       "camstick export (--bag, --mcap, --rosbag2) and camstick's live nodes",
       "world",
       "",
       {"controller_1", "controller_2"},
       "/controller_{k}/imu",
       "",
       "drivers/ros2/recording_export.h"},
      {"libsurvive_ros2",
       "ROS 2",
       "libsurvive_ros2 (github.com/asymingt/libsurvive_ros2)",
       "world",
       "{serial}",
       {},
       "/libsurvive/imu",
       "{serial}_imu",
       "src/component.cpp (trackers on /tf: tracking_frame -> serial; base stations on /tf_static; IMU "
       "frame_id serial + \"_imu\" on imu_topic) and launch/libsurvive_ros2.launch.py (tracking_frame "
       "libsurvive_world, imu_topic imu in namespace libsurvive), commit 87c2406"},
      {"libsurvive_ros",
       "ROS 1",
       "libsurvive's ROS 1 publisher (github.com/cntools/libsurvive tools/ros_publisher)",
       "libsurvive_world",
       "{serial}",
       {},
       "/imu",
       "{serial}_imu",
       "tools/ros_publisher/main.cc, commit 104cc6c (libsurvive_world -> serial and serial -> serial_imu on /tf; "
       "every device's IMU on \"imu\" of the node's global NodeHandle, frame_id serial + \"_imu\")"},
      {"vive_ros",
       "ROS 1",
       "vive_ros, SteamVR controllers (github.com/robosavvy/vive_ros)",
       "world_vive",
       "controller_{serial_}",
       {},
       "",
       "",
       "src/vive_node.cpp (world_vive -> \"controller_\" + serial with '-' -> '_' on /tf), commit 0b55e8f"},
      {"vive_ros_tracker",
       "ROS 1",
       "vive_ros, Vive Trackers (github.com/robosavvy/vive_ros)",
       "world_vive",
       "tracker_{serial_}",
       {},
       "",
       "",
       "src/vive_node.cpp (world_vive -> \"tracker_\" + serial with '-' -> '_' on /tf), commit 0b55e8f"},
  };
  return presets;
}

std::string tracker_preset_names() {
  std::string out;
  for (const TrackerPreset& p : tracker_presets()) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

namespace {

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string expand(const std::string& pattern, const std::string& serial, int k) {
  std::string underscored = serial;
  for (char& c : underscored) {
    if (c == '-') c = '_';
  }
  return replace_all(replace_all(replace_all(pattern, "{serial_}", underscored), "{serial}", serial), "{k}",
                     std::to_string(k));
}

}  // namespace

TrackerNames resolve_tracker_preset(const std::string& name, const std::vector<std::string>& serials) {
  const TrackerPreset* preset = nullptr;
  for (const TrackerPreset& p : tracker_presets()) {
    if (p.name == name) preset = &p;
  }
  if (preset == nullptr) {
    throw InputError(fmt::format("--preset {}: unknown (expected one of {})", name, tracker_preset_names()));
  }
  const bool by_serial = !preset->tracker_frame.empty();
  if (by_serial && serials.size() != 2) {
    throw InputError(
        fmt::format("--preset {} needs --trackers SERIAL1,SERIAL2 (controller 1 and 2, e.g. "
                    "--trackers LHR-0DFD3E1E,LHR-8B1A2C3D), got {} serial(s)",
                    name, serials.size()));
  }
  if (by_serial && serials[0] == serials[1]) {
    throw InputError(
        fmt::format("--trackers {0},{0}: the same tracker twice (expected two different serials)", serials[0]));
  }
  if (!by_serial && !serials.empty()) {
    throw InputError(fmt::format("--preset {} names its trackers itself ({}, {}): --trackers is not used with it", name,
                                 preset->fixed_trackers[0], preset->fixed_trackers[1]));
  }
  TrackerNames out;
  out.world_frame = preset->world_frame;
  for (int k = 0; k < 2; ++k) {
    const std::string serial = by_serial ? serials[k] : "";
    if (by_serial && serial.empty()) throw InputError("--trackers: an empty serial (expected SERIAL1,SERIAL2)");
    out.tracker_frames[k] = by_serial ? expand(preset->tracker_frame, serial, k + 1) : preset->fixed_trackers[k];
    out.imu_topics[k] = expand(preset->imu_topic, serial, k + 1);
    out.imu_frames[k] = expand(preset->imu_frame, serial, k + 1);
  }
  return out;
}

}  // namespace camstick::drivers
