#include "drivers/ros2/import_topics.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/errors.h"
#include "drivers/ros1/carried_dataset.h"
#include "drivers/ros2/messages.h"

namespace camstick::ros2 {

namespace {

constexpr const char* kImageFileTopic = "/camstick/image_file";
/// The camera topics looked for when none is named, in order of preference.
const std::vector<std::string> kCameraCandidates = {"/camera/image_raw/compressed", "/camera/image_raw",
                                                    "/camera/camera_info"};
constexpr const char* kCameraInfoDefault = "/camera/camera_info";

bool has_topic(const std::vector<TopicInfo>& topics, std::string_view name) {
  return std::any_of(topics.begin(), topics.end(), [&](const TopicInfo& t) { return t.name == name; });
}

}  // namespace

std::string list_topics(const std::vector<TopicInfo>& topics) {
  std::vector<std::string> items;
  for (const TopicInfo& t : topics) items.push_back(fmt::format("{} [{}]", t.name, t.type_name));
  std::sort(items.begin(), items.end());
  return items.empty() ? "no topics" : fmt::format("{}", fmt::join(items, ", "));
}

ImportTopics::ImportTopics(const RecordingImportOptions& options, std::string file)
    : options_(options), file_(std::move(file)) {
  if (options.imus) {
    imus_ = *options.imus;
    imus_named_ = true;
  } else {
    imus_ = {{1, "/controller_1/imu", ""}, {2, "/controller_2/imu", ""}, {0, "/camera/imu", ""}};
  }
  for (const ImuSource& s : imus_) {
    if (s.device < 0 || s.device > 2) {
      throw InputError(
          fmt::format("IMU device {} on {} (expected 0 camera, 1 or 2 the controllers)", s.device, s.topic));
    }
    if (s.topic.empty()) throw InputError(fmt::format("IMU of device {}: no topic", s.device));
  }
  camera_ = options.camera_topic;
  camera_decided_ = !camera_.empty();
  camera_info_ = options.camera_info_topic;
}

std::vector<std::string> ImportTopics::required() const {
  std::vector<std::string> out;
  if (options_.controller_topics) {
    out.assign(options_.controller_topics->begin(), options_.controller_topics->end());
  } else {
    out.push_back("/tf");
  }
  if (imus_named_) {
    for (const ImuSource& s : imus_) {
      if (s.required) out.push_back(s.topic);
    }
  }
  if (!options_.camera_topic.empty()) out.push_back(options_.camera_topic);
  if (!options_.camera_info_topic.empty()) out.push_back(options_.camera_info_topic);
  return out;
}

void ImportTopics::check_declared(const std::vector<TopicInfo>& declared) const {
  if (declared.empty()) return;  // an MCAP file without summary declares its topics as it goes
  check_seen(declared);
}

void ImportTopics::check_seen(const std::vector<TopicInfo>& topics) const {
  for (const std::string& topic : required()) {
    if (has_topic(topics, topic)) continue;
    const std::string hint = topic == "/tf" ? " (expected the trackers on tf, or --controller-topics)" : "";
    throw InputError(fmt::format("{}: no topic {}{} (the recording has: {})", file_, topic, hint, list_topics(topics)));
  }
}

void ImportTopics::expect_type(std::string_view topic, std::string_view type,
                               const std::vector<std::string_view>& allowed) const {
  if (std::find(allowed.begin(), allowed.end(), type) != allowed.end()) return;
  throw InputError(fmt::format("{}: topic {} is {} (expected {})", file_, topic, type, fmt::join(allowed, " or ")));
}

const TopicUse& ImportTopics::use(std::string_view topic, std::string_view type, const MessageStream& stream) {
  if (const auto it = uses_.find(topic); it != uses_.end()) return it->second;
  return uses_.emplace(std::string(topic), decide(topic, type, stream)).first->second;
}

TopicUse ImportTopics::decide(std::string_view topic, std::string_view type, const MessageStream& stream) {
  TopicUse use;
  if (from_tf() && (topic == "/tf" || topic == "/tf_static")) {
    expect_type(topic, type, {msg::TFMessage::kTypeName});
    use.role = topic == "/tf" ? TopicRole::kTf : TopicRole::kTfStatic;
    return use;
  }
  if (options_.controller_topics) {
    for (int k = 0; k < 2; ++k) {
      if ((*options_.controller_topics)[k] != topic) continue;
      expect_type(
          topic, type,
          {msg::PoseStamped::kTypeName, msg::PoseWithCovarianceStamped::kTypeName, msg::TransformStamped::kTypeName});
      use.role = TopicRole::kPose;
      use.controller = k;
      return use;
    }
  }
  for (std::size_t i = 0; i < imus_.size(); ++i) {
    if (imus_[i].topic == topic) use.imus.push_back(i);
  }
  if (!use.imus.empty()) {
    expect_type(topic, type, {msg::Imu::kTypeName});
    use.role = TopicRole::kImu;
    return use;
  }
  if (!camera_decided_ &&
      std::find(kCameraCandidates.begin(), kCameraCandidates.end(), topic) != kCameraCandidates.end()) {
    // The most preferred candidate among the topics declared so far (and this one).
    std::vector<TopicInfo> known = stream.topics();
    known.push_back({std::string(topic), std::string(type), "", "", "", ""});
    for (const std::string& candidate : kCameraCandidates) {
      if (has_topic(known, candidate)) {
        camera_ = candidate;
        break;
      }
    }
    camera_decided_ = true;
  }
  if (camera_info_.empty() && topic == kCameraInfoDefault && camera_ != kCameraInfoDefault) {
    camera_info_ = kCameraInfoDefault;
  }
  if (topic == camera_) {
    expect_type(topic, type, {msg::Image::kTypeName, msg::CompressedImage::kTypeName, msg::CameraInfo::kTypeName});
    use.role = TopicRole::kCamera;
    use.camera_info_too = type == msg::CameraInfo::kTypeName && (camera_info_.empty() || camera_info_ == camera_);
    return use;
  }
  if (topic == camera_info_) {
    expect_type(topic, type, {msg::CameraInfo::kTypeName});
    use.role = TopicRole::kCameraInfo;
    return use;
  }
  if (type == msg::String::kTypeName && topic == drivers::kCarriedDatasetTopic) use.role = TopicRole::kCarriedDataset;
  if (type == msg::String::kTypeName && topic == kImageFileTopic) use.role = TopicRole::kImageFile;
  return use;
}

}  // namespace camstick::ros2
