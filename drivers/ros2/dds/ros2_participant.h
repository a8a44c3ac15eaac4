#pragma once
/// A ROS 2 participant on Cyclone DDS's C API, with ROS 2's wire conventions (what
/// rmw_cyclonedds_cpp does under rclcpp, which Debian 12 does not have):
///   - the domain is ROS_DOMAIN_ID (0 when unset; an InputError outside 0..232, the
///     domains whose ports fit RTPS's port mapping);
///   - the participant's USER_DATA is "enclave=/;" (rmw's enclave, no security);
///   - a topic "/tf" (or "tf", resolved in the root namespace) is the DDS topic "rt/tf";
///   - a type "geometry_msgs/msg/Pose" is the DDS type "geometry_msgs::msg::dds_::Pose_";
///   - samples are CDR with the 4-byte encapsulation header (cdr_sertype.h), encoded and
///     decoded by camstick's codec (message_codec.h);
///   - QoS (qos_profile.h): reliable or best effort, volatile or transient local, keep
///     last N; liveliness automatic, no deadline, lifespan or ownership, as rclcpp's
///     defaults.
/// The network: Cyclone's own configuration (CYCLONEDDS_URI), as under ROS 2; the tests
/// and the HIL keep it on the loopback (loopback_config.h).
#include <dds/dds.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/ros2/message_codec.h"
#include "drivers/ros2/qos_profile.h"
#include "drivers/ros2/ros2_names.h"

namespace camstick::ros2::dds {

using ros2::dds_topic_name;
using ros2::dds_type_name;
using ros2::domain_id_from_environment;

class Participant {
 public:
  /// std::runtime_error when Cyclone cannot create it (e.g. a bad CYCLONEDDS_URI).
  explicit Participant(int domain_id);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  dds_entity_t handle() const { return handle_; }
  int domain_id() const { return domain_id_; }

 private:
  dds_entity_t handle_ = 0;
  int domain_id_ = 0;
};

/// A writer of one topic, of CDR bytes of type `ros_type`.
class CdrWriter {
 public:
  CdrWriter(const Participant& participant, std::string_view ros_topic, std::string_view ros_type,
            const QosProfile& qos);
  ~CdrWriter();
  CdrWriter(const CdrWriter&) = delete;
  CdrWriter& operator=(const CdrWriter&) = delete;
  /// std::runtime_error when Cyclone refuses the sample.
  void write(std::span<const std::uint8_t> cdr);
  /// Readers matched now.
  int matched_readers() const;
  const std::string& topic() const { return topic_name_; }

 private:
  dds_entity_t topic_ = 0, writer_ = 0;
  struct ddsi_sertype* type_ = nullptr;  ///< the topic's (owned by Cyclone)
  std::string topic_name_;
};

/// A reader of one topic, of CDR bytes of type `ros_type`; take() hands out what arrived.
/// It ignores the writers of its own participant (rmw's ignore_local_publications).
class CdrReader {
 public:
  CdrReader(const Participant& participant, std::string_view ros_topic, std::string_view ros_type,
            const QosProfile& qos);
  ~CdrReader();
  CdrReader(const CdrReader&) = delete;
  CdrReader& operator=(const CdrReader&) = delete;
  /// Calls `on_sample` with each sample received since the last call, in arrival order;
  /// returns how many.
  int take(const std::function<void(std::span<const std::uint8_t>)>& on_sample);
  int matched_writers() const;
  dds_entity_t handle() const { return reader_; }
  const std::string& topic() const { return topic_name_; }

 private:
  dds_entity_t topic_ = 0, reader_ = 0;
  std::string topic_name_;
};

template <typename T>
class Writer {
 public:
  Writer(const Participant& participant, std::string_view ros_topic, const QosProfile& qos)
      : cdr_(participant, ros_topic, T::kTypeName, qos) {}
  void write(const T& message) { cdr_.write(encode_cdr(message)); }
  int matched_readers() const { return cdr_.matched_readers(); }

 private:
  CdrWriter cdr_;
};

/// Waits on several readers at once: data on any of them, or the timeout.
class ReaderWaitSet {
 public:
  explicit ReaderWaitSet(const Participant& participant);
  ~ReaderWaitSet();
  ReaderWaitSet(const ReaderWaitSet&) = delete;
  ReaderWaitSet& operator=(const ReaderWaitSet&) = delete;
  void attach(const CdrReader& reader);
  /// Returns when one of the readers has data, or after timeout_s.
  void wait(double timeout_s);

 private:
  dds_entity_t waitset_ = 0;
  std::vector<dds_entity_t> conditions_;
};

}  // namespace camstick::ros2::dds
