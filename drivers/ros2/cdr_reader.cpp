#include "drivers/ros2/cdr_reader.h"

#include <bit>
#include <cstring>

#include "core/errors.h"

namespace camstick::ros2 {

static_assert(std::endian::native == std::endian::little, "the CDR code assumes a little-endian host");

std::string_view encapsulation_name(std::uint16_t id) {
  // DDS-XTypes 1.3 table 60 ("RTPS" variants are the ids RTPS carries on the wire).
  switch (id) {
    case 0x0000:
      return "CDR_BE";
    case 0x0001:
      return "CDR_LE";
    case 0x0002:
      return "PL_CDR_BE";
    case 0x0003:
      return "PL_CDR_LE";
    case 0x0006:
      return "CDR2_BE";
    case 0x0007:
      return "CDR2_LE";
    case 0x0008:
      return "D_CDR2_BE";
    case 0x0009:
      return "D_CDR2_LE";
    case 0x000a:
      return "PL_CDR2_BE";
    case 0x000b:
      return "PL_CDR2_LE";
    default:
      return "unknown";
  }
}

CdrReader::CdrReader(std::span<const std::uint8_t> message, std::string_view where) : where_(where) {
  if (message.size() < 4) {
    throw InputError(std::string(where) + ": CDR message of " + std::to_string(message.size()) +
                     " bytes (expected at least the 4-byte encapsulation header)");
  }
  const std::uint16_t id = static_cast<std::uint16_t>((message[0] << 8) | message[1]);
  if (id != kCdrBigEndian && id != kCdrLittleEndian) {
    throw InputError(std::string(where) + ": CDR encapsulation " + std::string(encapsulation_name(id)) + " (0x" + [&] {
      char hex[8];
      std::snprintf(hex, sizeof hex, "%04x", id);
      return std::string(hex);
    }() + "; expected CDR_LE 0x0001 or CDR_BE 0x0000, the XCDR1 that ROS 2 writes)");
  }
  big_endian_ = id == kCdrBigEndian;
  data_ = message.subspan(4);
}

void CdrReader::fail(std::string_view field, const std::string& what) const {
  std::string path;
  for (const Segment& s : path_) {
    path.append(s.name);
    if (s.index >= 0) path += "[" + std::to_string(s.index) + "]";
    path += '.';
  }
  path.append(field);
  throw InputError(std::string(where_) + ": CDR field '" + path + "': " + what);
}

const std::uint8_t* CdrReader::take(std::string_view field, std::size_t size) {
  // Alignment is to the primitive's own size, relative to the end of the header.
  const std::size_t padding = size > 1 ? (size - position_ % size) % size : 0;
  if (padding + size > remaining()) {
    fail(field, "the message ends " + std::to_string(remaining()) + " bytes after the previous field (expected " +
                    std::to_string(padding + size) + " more bytes)");
  }
  position_ += padding;
  const std::uint8_t* p = data_.data() + position_;
  position_ += size;
  return p;
}

template <typename T>
T CdrReader::primitive(std::string_view field) {
  const std::uint8_t* p = take(field, sizeof(T));
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (big_endian_) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

bool CdrReader::boolean(std::string_view field) {
  const std::uint8_t v = primitive<std::uint8_t>(field);
  if (v > 1) fail(field, "boolean byte " + std::to_string(v) + " (expected 0 or 1)");
  return v == 1;
}
std::uint8_t CdrReader::uint8(std::string_view field) { return primitive<std::uint8_t>(field); }
std::int8_t CdrReader::int8(std::string_view field) { return primitive<std::int8_t>(field); }
std::uint16_t CdrReader::uint16(std::string_view field) { return primitive<std::uint16_t>(field); }
std::int16_t CdrReader::int16(std::string_view field) { return primitive<std::int16_t>(field); }
std::uint32_t CdrReader::uint32(std::string_view field) { return primitive<std::uint32_t>(field); }
std::int32_t CdrReader::int32(std::string_view field) { return primitive<std::int32_t>(field); }
std::uint64_t CdrReader::uint64(std::string_view field) { return primitive<std::uint64_t>(field); }
std::int64_t CdrReader::int64(std::string_view field) { return primitive<std::int64_t>(field); }
float CdrReader::float32(std::string_view field) { return primitive<float>(field); }
double CdrReader::float64(std::string_view field) { return primitive<double>(field); }

std::string CdrReader::string(std::string_view field) {
  const std::uint32_t length = primitive<std::uint32_t>(field);
  if (length > remaining()) {
    fail(field, "string length " + std::to_string(length) + " exceeds the " + std::to_string(remaining()) +
                    " bytes left in the message");
  }
  if (length == 0) return {};  // some writers send an empty string without its NUL
  const std::uint8_t* p = take(field, 1);
  position_ += length - 1;
  if (p[length - 1] != 0) fail(field, "string of length " + std::to_string(length) + " without its terminating NUL");
  return std::string(reinterpret_cast<const char*>(p), length - 1);
}

void CdrReader::float64_array(std::string_view field, std::span<double> out) {
  if (out.empty()) return;
  const std::size_t padding = (8 - position_ % 8) % 8;
  if (padding + 8 * out.size() > remaining()) {
    fail(field, "array of " + std::to_string(out.size()) + " float64 needs " +
                    std::to_string(padding + 8 * out.size()) + " bytes, the message has " +
                    std::to_string(remaining()) + " left");
  }
  for (double& value : out) value = primitive<double>(field);
}

std::uint32_t CdrReader::sequence_length(std::string_view field, std::size_t min_element_bytes) {
  const std::uint32_t count = primitive<std::uint32_t>(field);
  if (min_element_bytes == 0) min_element_bytes = 1;
  if (static_cast<std::uint64_t>(count) * min_element_bytes > remaining()) {
    fail(field, "sequence of " + std::to_string(count) + " elements of at least " + std::to_string(min_element_bytes) +
                    " bytes each exceeds the " + std::to_string(remaining()) + " bytes left in the message");
  }
  return count;
}

std::vector<std::uint8_t> CdrReader::uint8_sequence(std::string_view field) {
  const std::uint32_t count = sequence_length(field, 1);
  const std::uint8_t* p = data_.data() + position_;
  position_ += count;
  return std::vector<std::uint8_t>(p, p + count);
}

std::vector<double> CdrReader::float64_sequence(std::string_view field) {
  const std::uint32_t count = sequence_length(field, 8);
  std::vector<double> values(count);
  float64_array(field, values);
  return values;
}

CdrReader::Scope::Scope(CdrReader& reader, std::string_view name, long index) : reader_(reader) {
  reader_.path_.push_back({name, index});
}
CdrReader::Scope::~Scope() { reader_.path_.pop_back(); }

}  // namespace camstick::ros2
