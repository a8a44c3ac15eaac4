// Parsing of MCAP record contents (mcap_records.h): every length is checked against the
// bytes left in the record before it is used.
#include <cstring>

#include "core/errors.h"
#include "drivers/ros2/mcap_records.h"

namespace camstick::ros2::mcap {

namespace {

class Cursor {
 public:
  Cursor(std::span<const std::uint8_t> content, std::string_view where) : data_(content), where_(where) {}

  template <typename T>
  T integer(const char* field) {
    need(field, sizeof(T));
    T value;
    std::memcpy(&value, data_.data() + position_, sizeof(T));
    position_ += sizeof(T);
    return value;
  }
  std::uint8_t u8(const char* f) { return integer<std::uint8_t>(f); }
  std::uint16_t u16(const char* f) { return integer<std::uint16_t>(f); }
  std::uint32_t u32(const char* f) { return integer<std::uint32_t>(f); }
  std::uint64_t u64(const char* f) { return integer<std::uint64_t>(f); }

  std::span<const std::uint8_t> bytes(const char* field, std::uint64_t length) {
    need(field, length);
    const auto out = data_.subspan(position_, length);
    position_ += length;
    return out;
  }
  std::string string(const char* field) {
    const std::uint32_t length = u32(field);
    const auto b = bytes(field, length);
    return std::string(reinterpret_cast<const char*>(b.data()), b.size());
  }
  /// The content of a uint32-byte-length-prefixed map or array.
  Cursor nested(const char* field) {
    const std::uint32_t length = u32(field);
    return Cursor(bytes(field, length), where_);
  }
  std::span<const std::uint8_t> rest() {
    const auto out = data_.subspan(position_);
    position_ = data_.size();
    return out;
  }
  bool done() const { return position_ == data_.size(); }
  std::size_t position() const { return position_; }

 private:
  void need(const char* field, std::uint64_t size) const {
    if (size > data_.size() - position_) {
      throw InputError(std::string(where_) + ": field '" + field + "' needs " + std::to_string(size) +
                       " bytes, the record has " + std::to_string(data_.size() - position_) + " left");
    }
  }
  std::span<const std::uint8_t> data_;
  std::size_t position_ = 0;
  std::string_view where_;
};

std::map<std::string, std::string> string_map(Cursor& c, const char* field) {
  Cursor m = c.nested(field);
  std::map<std::string, std::string> out;
  while (!m.done()) {
    std::string key = m.string(field);
    std::string value = m.string(field);
    out[std::move(key)] = std::move(value);
  }
  return out;
}

std::map<std::uint16_t, std::uint64_t> id_map(Cursor& c, const char* field) {
  Cursor m = c.nested(field);
  std::map<std::uint16_t, std::uint64_t> out;
  while (!m.done()) {
    const std::uint16_t key = m.u16(field);
    out[key] = m.u64(field);
  }
  return out;
}

}  // namespace

std::string opcode_name(std::uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::kHeader:
      return "Header";
    case Opcode::kFooter:
      return "Footer";
    case Opcode::kSchema:
      return "Schema";
    case Opcode::kChannel:
      return "Channel";
    case Opcode::kMessage:
      return "Message";
    case Opcode::kChunk:
      return "Chunk";
    case Opcode::kMessageIndex:
      return "Message Index";
    case Opcode::kChunkIndex:
      return "Chunk Index";
    case Opcode::kAttachment:
      return "Attachment";
    case Opcode::kAttachmentIndex:
      return "Attachment Index";
    case Opcode::kStatistics:
      return "Statistics";
    case Opcode::kMetadata:
      return "Metadata";
    case Opcode::kMetadataIndex:
      return "Metadata Index";
    case Opcode::kSummaryOffset:
      return "Summary Offset";
    case Opcode::kDataEnd:
      return "Data End";
  }
  char hex[16];
  std::snprintf(hex, sizeof hex, "opcode 0x%02x", opcode);
  return hex;
}

Header parse_header(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  Header h;
  h.profile = c.string("profile");
  h.library = c.string("library");
  return h;
}

Footer parse_footer(std::span<const std::uint8_t> content, std::string_view where) {
  if (content.size() != 20) {
    throw InputError(std::string(where) + ": Footer of " + std::to_string(content.size()) +
                     " bytes (expected exactly 20)");
  }
  Cursor c(content, where);
  Footer f;
  f.summary_start = c.u64("summary_start");
  f.summary_offset_start = c.u64("summary_offset_start");
  f.summary_crc = c.u32("summary_crc");
  return f;
}

Schema parse_schema(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  Schema s;
  s.id = c.u16("id");
  s.name = c.string("name");
  s.encoding = c.string("encoding");
  const std::uint32_t length = c.u32("data");
  const auto data = c.bytes("data", length);
  s.data.assign(reinterpret_cast<const char*>(data.data()), data.size());
  return s;
}

Channel parse_channel(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  Channel ch;
  ch.id = c.u16("id");
  ch.schema_id = c.u16("schema_id");
  ch.topic = c.string("topic");
  ch.message_encoding = c.string("message_encoding");
  ch.metadata = string_map(c, "metadata");
  return ch;
}

Message parse_message(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  Message m;
  m.channel_id = c.u16("channel_id");
  m.sequence = c.u32("sequence");
  m.log_time = c.u64("log_time");
  m.publish_time = c.u64("publish_time");
  m.data = c.rest();
  return m;
}

Chunk parse_chunk(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  Chunk ch;
  ch.message_start_time = c.u64("message_start_time");
  ch.message_end_time = c.u64("message_end_time");
  ch.uncompressed_size = c.u64("uncompressed_size");
  ch.uncompressed_crc = c.u32("uncompressed_crc");
  ch.compression = c.string("compression");
  const std::uint64_t length = c.u64("records");
  ch.records = c.bytes("records", length);
  return ch;
}

MessageIndex parse_message_index(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  MessageIndex mi;
  mi.channel_id = c.u16("channel_id");
  Cursor records = c.nested("records");
  while (!records.done()) {
    const std::uint64_t time = records.u64("records");
    mi.records.emplace_back(time, records.u64("records"));
  }
  return mi;
}

ChunkIndex parse_chunk_index(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  ChunkIndex ci;
  ci.message_start_time = c.u64("message_start_time");
  ci.message_end_time = c.u64("message_end_time");
  ci.chunk_start_offset = c.u64("chunk_start_offset");
  ci.chunk_length = c.u64("chunk_length");
  ci.message_index_offsets = id_map(c, "message_index_offsets");
  ci.message_index_length = c.u64("message_index_length");
  ci.compression = c.string("compression");
  ci.compressed_size = c.u64("compressed_size");
  ci.uncompressed_size = c.u64("uncompressed_size");
  return ci;
}

Statistics parse_statistics(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  Statistics s;
  s.message_count = c.u64("message_count");
  s.schema_count = c.u16("schema_count");
  s.channel_count = c.u32("channel_count");
  s.attachment_count = c.u32("attachment_count");
  s.metadata_count = c.u32("metadata_count");
  s.chunk_count = c.u32("chunk_count");
  s.message_start_time = c.u64("message_start_time");
  s.message_end_time = c.u64("message_end_time");
  s.channel_message_counts = id_map(c, "channel_message_counts");
  return s;
}

Metadata parse_metadata(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  Metadata m;
  m.name = c.string("name");
  m.metadata = string_map(c, "metadata");
  return m;
}

MetadataIndex parse_metadata_index(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  MetadataIndex mi;
  mi.offset = c.u64("offset");
  mi.length = c.u64("length");
  mi.name = c.string("name");
  return mi;
}

SummaryOffset parse_summary_offset(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  SummaryOffset so;
  so.group_opcode = c.u8("group_opcode");
  so.group_start = c.u64("group_start");
  so.group_length = c.u64("group_length");
  return so;
}

DataEnd parse_data_end(std::span<const std::uint8_t> content, std::string_view where) {
  Cursor c(content, where);
  return DataEnd{c.u32("data_section_crc")};
}

std::pair<std::size_t, std::uint32_t> parse_attachment_crc(std::span<const std::uint8_t> content,
                                                           std::string_view where) {
  Cursor c(content, where);
  c.u64("log_time");
  c.u64("create_time");
  c.string("name");
  c.string("media_type");
  const std::uint64_t length = c.u64("data");
  c.bytes("data", length);
  const std::size_t covered = c.position();
  return {covered, c.u32("crc")};
}

}  // namespace camstick::ros2::mcap
