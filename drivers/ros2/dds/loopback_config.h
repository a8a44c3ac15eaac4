#pragma once
/// Cyclone DDS configurations (the text CYCLONEDDS_URI takes) that keep a participant on the
/// loopback: the interface 127.0.0.1 only, no multicast, discovery by unicast to the peer
/// 127.0.0.1 (participant indices 0..29, the unicast discovery ports of the Fast DDS side's
/// participant ids too). The tests and the HIL set it for the node they start; a user's
/// node takes the user's CYCLONEDDS_URI.
#include <string>

namespace camstick::ros2::dds {

inline std::string cyclone_loopback_config() {
  return "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
         "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
         "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>29</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";
}

}  // namespace camstick::ros2::dds
