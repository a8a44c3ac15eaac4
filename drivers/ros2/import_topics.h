#pragma once
/// Which recorded topic is what for the import (recording_import.h): a topic's role is
/// decided at its first message, by its name and the options, and its type is checked
/// then (a named topic of another type is an InputError naming both). Topics of no role
/// are counted, not decoded. Named topics must be in the recording: checked before
/// reading when the recording declares its topics up front (an MCAP summary, a .db3, a
/// metadata.yaml), else at the end; the error lists the topics it has.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/ros2/message_stream.h"
#include "drivers/ros2/recording_import.h"

namespace camstick::ros2 {

enum class TopicRole { kOther, kTf, kTfStatic, kPose, kImu, kCamera, kCameraInfo, kCarriedDataset, kImageFile };

struct TopicUse {
  TopicRole role = TopicRole::kOther;
  int controller = 0;             ///< kPose: 0 or 1
  std::vector<std::size_t> imus;  ///< kImu: indexes into ImportTopics::imus()
  bool camera_info_too = false;   ///< kCamera: a CameraInfo topic that also gives the intrinsics
};

/// "/tf [tf2_msgs/msg/TFMessage], /imu [sensor_msgs/msg/Imu]" ("no topics" when empty).
std::string list_topics(const std::vector<TopicInfo>& topics);

class ImportTopics {
 public:
  ImportTopics(const RecordingImportOptions& options, std::string file);

  /// The role of `topic` (of ROS 2 type `type`), decided at its first message; `stream`
  /// gives the topics declared so far (for the choice of the camera topic).
  const TopicUse& use(std::string_view topic, std::string_view type, const MessageStream& stream);
  /// Before reading: each named topic is among `declared` (when it is not empty).
  void check_declared(const std::vector<TopicInfo>& declared) const;
  /// After reading: each named topic had a message (`topics`: the recording's, for the error).
  void check_seen(const std::vector<TopicInfo>& topics) const;

  const std::vector<ImuSource>& imus() const { return imus_; }
  const std::string& camera_topic() const { return camera_; }
  const std::string& camera_info_topic() const { return camera_info_; }
  bool from_tf() const { return !options_.controller_topics; }

 private:
  TopicUse decide(std::string_view topic, std::string_view type, const MessageStream& stream);
  std::vector<std::string> required() const;
  void expect_type(std::string_view topic, std::string_view type, const std::vector<std::string_view>& allowed) const;

  const RecordingImportOptions& options_;
  std::string file_;
  std::vector<ImuSource> imus_;
  bool imus_named_ = false;
  std::string camera_, camera_info_;
  bool camera_decided_ = false;
  std::map<std::string, TopicUse, std::less<>> uses_;
};

}  // namespace camstick::ros2
