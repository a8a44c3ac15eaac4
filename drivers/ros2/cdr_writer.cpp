#include "drivers/ros2/cdr_writer.h"

#include <cstring>
#include <limits>
#include <string>

#include "core/errors.h"

namespace camstick::ros2 {

namespace {
constexpr std::size_t kHeaderBytes = 4;
}

CdrWriter::CdrWriter() : buffer_{0x00, 0x01, 0x00, 0x00} { buffer_.reserve(256); }

template <typename T>
void CdrWriter::primitive(T value) {
  const std::size_t position = buffer_.size() - kHeaderBytes;
  const std::size_t padding = (sizeof(T) - position % sizeof(T)) % sizeof(T);
  buffer_.resize(buffer_.size() + padding + sizeof(T), 0);
  std::memcpy(buffer_.data() + buffer_.size() - sizeof(T), &value, sizeof(T));
}

void CdrWriter::boolean(bool value) { primitive<std::uint8_t>(value ? 1 : 0); }
void CdrWriter::uint8(std::uint8_t value) { primitive(value); }
void CdrWriter::int8(std::int8_t value) { primitive(value); }
void CdrWriter::uint16(std::uint16_t value) { primitive(value); }
void CdrWriter::int16(std::int16_t value) { primitive(value); }
void CdrWriter::uint32(std::uint32_t value) { primitive(value); }
void CdrWriter::int32(std::int32_t value) { primitive(value); }
void CdrWriter::uint64(std::uint64_t value) { primitive(value); }
void CdrWriter::int64(std::int64_t value) { primitive(value); }
void CdrWriter::float32(float value) { primitive(value); }
void CdrWriter::float64(double value) { primitive(value); }

void CdrWriter::string(std::string_view value) {
  if (value.find('\0') != std::string_view::npos) {
    throw InputError("CDR string '" + std::string(value.substr(0, value.find('\0'))) +
                     "...' holds a NUL byte (a ROS 2 string cannot carry one)");
  }
  sequence_length(value.size() + 1);
  buffer_.insert(buffer_.end(), value.begin(), value.end());
  buffer_.push_back(0);
}

void CdrWriter::float64_array(std::span<const double> values) {
  for (double v : values) primitive(v);
}

void CdrWriter::sequence_length(std::size_t count) {
  if (count > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError("CDR sequence of " + std::to_string(count) + " elements (at most 2^32 - 1 can be written)");
  }
  primitive(static_cast<std::uint32_t>(count));
}

void CdrWriter::uint8_sequence(std::span<const std::uint8_t> values) {
  sequence_length(values.size());
  buffer_.insert(buffer_.end(), values.begin(), values.end());
}

void CdrWriter::float64_sequence(std::span<const double> values) {
  sequence_length(values.size());
  float64_array(values);
}

}  // namespace camstick::ros2
