#pragma once
/// The records of an MCAP file (the MCAP specification, major version 0: magic
/// "\x89MCAP0\r\n", then records <opcode uint8><content length uint64><content>, all
/// integers little-endian, strings uint32-length-prefixed UTF-8, maps and arrays
/// uint32-byte-length-prefixed). Times are uint64 ns since the recording's epoch.
/// Parsing: parse_* read a record's content and throw InputError naming `where` (file and
/// record offset) and the field when a length runs past the content; serialize_* append
/// a whole record (opcode and length included).
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace camstick::ros2::mcap {

inline constexpr std::array<std::uint8_t, 8> kMagic{0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
/// opcode (1) + content length (8)
inline constexpr std::size_t kRecordPrefixBytes = 9;

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
/// "Chunk", "Message", ... ; "opcode 0x42" for one the specification does not define.
std::string opcode_name(std::uint8_t opcode);

struct Header {
  std::string profile;
  std::string library;
};

struct Footer {  ///< content is exactly 20 bytes
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
  bool operator==(const Schema&) const = default;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
  bool operator==(const Channel&) const = default;
};

/// A Message record's fields; `data` views the record's bytes.
struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  std::span<const std::uint8_t> data;
};
inline constexpr std::size_t kMessageHeaderBytes = 2 + 4 + 8 + 8;

/// A Chunk record's fields before `records`; `records` views the (compressed) bytes.
struct Chunk {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  std::span<const std::uint8_t> records;
};

struct MessageIndex {
  std::uint16_t channel_id = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> records;  ///< (log_time, offset in the uncompressed chunk)
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

struct MetadataIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

struct DataEnd {
  std::uint32_t data_section_crc = 0;
};

// Parsing of a record's content (without opcode and length).
Header parse_header(std::span<const std::uint8_t> content, std::string_view where);
Footer parse_footer(std::span<const std::uint8_t> content, std::string_view where);
Schema parse_schema(std::span<const std::uint8_t> content, std::string_view where);
Channel parse_channel(std::span<const std::uint8_t> content, std::string_view where);
Message parse_message(std::span<const std::uint8_t> content, std::string_view where);
Chunk parse_chunk(std::span<const std::uint8_t> content, std::string_view where);
MessageIndex parse_message_index(std::span<const std::uint8_t> content, std::string_view where);
ChunkIndex parse_chunk_index(std::span<const std::uint8_t> content, std::string_view where);
Statistics parse_statistics(std::span<const std::uint8_t> content, std::string_view where);
Metadata parse_metadata(std::span<const std::uint8_t> content, std::string_view where);
MetadataIndex parse_metadata_index(std::span<const std::uint8_t> content, std::string_view where);
SummaryOffset parse_summary_offset(std::span<const std::uint8_t> content, std::string_view where);
DataEnd parse_data_end(std::span<const std::uint8_t> content, std::string_view where);
/// The attachment's fields are checked for bounds; returns the byte count its crc covers
/// (all of the content but the trailing crc) and the crc stored.
std::pair<std::size_t, std::uint32_t> parse_attachment_crc(std::span<const std::uint8_t> content,
                                                           std::string_view where);

// Serialisation of whole records (opcode and length included), appended to `out`.
void serialize(std::vector<std::uint8_t>& out, const Header& r);
void serialize(std::vector<std::uint8_t>& out, const Footer& r);
void serialize(std::vector<std::uint8_t>& out, const Schema& r);
void serialize(std::vector<std::uint8_t>& out, const Channel& r);
void serialize(std::vector<std::uint8_t>& out, const Message& r);
/// The chunk record; `records` holds the (compressed) bytes.
void serialize(std::vector<std::uint8_t>& out, const Chunk& r);
void serialize(std::vector<std::uint8_t>& out, const MessageIndex& r);
void serialize(std::vector<std::uint8_t>& out, const ChunkIndex& r);
void serialize(std::vector<std::uint8_t>& out, const Statistics& r);
void serialize(std::vector<std::uint8_t>& out, const Metadata& r);
void serialize(std::vector<std::uint8_t>& out, const MetadataIndex& r);
void serialize(std::vector<std::uint8_t>& out, const SummaryOffset& r);
void serialize(std::vector<std::uint8_t>& out, const DataEnd& r);

}  // namespace camstick::ros2::mcap
