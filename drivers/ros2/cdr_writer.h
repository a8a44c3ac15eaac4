#pragma once
/// Writes one CDR-serialised ROS 2 message as ROS 2 does: the encapsulation header
/// CDR_LE (00 01 00 00), then little-endian fields, each primitive aligned to its own size
/// relative to the end of the header (zero padding). Strings carry their terminating NUL
/// in the length; sequences a uint32 count. No padding is added after the last field.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace camstick::ros2 {

class CdrWriter {
 public:
  CdrWriter();

  void boolean(bool value);
  void uint8(std::uint8_t value);
  void int8(std::int8_t value);
  void uint16(std::uint16_t value);
  void int16(std::int16_t value);
  void uint32(std::uint32_t value);
  void int32(std::int32_t value);
  void uint64(std::uint64_t value);
  void int64(std::int64_t value);
  void float32(float value);
  void float64(double value);
  /// InputError when the string holds a NUL (CDR strings cannot carry one).
  void string(std::string_view value);
  void float64_array(std::span<const double> values);
  /// The element count of a sequence that follows (InputError beyond 2^32 - 1).
  void sequence_length(std::size_t count);
  void uint8_sequence(std::span<const std::uint8_t> values);
  void float64_sequence(std::span<const double> values);

  /// The message so far, header included.
  const std::vector<std::uint8_t>& bytes() const { return buffer_; }
  std::vector<std::uint8_t> take() { return std::move(buffer_); }

 private:
  template <typename T>
  void primitive(T value);

  std::vector<std::uint8_t> buffer_;
};

}  // namespace camstick::ros2
