#pragma once
/// Reads one CDR-serialised ROS 2 message (XCDR1, as rmw_fastrtps and rmw_cyclonedds write
/// it): a 4-byte encapsulation header (representation id, big-endian uint16, then two
/// option bytes that are not interpreted), then the fields, each primitive aligned to its
/// own size (1, 2, 4 or 8 bytes) counted from the end of the header. CDR_BE (0x0000) and
/// CDR_LE (0x0001) are read; every other representation (PL_CDR, XCDR2 ...) is refused
/// by name. Strings are a uint32 length that counts a terminating NUL, then the bytes
/// with that NUL; a sequence is a uint32 element count, then the elements.
///
/// Every length and count is bounded by the bytes left before it is used (a sequence of
/// N elements of at least M bytes each needs N * M bytes), so a damaged length is an
/// InputError naming the field, never a huge allocation. Errors read
/// "WHERE: CDR field 'transforms[2].header.frame_id': ... (expected ...)".
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace camstick::ros2 {

/// The representation identifiers of the encapsulation header (DDS-XTypes 7.6.3.1.2).
inline constexpr std::uint16_t kCdrBigEndian = 0x0000;
inline constexpr std::uint16_t kCdrLittleEndian = 0x0001;
/// "CDR_LE", "PL_CDR2_BE", ... for a representation id; "unknown" otherwise.
std::string_view encapsulation_name(std::uint16_t id);

class CdrReader {
 public:
  /// `where` names the message in errors (e.g. "bag.mcap: Message at offset 4096 on /tf");
  /// it must outlive the reader. Throws InputError for a missing or unsupported header.
  CdrReader(std::span<const std::uint8_t> message, std::string_view where);

  bool big_endian() const { return big_endian_; }
  /// Bytes not yet read (after the current position).
  std::size_t remaining() const { return data_.size() - position_; }

  bool boolean(std::string_view field);
  std::uint8_t uint8(std::string_view field);
  std::int8_t int8(std::string_view field);
  std::uint16_t uint16(std::string_view field);
  std::int16_t int16(std::string_view field);
  std::uint32_t uint32(std::string_view field);
  std::int32_t int32(std::string_view field);
  std::uint64_t uint64(std::string_view field);
  std::int64_t int64(std::string_view field);
  float float32(std::string_view field);
  double float64(std::string_view field);
  std::string string(std::string_view field);
  /// A fixed-size array of float64 (e.g. float64[36] covariance).
  void float64_array(std::string_view field, std::span<double> out);
  /// A sequence's element count, checked against the bytes left: each element takes at
  /// least `min_element_bytes` (>= 1).
  std::uint32_t sequence_length(std::string_view field, std::size_t min_element_bytes);
  /// sequence<uint8> (uint8[] data) and sequence<float64> (float64[] d).
  std::vector<std::uint8_t> uint8_sequence(std::string_view field);
  std::vector<double> float64_sequence(std::string_view field);

  /// Names a nested field in error messages while it is alive: Scope s(r, "transforms", i)
  /// makes the fields read inside it "transforms[i].x".
  class Scope {
   public:
    Scope(CdrReader& reader, std::string_view name, long index = -1);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    CdrReader& reader_;
  };

  /// [[noreturn]] InputError "WHERE: CDR field 'PATH.field': what (expected ...)".
  [[noreturn]] void fail(std::string_view field, const std::string& what) const;

 private:
  struct Segment {
    std::string_view name;
    long index;
  };
  const std::uint8_t* take(std::string_view field, std::size_t size);
  template <typename T>
  T primitive(std::string_view field);

  std::span<const std::uint8_t> data_;  ///< after the encapsulation header
  std::size_t position_ = 0;
  bool big_endian_ = false;
  std::string_view where_;
  std::vector<Segment> path_;
};

}  // namespace camstick::ros2
