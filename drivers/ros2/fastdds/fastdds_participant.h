#pragma once
/// Fast DDS participants for the HIL over ROS 2 (its player and recorder) and the
/// interoperability tests: the other DDS implementation, the default middleware of ROS 2
/// Humble and Jazzy (rmw_fastrtps_cpp), with C++ types that fastddsgen generates at build
/// time from camstick's message IDL (message_idl.h): a message is converted field by field
/// into the generated type and serialised by Fast DDS's own generated code, and back, so
/// that nothing of camstick's codec is on this side of the wire.
/// ROS 2's conventions as in drivers/ros2/dds/ros2_participant.h (rt/ topics, dds_ type
/// names, QoS). The network: the loopback only, by construction: no built-in transports
/// (no shared memory, no multicast), one UDPv4 transport whitelisting 127.0.0.1, discovery
/// by unicast to the initial peer 127.0.0.1 (participant ids 0..29).
/// Plain C++ interface on drivers/ros2/messages.h; defined for TFMessage, Imu,
/// CameraInfo, PoseStamped, PoseWithCovarianceStamped and DiagnosticArray.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/ros2/messages.h"
#include "drivers/ros2/qos_profile.h"

namespace camstick::ros2::fastdds {

/// A remote participant as this one discovered it: its locators, "UDPv4:[127.0.0.1]:7410".
struct DiscoveredParticipant {
  std::string guid_prefix;
  std::vector<std::string> unicast_locators;    ///< metatraffic and default
  std::vector<std::string> multicast_locators;  ///< metatraffic and default
};

class Participant {
 public:
  /// std::runtime_error when Fast DDS cannot create it.
  explicit Participant(int domain_id);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  /// Every participant discovered so far (the Cyclone node's among them), with the
  /// locators it announced.
  std::vector<DiscoveredParticipant> discovered() const;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

template <typename M>
class Publisher {
 public:
  Publisher(Participant& participant, std::string_view ros_topic, const QosProfile& qos);
  ~Publisher();
  void publish(const M& message);
  int matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Calls `on_message` from Fast DDS's listener thread for each message received.
template <typename M>
class Subscription {
 public:
  Subscription(Participant& participant, std::string_view ros_topic, const QosProfile& qos,
               std::function<void(const M&)> on_message);
  ~Subscription();
  int matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace camstick::ros2::fastdds
