#pragma once
/// OMG IDL of the ROS 2 messages camstick knows (message_definitions.h), generated from
/// their .msg texts, so that the message layouts have one source: the .msg texts give the
/// codec's field lists' order (message_fields.h is checked against them in the tests) and
/// this IDL, from which the build generates the Fast DDS types (fastddsgen) of the HIL's
/// player and recorder and of the interoperability tests (and idlc's Cyclone C types).
/// Naming as ROS 2 puts messages on DDS: module pkg::msg::dds_, struct Type_, the fields
/// under their .msg names (IDL identifiers are case-insensitive, so rosidl's old trailing
/// '_' on field names would make a field pose_ clash with the type Pose_ in fastddsgen);
/// constants are left out (they are not on the wire). Mapping: bool -> boolean, byte,
/// char, uint8 -> octet, int8 -> char, int16 -> short, uint16 -> unsigned short, int32 ->
/// long, uint32 -> unsigned long, int64 -> long long, uint64 -> unsigned long long,
/// float32 -> float, float64 -> double, string -> string; T[N] -> an array, T[] and
/// T[<=N] -> sequence<T>.
#include <string>

namespace camstick::ros2 {

/// One IDL text with every defined type, each after the types it uses.
std::string ros2_messages_idl();

}  // namespace camstick::ros2
