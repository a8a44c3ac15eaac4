// Serialisation of MCAP records (mcap_records.h): opcode, uint64 content length, content.
#include <cstring>

#include "drivers/ros2/mcap_records.h"

namespace camstick::ros2::mcap {

namespace {

class Record {
 public:
  Record(std::vector<std::uint8_t>& out, Opcode op) : out_(out), start_(out.size()) {
    out_.push_back(static_cast<std::uint8_t>(op));
    integer<std::uint64_t>(0);  // the content length, filled in by the destructor
  }
  ~Record() {
    const std::uint64_t length = out_.size() - start_ - kRecordPrefixBytes;
    std::memcpy(out_.data() + start_ + 1, &length, sizeof length);
  }
  template <typename T>
  void integer(T value) {
    const std::size_t at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &value, sizeof(T));
  }
  void bytes(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void string(std::string_view s) {
    integer<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }
  /// Starts a uint32-byte-length-prefixed map or array; close() fills in its length.
  std::size_t open() {
    integer<std::uint32_t>(0);
    return out_.size();
  }
  void close(std::size_t opened) {
    const std::uint32_t length = static_cast<std::uint32_t>(out_.size() - opened);
    std::memcpy(out_.data() + opened - 4, &length, sizeof length);
  }

 private:
  std::vector<std::uint8_t>& out_;
  std::size_t start_;
};

void string_map(Record& r, const std::map<std::string, std::string>& m) {
  const std::size_t at = r.open();
  for (const auto& [k, v] : m) {
    r.string(k);
    r.string(v);
  }
  r.close(at);
}

void id_map(Record& r, const std::map<std::uint16_t, std::uint64_t>& m) {
  const std::size_t at = r.open();
  for (const auto& [k, v] : m) {
    r.integer(k);
    r.integer(v);
  }
  r.close(at);
}

}  // namespace

void serialize(std::vector<std::uint8_t>& out, const Header& h) {
  Record r(out, Opcode::kHeader);
  r.string(h.profile);
  r.string(h.library);
}

void serialize(std::vector<std::uint8_t>& out, const Footer& f) {
  Record r(out, Opcode::kFooter);
  r.integer(f.summary_start);
  r.integer(f.summary_offset_start);
  r.integer(f.summary_crc);
}

void serialize(std::vector<std::uint8_t>& out, const Schema& s) {
  Record r(out, Opcode::kSchema);
  r.integer(s.id);
  r.string(s.name);
  r.string(s.encoding);
  r.string(s.data);
}

void serialize(std::vector<std::uint8_t>& out, const Channel& c) {
  Record r(out, Opcode::kChannel);
  r.integer(c.id);
  r.integer(c.schema_id);
  r.string(c.topic);
  r.string(c.message_encoding);
  string_map(r, c.metadata);
}

void serialize(std::vector<std::uint8_t>& out, const Message& m) {
  Record r(out, Opcode::kMessage);
  r.integer(m.channel_id);
  r.integer(m.sequence);
  r.integer(m.log_time);
  r.integer(m.publish_time);
  r.bytes(m.data);
}

void serialize(std::vector<std::uint8_t>& out, const Chunk& c) {
  Record r(out, Opcode::kChunk);
  r.integer(c.message_start_time);
  r.integer(c.message_end_time);
  r.integer(c.uncompressed_size);
  r.integer(c.uncompressed_crc);
  r.string(c.compression);
  r.integer<std::uint64_t>(c.records.size());
  r.bytes(c.records);
}

void serialize(std::vector<std::uint8_t>& out, const MessageIndex& mi) {
  Record r(out, Opcode::kMessageIndex);
  r.integer(mi.channel_id);
  const std::size_t at = r.open();
  for (const auto& [time, offset] : mi.records) {
    r.integer(time);
    r.integer(offset);
  }
  r.close(at);
}

void serialize(std::vector<std::uint8_t>& out, const ChunkIndex& ci) {
  Record r(out, Opcode::kChunkIndex);
  r.integer(ci.message_start_time);
  r.integer(ci.message_end_time);
  r.integer(ci.chunk_start_offset);
  r.integer(ci.chunk_length);
  id_map(r, ci.message_index_offsets);
  r.integer(ci.message_index_length);
  r.string(ci.compression);
  r.integer(ci.compressed_size);
  r.integer(ci.uncompressed_size);
}

void serialize(std::vector<std::uint8_t>& out, const Statistics& s) {
  Record r(out, Opcode::kStatistics);
  r.integer(s.message_count);
  r.integer(s.schema_count);
  r.integer(s.channel_count);
  r.integer(s.attachment_count);
  r.integer(s.metadata_count);
  r.integer(s.chunk_count);
  r.integer(s.message_start_time);
  r.integer(s.message_end_time);
  id_map(r, s.channel_message_counts);
}

void serialize(std::vector<std::uint8_t>& out, const Metadata& m) {
  Record r(out, Opcode::kMetadata);
  r.string(m.name);
  string_map(r, m.metadata);
}

void serialize(std::vector<std::uint8_t>& out, const MetadataIndex& mi) {
  Record r(out, Opcode::kMetadataIndex);
  r.integer(mi.offset);
  r.integer(mi.length);
  r.string(mi.name);
}

void serialize(std::vector<std::uint8_t>& out, const SummaryOffset& so) {
  Record r(out, Opcode::kSummaryOffset);
  r.integer(so.group_opcode);
  r.integer(so.group_start);
  r.integer(so.group_length);
}

void serialize(std::vector<std::uint8_t>& out, const DataEnd& d) {
  Record r(out, Opcode::kDataEnd);
  r.integer(d.data_section_crc);
}

}  // namespace camstick::ros2::mcap
