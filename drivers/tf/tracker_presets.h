#pragma once
/// The tf frames and topics that the usual tracking drivers publish, so that a recording's
/// import needs only the driver's name and the trackers' serials
/// (`camstick import BAG --preset libsurvive_ros2 --trackers LHR-1,LHR-2`). One table for
/// the ROS 1 bag import and the ROS 2 import (docs/ros2_recordings.md lists it with the driver
/// source each name was taken from). Plain C++, no ROS.
///
/// A name pattern holds `{serial}` (the serial as given, "LHR-0DFD3E1E"), `{serial_}`
/// (its '-' replaced by '_', as vive_ros names its frames: "LHR_0DFD3E1E") or `{k}` (the
/// controller's number, 1 or 2, for camstick's own names).
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace camstick::drivers {

struct TrackerPreset {
  std::string name;           ///< "libsurvive_ros2"
  std::string ros_version;    ///< "ROS 2" or "ROS 1"
  std::string driver;         ///< what publishes it, e.g. "libsurvive_ros2 (asymingt/libsurvive_ros2)"
  std::string world_frame;    ///< the tf frame the poses are composed in
  std::string tracker_frame;  ///< pattern of a tracker's tf frame, "{serial}"; fixed names when no {serial}
  std::array<std::string, 2> fixed_trackers;  ///< the frames when tracker_frame has no pattern
  std::string imu_topic;                      ///< pattern of a tracker's IMU topic ("" when the driver publishes none)
  std::string imu_frame;                      ///< pattern of the IMU messages' header.frame_id on it ("" any)
  std::string source;                         ///< where in the driver's code the names are (for the docs)
};

/// Every preset, in the order the help and the docs list them.
const std::vector<TrackerPreset>& tracker_presets();

/// What a preset and two serials resolve to.
struct TrackerNames {
  std::string world_frame;
  std::array<std::string, 2> tracker_frames;
  /// The IMU topic and header.frame_id of each tracker's IMU ("" topic: none).
  std::array<std::string, 2> imu_topics;
  std::array<std::string, 2> imu_frames;
};

/// `preset`'s names for trackers `serials` (controller 1, 2). InputError naming the
/// presets for an unknown name, when a pattern preset gets no or not two different
/// serials, or when a fixed one gets serials.
TrackerNames resolve_tracker_preset(const std::string& preset, const std::vector<std::string>& serials);

/// "camstick, libsurvive_ros2, ..." for help texts and errors.
std::string tracker_preset_names();

}  // namespace camstick::drivers
