#include "drivers/ros2/mcap_reader.h"

#include <algorithm>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <limits>

#include "core/errors.h"
#include "drivers/ros2/chunk_compression.h"

namespace camstick::ros2 {

namespace {

constexpr std::uint64_t kFooterRecordBytes = mcap::kRecordPrefixBytes + 20;
constexpr std::uint64_t kMaxTime = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());

std::string hex32(std::uint32_t v) {
  char s[16];
  std::snprintf(s, sizeof s, "0x%08x", v);
  return s;
}

std::uint64_t load_u64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

McapReader::McapReader(const std::filesystem::path& path, McapReaderOptions options)
    : path_(path), file_(path.string()), options_(options) {
  std::error_code error;
  size_ = std::filesystem::file_size(path, error);
  if (error) throw InputError(file_ + ": cannot read (" + error.message() + ")");
  file_handle_ = std::fopen(file_.c_str(), "rb");
  if (file_handle_ == nullptr) throw InputError(file_ + ": cannot open (" + std::strerror(errno) + ")");
  std::setvbuf(file_handle_, nullptr, _IOFBF, 1 << 20);
  std::uint8_t magic[8];
  if (size_ < 8 || !read_bytes(magic, 8) || std::memcmp(magic, mcap::kMagic.data(), 8) != 0) {
    throw InputError(file_ + ": not an MCAP file (expected it to start with the MCAP magic 89 4d 43 41 50 30 0d 0a)");
  }
  data_crc_ = mcap::crc32(mcap::kMagic);
  if (size_ >= 16) {
    std::uint8_t tail[8];
    std::fseek(file_handle_, static_cast<long>(size_ - 8), SEEK_SET);
    closed_file_ = std::fread(tail, 1, 8, file_handle_) == 8 && std::memcmp(tail, mcap::kMagic.data(), 8) == 0;
    if (closed_file_) read_declared_summary();
    std::fseek(file_handle_, 8, SEEK_SET);
  }
}

McapReader::~McapReader() {
  if (file_handle_ != nullptr) std::fclose(file_handle_);
}

std::string McapReader::where(const char* record, std::uint64_t offset) const {
  return file_ + ": " + record + " at offset " + std::to_string(offset);
}

bool McapReader::read_bytes(std::uint8_t* out, std::size_t size) {
  const std::size_t got = std::fread(out, 1, size, file_handle_);
  offset_ += got;
  return got == size;
}

void McapReader::skip_with_crc(std::uint64_t size, std::uint32_t* attachment_crc) {
  std::vector<std::uint8_t> block(std::min<std::uint64_t>(size, 1 << 20));
  std::uint64_t left = size;
  while (left > 0) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, block.size()));
    if (!read_bytes(block.data(), n)) throw InputError(file_ + ": cannot read at offset " + std::to_string(offset_));
    const std::span<const std::uint8_t> piece(block.data(), n);
    if (!in_summary_) data_crc_ = mcap::crc32(piece, data_crc_);
    if (in_summary_) summary_crc_ = mcap::crc32(piece, summary_crc_);
    if (attachment_crc != nullptr) {
      // The attachment's crc covers everything before its last 4 bytes.
      const std::uint64_t covered_left = left > 4 ? left - 4 : 0;
      const std::size_t covered = static_cast<std::size_t>(std::min<std::uint64_t>(covered_left, n));
      *attachment_crc = mcap::crc32(piece.first(covered), *attachment_crc);
    }
    left -= n;
  }
}

void McapReader::read_declared_summary() {
  // Only to name the topics up front; the pass over the file checks everything again.
  try {
    if (size_ < 8 + kFooterRecordBytes + 8) return;
    const std::uint64_t footer_offset = size_ - 8 - kFooterRecordBytes;
    std::vector<std::uint8_t> footer(kFooterRecordBytes);
    std::fseek(file_handle_, static_cast<long>(footer_offset), SEEK_SET);
    if (std::fread(footer.data(), 1, footer.size(), file_handle_) != footer.size()) return;
    if (footer[0] != static_cast<std::uint8_t>(mcap::Opcode::kFooter) || load_u64(footer.data() + 1) != 20) return;
    const std::uint64_t start = load_u64(footer.data() + mcap::kRecordPrefixBytes);
    if (start < 8 || start >= footer_offset || footer_offset - start > options_.max_chunk_bytes) return;
    std::vector<std::uint8_t> summary(footer_offset - start);
    std::fseek(file_handle_, static_cast<long>(start), SEEK_SET);
    if (std::fread(summary.data(), 1, summary.size(), file_handle_) != summary.size()) return;
    std::map<std::uint16_t, mcap::Schema> schemas;
    for (std::size_t pos = 0; pos + mcap::kRecordPrefixBytes <= summary.size();) {
      const std::uint8_t op = summary[pos];
      const std::uint64_t length = load_u64(summary.data() + pos + 1);
      if (length > summary.size() - pos - mcap::kRecordPrefixBytes) return;
      const std::span<const std::uint8_t> content(summary.data() + pos + mcap::kRecordPrefixBytes, length);
      if (op == static_cast<std::uint8_t>(mcap::Opcode::kSchema)) {
        mcap::Schema s = mcap::parse_schema(content, file_);
        schemas[s.id] = s;
      } else if (op == static_cast<std::uint8_t>(mcap::Opcode::kChannel)) {
        mcap::Channel c = mcap::parse_channel(content, file_);
        const auto schema = schemas.find(c.schema_id);
        declared_[c.id] = ChannelState{c, schema == schemas.end() ? "" : schema->second.name};
      }
      pos += mcap::kRecordPrefixBytes + length;
    }
  } catch (const InputError&) {
    declared_.clear();
  }
}

bool McapReader::read_record() {
  if (data_ended_) return false;
  const std::uint64_t record_offset = offset_;
  if (offset_ == size_) {
    report_.warnings.push_back(file_ + ": ends after the record before offset " + std::to_string(offset_) +
                               " without a Footer (the recorder did not close it); every record is complete, " +
                               "0 bytes lost");
    data_ended_ = true;
    return false;
  }
  std::uint8_t prefix[mcap::kRecordPrefixBytes];
  std::uint8_t opcode = 0;
  std::uint64_t length = 0;
  const bool prefix_whole = size_ - offset_ >= sizeof prefix && read_bytes(prefix, sizeof prefix);
  if (prefix_whole) {
    opcode = prefix[0];
    length = load_u64(prefix + 1);
  }
  if (!prefix_whole || length > size_ - offset_) {
    const std::string what =
        prefix_whole ? mcap::opcode_name(opcode) + " record at offset " + std::to_string(record_offset) + " declares " +
                           std::to_string(length) + " bytes, " + std::to_string(size_ - offset_) + " are left"
                     : "the file ends inside the record prefix at offset " + std::to_string(record_offset);
    if (closed_file_) {
      throw InputError(file_ + ": " + what +
                       " (the file ends with the MCAP magic, so it was closed: this is damage, not a cut recording)");
    }
    report_.bytes_lost = size_ - record_offset;
    report_.warnings.push_back(file_ + ": cut recording (no Footer, the recorder was killed?): " + what + "; " +
                               std::to_string(report_.bytes_lost) +
                               " bytes lost, every complete message before them is read");
    data_ended_ = true;
    return false;
  }
  if (opcode == 0) {
    throw InputError(where("record", record_offset) + ": opcode 0x00 (not a valid MCAP opcode: damaged file)");
  }
  const std::span<const std::uint8_t> prefix_span(prefix, sizeof prefix);
  const bool is_data_end = opcode == static_cast<std::uint8_t>(mcap::Opcode::kDataEnd);
  const bool is_footer = opcode == static_cast<std::uint8_t>(mcap::Opcode::kFooter);
  if (!in_summary_ && !is_data_end) data_crc_ = mcap::crc32(prefix_span, data_crc_);
  if (in_summary_) summary_crc_ = mcap::crc32(prefix_span, summary_crc_);

  if (opcode == static_cast<std::uint8_t>(mcap::Opcode::kAttachment)) {
    std::uint32_t crc = 0;
    // Bounds first: the fields before the data must fit; then stream it.
    if (length > options_.max_chunk_bytes) {
      skip_with_crc(length, nullptr);
      report_.warnings.push_back(where("Attachment", record_offset) + ": larger than max_chunk_bytes, CRC not checked");
    } else {
      auto content = std::make_shared<std::vector<std::uint8_t>>(length);
      if (!read_bytes(content->data(), length)) throw InputError(where("Attachment", record_offset) + ": cannot read");
      if (!in_summary_) data_crc_ = mcap::crc32(*content, data_crc_);
      const auto [covered, stored] = mcap::parse_attachment_crc(*content, where("Attachment", record_offset));
      crc = mcap::crc32(std::span<const std::uint8_t>(content->data(), covered));
      if (stored != 0 && stored != crc) {
        throw InputError(where("Attachment", record_offset) + ": CRC " + hex32(crc) + " (the record says " +
                         hex32(stored) + ": damaged attachment)");
      }
    }
    ++attachments_read_;
    return true;
  }
  if (opcode > static_cast<std::uint8_t>(mcap::Opcode::kDataEnd) ||
      opcode == static_cast<std::uint8_t>(mcap::Opcode::kMessageIndex)) {
    skip_with_crc(length, nullptr);  // unknown opcodes are skipped, as the specification says
    return true;
  }
  if (length > options_.max_chunk_bytes + 4096) {
    throw InputError(where(mcap::opcode_name(opcode).c_str(), record_offset) + ": declares " + std::to_string(length) +
                     " bytes (more than max_chunk_bytes " + std::to_string(options_.max_chunk_bytes) +
                     " this reader accepts)");
  }
  auto content = std::make_shared<std::vector<std::uint8_t>>(length);
  if (!read_bytes(content->data(), length)) {
    throw InputError(file_ + ": cannot read at offset " + std::to_string(offset_));
  }
  if (!in_summary_ && !is_data_end) data_crc_ = mcap::crc32(*content, data_crc_);
  if (in_summary_ && !is_footer) summary_crc_ = mcap::crc32(*content, summary_crc_);
  handle(opcode, record_offset, std::move(content));
  return true;
}

void McapReader::handle(std::uint8_t opcode, std::uint64_t record_offset,
                        std::shared_ptr<std::vector<std::uint8_t>> content) {
  const std::string name = mcap::opcode_name(opcode);
  const std::string at = where(name.c_str(), record_offset);
  const auto op = static_cast<mcap::Opcode>(opcode);
  if (!seen_header_ && op != mcap::Opcode::kHeader) {
    throw InputError(at + ": the first record is a " + name + " (expected a Header)");
  }
  switch (op) {
    case mcap::Opcode::kHeader:
      if (seen_header_) throw InputError(at + ": a second Header (expected one, first)");
      header_ = mcap::parse_header(*content, at);
      seen_header_ = true;
      return;
    case mcap::Opcode::kSchema:
    case mcap::Opcode::kChannel:
    case mcap::Opcode::kChunkIndex:
    case mcap::Opcode::kStatistics:
    case mcap::Opcode::kMetadataIndex:
    case mcap::Opcode::kSummaryOffset:
    case mcap::Opcode::kAttachmentIndex:
      if (in_summary_) {
        check_summary_record(opcode, *content, at);
      } else if (op == mcap::Opcode::kSchema) {
        add_schema(mcap::parse_schema(*content, at), at);
      } else if (op == mcap::Opcode::kChannel) {
        add_channel(mcap::parse_channel(*content, at), at);
      }
      return;
    case mcap::Opcode::kMessage: {
      if (in_summary_) throw InputError(at + ": a Message in the summary section (expected it before Data End)");
      const mcap::Message m = mcap::parse_message(*content, at);
      if (channels_.count(m.channel_id) == 0) {
        throw InputError(at + ": channel " + std::to_string(m.channel_id) +
                         " is not defined before it (expected a Channel record earlier in the file)");
      }
      ++messages_read_;
      ++messages_per_channel_[m.channel_id];
      staged_ = Staged::kMessage;
      staged_content_ = std::move(content);
      staged_offset_ = record_offset;
      staged_time_ = m.log_time;
      return;
    }
    case mcap::Opcode::kChunk: {
      if (in_summary_) throw InputError(at + ": a Chunk in the summary section (expected it before Data End)");
      const mcap::Chunk chunk = mcap::parse_chunk(*content, at);
      chunk_lengths_.emplace_back(record_offset, mcap::kRecordPrefixBytes + content->size());
      staged_ = Staged::kChunk;
      staged_content_ = std::move(content);
      staged_offset_ = record_offset;
      staged_time_ = chunk.message_start_time;
      return;
    }
    case mcap::Opcode::kMetadata:
      mcap::parse_metadata(*content, at);
      ++metadata_read_;
      return;
    case mcap::Opcode::kDataEnd: {
      const mcap::DataEnd end = mcap::parse_data_end(*content, at);
      if (end.data_section_crc != 0 && end.data_section_crc != data_crc_) {
        throw InputError(at + ": data section CRC " + hex32(data_crc_) + " (the Data End record says " +
                         hex32(end.data_section_crc) + ": damaged data section)");
      }
      in_summary_ = true;
      summary_begin_ = offset_;
      summary_crc_ = 0;
      return;
    }
    case mcap::Opcode::kFooter: finish_footer(*content, at); return;
    default: return;
  }
}

void McapReader::add_schema(mcap::Schema schema, const std::string& at) {
  if (schema.id == 0) return;  // invalid, "should be ignored by readers"
  const auto known = schemas_.find(schema.id);
  if (known != schemas_.end()) {
    if (!(known->second == schema)) {
      throw InputError(at + ": Schema id " + std::to_string(schema.id) +
                       " differs from the Schema of that id before it (expected identical records)");
    }
    return;
  }
  schemas_.emplace(schema.id, std::move(schema));
}

void McapReader::add_channel(mcap::Channel channel, const std::string& at) {
  const auto known = channels_.find(channel.id);
  if (known != channels_.end()) {
    if (!(known->second.channel == channel)) {
      throw InputError(at + ": Channel id " + std::to_string(channel.id) +
                       " differs from the Channel of that id before it (expected identical records)");
    }
    return;
  }
  const std::string which = at + ": channel " + std::to_string(channel.id) + " on '" + channel.topic + "'";
  if (channel.message_encoding != "cdr") {
    throw InputError(which + ": message encoding '" + channel.message_encoding +
                     "' (expected cdr: camstick reads ROS 2 recordings)");
  }
  if (channel.schema_id == 0) {
    throw InputError(which + ": no schema (expected a ros2msg schema naming its ROS 2 type)");
  }
  const auto schema = schemas_.find(channel.schema_id);
  if (schema == schemas_.end()) {
    throw InputError(which + ": schema " + std::to_string(channel.schema_id) +
                     " is not defined before it (expected a Schema record earlier in the file)");
  }
  if (schema->second.encoding != "ros2msg" && schema->second.encoding != "ros2idl") {
    throw InputError(which + ": schema '" + schema->second.name + "' has encoding '" + schema->second.encoding +
                     "' (expected ros2msg or ros2idl)");
  }
  const std::uint16_t id = channel.id;
  channels_.emplace(id, ChannelState{std::move(channel), schema->second.name});
}

void McapReader::check_summary_record(std::uint8_t opcode, std::span<const std::uint8_t> content,
                                      const std::string& at) {
  switch (static_cast<mcap::Opcode>(opcode)) {
    case mcap::Opcode::kSchema: add_schema(mcap::parse_schema(content, at), at); return;
    case mcap::Opcode::kChannel: add_channel(mcap::parse_channel(content, at), at); return;
    case mcap::Opcode::kChunkIndex: {
      const mcap::ChunkIndex ci = mcap::parse_chunk_index(content, at);
      const auto chunk = std::lower_bound(chunk_lengths_.begin(), chunk_lengths_.end(),
                                          std::make_pair(ci.chunk_start_offset, std::uint64_t{0}),
                                          [](const auto& a, const auto& b) { return a.first < b.first; });
      if (chunk == chunk_lengths_.end() || chunk->first != ci.chunk_start_offset || chunk->second != ci.chunk_length) {
        throw InputError(at + ": points to a Chunk of " + std::to_string(ci.chunk_length) + " bytes at offset " +
                         std::to_string(ci.chunk_start_offset) +
                         ", the data section has none there (expected the offset and length of a Chunk record)");
      }
      return;
    }
    case mcap::Opcode::kStatistics: {
      const mcap::Statistics s = mcap::parse_statistics(content, at);
      if (s.message_count != messages_read_) {
        throw InputError(at + ": message_count " + std::to_string(s.message_count) + ", the data section holds " +
                         std::to_string(messages_read_) + " messages (expected equal)");
      }
      if (s.chunk_count != chunk_lengths_.size()) {
        throw InputError(at + ": chunk_count " + std::to_string(s.chunk_count) + ", the data section holds " +
                         std::to_string(chunk_lengths_.size()) + " chunks (expected equal)");
      }
      for (const auto& [id, count] : s.channel_message_counts) {
        const auto read = messages_per_channel_.find(id);
        const std::uint64_t n = read == messages_per_channel_.end() ? 0 : read->second;
        if (n != count) {
          throw InputError(at + ": channel_message_counts[" + std::to_string(id) + "] = " + std::to_string(count) +
                           ", the data section holds " + std::to_string(n) + " (expected equal)");
        }
      }
      return;
    }
    case mcap::Opcode::kMetadataIndex: mcap::parse_metadata_index(content, at); return;
    case mcap::Opcode::kSummaryOffset: mcap::parse_summary_offset(content, at); return;
    default: return;
  }
}

void McapReader::finish_footer(std::span<const std::uint8_t> content, const std::string& at) {
  const mcap::Footer footer = mcap::parse_footer(content, at);
  if (footer.summary_crc != 0) {
    std::uint8_t prefix[mcap::kRecordPrefixBytes] = {static_cast<std::uint8_t>(mcap::Opcode::kFooter), 20};
    const std::span<const std::uint8_t> covered_prefix(prefix, sizeof prefix);
    const std::span<const std::uint8_t> covered_fields = content.first(16);
    std::uint32_t crc = 0;
    if (footer.summary_start == 0) {
      crc = mcap::crc32(covered_fields, mcap::crc32(covered_prefix));
    } else if (in_summary_ && footer.summary_start == summary_begin_) {
      crc = mcap::crc32(covered_fields, summary_crc_);  // summary_crc_ holds the footer's prefix already
    } else {
      throw InputError(at + ": summary_start " + std::to_string(footer.summary_start) +
                       " is not where the summary begins (" +
                       (in_summary_ ? std::to_string(summary_begin_) : std::string("no Data End record")) + ")");
    }
    if (crc != footer.summary_crc) {
      throw InputError(at + ": summary CRC " + hex32(crc) + " (the Footer says " + hex32(footer.summary_crc) +
                       ": damaged summary)");
    }
  }
  data_ended_ = true;
  std::uint8_t magic[8];
  const std::uint64_t magic_offset = offset_;
  if (!read_bytes(magic, 8)) {
    report_.bytes_lost = size_ - magic_offset;
    report_.warnings.push_back(file_ + ": ends inside the closing magic after the Footer at offset " +
                               std::to_string(magic_offset) + "; " + std::to_string(report_.bytes_lost) +
                               " bytes lost, no message among them");
    return;
  }
  if (std::memcmp(magic, mcap::kMagic.data(), 8) != 0) {
    throw InputError(file_ + ": the 8 bytes at offset " + std::to_string(magic_offset) +
                     " after the Footer are not the MCAP magic (damaged file)");
  }
  if (offset_ != size_) {
    report_.warnings.push_back(file_ + ": " + std::to_string(size_ - offset_) +
                               " bytes after the closing magic, not read");
  }
  complete_ = true;
}

void McapReader::load_chunk() {
  const std::string at = where("Chunk", staged_offset_);
  const mcap::Chunk chunk = mcap::parse_chunk(*staged_content_, at);
  if (chunk.uncompressed_size > options_.max_chunk_bytes) {
    throw InputError(at + ": uncompressed_size " + std::to_string(chunk.uncompressed_size) +
                     " bytes (more than max_chunk_bytes " + std::to_string(options_.max_chunk_bytes) +
                     " this reader accepts)");
  }
  std::shared_ptr<const std::vector<std::uint8_t>> buffer;
  std::size_t base = 0;
  if (chunk.compression.empty() && chunk.records.size() == chunk.uncompressed_size) {
    base = static_cast<std::size_t>(chunk.records.data() - staged_content_->data());
    buffer = staged_content_;
  } else {
    auto records = std::make_shared<std::vector<std::uint8_t>>();
    mcap::decompress_chunk(chunk.compression, chunk.records, chunk.uncompressed_size, *records, at);
    buffer = std::move(records);
  }
  const std::span<const std::uint8_t> records(buffer->data() + base, chunk.uncompressed_size);
  if (chunk.uncompressed_crc != 0) {
    const std::uint32_t crc = mcap::crc32(records);
    if (crc != chunk.uncompressed_crc) {
      throw InputError(at + ": CRC of the uncompressed records " + hex32(crc) + " (the chunk says " +
                       hex32(chunk.uncompressed_crc) + ": damaged chunk)");
    }
  }
  for (std::size_t pos = 0; pos < records.size();) {
    if (records.size() - pos < mcap::kRecordPrefixBytes ||
        load_u64(records.data() + pos + 1) > records.size() - pos - mcap::kRecordPrefixBytes) {
      throw InputError(at + ": the record at offset " + std::to_string(pos) +
                       " of its records runs past their end (expected whole records: damaged chunk)");
    }
    const std::uint8_t op = records[pos];
    const std::uint64_t length = load_u64(records.data() + pos + 1);
    const std::span<const std::uint8_t> content = records.subspan(pos + mcap::kRecordPrefixBytes, length);
    const auto inner = [&](const char* record) { return at + ", " + record + " at offset " + std::to_string(pos); };
    switch (static_cast<mcap::Opcode>(op)) {
      case mcap::Opcode::kSchema: add_schema(mcap::parse_schema(content, inner("Schema")), inner("Schema")); break;
      case mcap::Opcode::kChannel: add_channel(mcap::parse_channel(content, inner("Channel")), inner("Channel")); break;
      case mcap::Opcode::kMessage: {
        const mcap::Message m = mcap::parse_message(content, inner("Message"));
        if (channels_.count(m.channel_id) == 0) {
          throw InputError(inner("Message") + ": channel " + std::to_string(m.channel_id) +
                           " is not defined before it (expected a Channel record earlier in the file)");
        }
        ++messages_read_;
        ++messages_per_channel_[m.channel_id];
        held_.push(Held{m.log_time, order_++, buffer, base + pos + mcap::kRecordPrefixBytes,
                        static_cast<std::size_t>(length), staged_offset_, pos, true});
        break;
      }
      default: break;  // other and unknown records inside a chunk are skipped
    }
    pos += mcap::kRecordPrefixBytes + length;
  }
  staged_ = Staged::kNothing;
  staged_content_.reset();
}

const BagMessage* McapReader::deliver(const Held& held) {
  current_ = held;
  const std::span<const std::uint8_t> content(current_.buffer->data() + current_.offset, current_.length);
  message_where_.assign(file_);
  message_where_ += ": Message at offset ";
  message_where_ += std::to_string(current_.record_offset);
  if (current_.in_chunk) {
    message_where_ += " in the Chunk at offset ";
    message_where_ += std::to_string(current_.chunk_offset);
  }
  const mcap::Message m = mcap::parse_message(content, message_where_);
  if (m.log_time > kMaxTime || m.publish_time > kMaxTime) {
    throw InputError(message_where_ + ": log_time " + std::to_string(m.log_time) + " / publish_time " +
                     std::to_string(m.publish_time) + " ns (expected below 2^63)");
  }
  const ChannelState& channel = channels_.at(m.channel_id);
  message_where_ += " on '";
  message_where_ += channel.channel.topic;
  message_where_ += "'";
  message_.topic = channel.channel.topic;
  message_.type_name = channel.type_name;
  message_.log_time_ns = static_cast<std::int64_t>(m.log_time);
  message_.publish_time_ns = static_cast<std::int64_t>(m.publish_time);
  message_.cdr = m.data;
  message_.where = message_where_;
  if (message_.log_time_ns < last_log_time_) ++report_.out_of_order;
  last_log_time_ = message_.log_time_ns;
  ++report_.messages;
  return &message_;
}

const BagMessage* McapReader::next() {
  while (true) {
    if (staged_ == Staged::kChunk) {
      if (!held_.empty() && held_.top().log_time <= staged_time_) {
        const Held top = held_.top();
        held_.pop();
        return deliver(top);
      }
      load_chunk();
      continue;
    }
    if (staged_ == Staged::kMessage) {
      if (!held_.empty() && held_.top().log_time <= staged_time_) {
        const Held top = held_.top();
        held_.pop();
        return deliver(top);
      }
      const Held standalone{staged_time_, order_++, std::move(staged_content_), 0, 0, 0, staged_offset_, false};
      staged_ = Staged::kNothing;
      Held h = standalone;
      h.length = h.buffer->size();
      return deliver(h);
    }
    if (data_ended_) {
      if (held_.empty()) return nullptr;
      const Held top = held_.top();
      held_.pop();
      return deliver(top);
    }
    read_record();
  }
}

std::vector<TopicInfo> McapReader::topics() const {
  std::map<std::uint16_t, const ChannelState*> all;
  for (const auto& [id, state] : declared_) all[id] = &state;
  for (const auto& [id, state] : channels_) all[id] = &state;
  std::vector<TopicInfo> out;
  for (const auto& [id, state] : all) {
    TopicInfo t;
    t.name = state->channel.topic;
    t.type_name = state->type_name;
    t.serialization_format = state->channel.message_encoding;
    const auto& meta = state->channel.metadata;
    if (auto q = meta.find("offered_qos_profiles"); q != meta.end()) t.offered_qos_profiles = q->second;
    if (auto h = meta.find("topic_type_hash"); h != meta.end()) t.type_description_hash = h->second;
    if (auto s = schemas_.find(state->channel.schema_id); s != schemas_.end()) t.message_definition = s->second.data;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace camstick::ros2
