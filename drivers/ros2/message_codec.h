#pragma once
/// CDR decoding and encoding of the messages in messages.h, field by field in the order
/// of their .msg definitions (the field lists of message_fields.h). decode_cdr<T>() reads
/// a whole message with its encapsulation header (either endianness) and throws
/// InputError naming `where` and the field for a malformed one; trailing bytes after the
/// last field are accepted (DDS writers may pad a message to a multiple of 4).
/// encode_cdr() writes CDR_LE. Decoding does not judge values (a NaN decodes as NaN):
/// message_checks.h does, on conversion to core types. Defined for every type of
/// messages.h.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "drivers/ros2/messages.h"

namespace camstick::ros2 {

template <typename T>
T decode_cdr(std::span<const std::uint8_t> cdr, std::string_view where);

template <typename T>
std::vector<std::uint8_t> encode_cdr(const T& value);

}  // namespace camstick::ros2
