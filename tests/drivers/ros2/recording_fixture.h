#pragma once
// ROS 2 recordings for the import tests, written message by message with camstick's MCAP
// writer or rosbag2 directory writer: topics are declared at their first message.
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "drivers/ros2/bag_directory.h"
#include "drivers/ros2/decoded_message.h"
#include "drivers/ros2/mcap_writer.h"
#include "drivers/ros2/message_checks.h"

namespace camstick::ros2::testing {

struct Recorded {
  std::string topic;
  std::int64_t log_time_ns;
  DecodedMessage message;
};

inline void record(BagWriter& writer, const std::vector<Recorded>& messages) {
  std::set<std::string> topics;
  for (const Recorded& m : messages) {
    if (topics.insert(m.topic).second) {
      writer.add_topic({m.topic, std::string(type_name_of(m.message)),
                        m.topic == "/tf_static" ? QosProfile::static_broadcaster() : QosProfile::publisher_default()});
    }
    writer.write(m.topic, m.log_time_ns, encode_message(m.message));
  }
  writer.close();
}

inline std::filesystem::path write_mcap(const std::filesystem::path& path, const std::vector<Recorded>& messages,
                                        McapCompression compression = McapCompression::kZstd) {
  McapWriterOptions o;
  o.compression = compression;
  o.chunk_bytes = 64 * 1024;
  McapWriter writer(path, o);
  record(writer, messages);
  return path;
}

inline msg::TransformStamped transform(std::int64_t stamp_ns, const std::string& parent, const std::string& child,
                                       const Pose& T) {
  msg::TransformStamped t;
  t.header = {time_from_ns(stamp_ns), parent};
  t.child_frame_id = child;
  t.transform = transform_to_msg(T);
  return t;
}

inline Pose pose_of(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Pose T = Pose::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = t;
  return T;
}

}  // namespace camstick::ros2::testing
