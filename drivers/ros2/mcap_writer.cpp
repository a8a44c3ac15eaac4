#include "drivers/ros2/mcap_writer.h"

#include <cerrno>
#include <cstring>
#include <limits>

#include "core/errors.h"
#include "core/version.h"
#include "drivers/ros2/chunk_compression.h"
#include "drivers/ros2/message_definitions.h"

namespace camstick::ros2 {

McapWriter::McapWriter(const std::filesystem::path& path, McapWriterOptions options)
    : path_(path), options_(std::move(options)) {
  if (options_.library.empty()) options_.library = "camstick " + version();
  if (options_.zstd_level < 1 || options_.zstd_level > 19) {
    throw InputError("McapWriterOptions::zstd_level = " + std::to_string(options_.zstd_level) + " (expected 1 to 19)");
  }
  file_ = std::fopen(path.string().c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path.string() + ": cannot create (" + std::strerror(errno) + ")");
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  const std::vector<std::uint8_t> magic(mcap::kMagic.begin(), mcap::kMagic.end());
  append(magic, true);
  std::vector<std::uint8_t> header;
  mcap::serialize(header, mcap::Header{"ros2", options_.library});
  append(header, true);
}

McapWriter::~McapWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void McapWriter::append(const std::vector<std::uint8_t>& bytes, bool data_section) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error(path_.string() + ": write failed (" + std::strerror(errno) + ")");
  }
  if (data_section) data_crc_ = mcap::crc32(bytes, data_crc_);
  offset_ += bytes.size();
}

void McapWriter::add_topic(const TopicSpec& topic) {
  if (closed_) throw std::logic_error("McapWriter::add_topic after close()");
  if (channel_ids_.count(topic.name) != 0) {
    throw InputError(path_.string() + ": topic '" + topic.name + "' added twice");
  }
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw InputError(path_.string() + ": more than 65535 topics (MCAP channel ids are 16-bit)");
  }
  auto schema = schemas_.find(topic.type_name);
  if (schema == schemas_.end()) {
    mcap::Schema s;
    s.id = static_cast<std::uint16_t>(schemas_.size() + 1);
    s.name = topic.type_name;
    s.encoding = "ros2msg";
    s.data = full_message_definition(topic.type_name);
    mcap::serialize(chunk_, s);
    schema = schemas_.emplace(topic.type_name, std::move(s)).first;
  }
  mcap::Channel c;
  c.id = static_cast<std::uint16_t>(channels_.size() + 1);
  c.schema_id = schema->second.id;
  c.topic = topic.name;
  c.message_encoding = "cdr";
  c.metadata["offered_qos_profiles"] = offered_qos_profiles_text(topic.qos);
  mcap::serialize(chunk_, c);
  channel_ids_.emplace(topic.name, c.id);
  channels_.push_back(std::move(c));
}

void McapWriter::write(std::string_view topic, std::int64_t log_time_ns, std::span<const std::uint8_t> cdr) {
  write(topic, log_time_ns, log_time_ns, cdr);
}

void McapWriter::write(std::string_view topic, std::int64_t log_time_ns, std::int64_t publish_time_ns,
                       std::span<const std::uint8_t> cdr) {
  if (closed_) throw std::logic_error("McapWriter::write after close()");
  const auto id = channel_ids_.find(topic);
  if (id == channel_ids_.end()) {
    throw InputError(path_.string() + ": message on topic '" + std::string(topic) + "', which was not added");
  }
  if (log_time_ns < 0 || publish_time_ns < 0) {
    throw InputError(path_.string() + ": message on '" + std::string(topic) + "' at " + std::to_string(log_time_ns) +
                     " ns (MCAP times are unsigned: expected >= 0)");
  }
  const auto log_time = static_cast<std::uint64_t>(log_time_ns);
  mcap::Message m;
  m.channel_id = id->second;
  m.sequence = sequences_[m.channel_id]++;
  m.log_time = log_time;
  m.publish_time = static_cast<std::uint64_t>(publish_time_ns);
  m.data = cdr;
  mcap::MessageIndex& index = message_indexes_[m.channel_id];
  index.channel_id = m.channel_id;
  index.records.emplace_back(log_time, chunk_.size());
  mcap::serialize(chunk_, m);
  chunk_start_time_ = chunk_has_messages_ ? std::min(chunk_start_time_, log_time) : log_time;
  chunk_end_time_ = chunk_has_messages_ ? std::max(chunk_end_time_, log_time) : log_time;
  chunk_has_messages_ = true;
  statistics_.message_start_time =
      statistics_.message_count == 0 ? log_time : std::min(statistics_.message_start_time, log_time);
  statistics_.message_end_time = std::max(statistics_.message_end_time, log_time);
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[m.channel_id];
  if (chunk_.size() >= options_.chunk_bytes) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  mcap::Chunk chunk;
  chunk.message_start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  chunk.message_end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  chunk.uncompressed_size = chunk_.size();
  chunk.uncompressed_crc = mcap::crc32(chunk_);
  std::vector<std::uint8_t> compressed;
  if (options_.compression == McapCompression::kZstd) {
    compressed = mcap::zstd_compress(chunk_, options_.zstd_level);
    chunk.compression = "zstd";
    chunk.records = compressed;
  } else {
    chunk.records = chunk_;
  }
  mcap::ChunkIndex ci;
  ci.message_start_time = chunk.message_start_time;
  ci.message_end_time = chunk.message_end_time;
  ci.chunk_start_offset = offset_;
  ci.compression = chunk.compression;
  ci.compressed_size = chunk.records.size();
  ci.uncompressed_size = chunk.uncompressed_size;
  scratch_.clear();
  mcap::serialize(scratch_, chunk);
  ci.chunk_length = scratch_.size();
  append(scratch_, true);
  const std::uint64_t indexes_start = offset_;
  for (const auto& [id, index] : message_indexes_) {
    ci.message_index_offsets[id] = offset_;
    scratch_.clear();
    mcap::serialize(scratch_, index);
    append(scratch_, true);
  }
  ci.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(ci));
  ++statistics_.chunk_count;
  chunk_.clear();
  message_indexes_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::close() {
  if (closed_) return;
  flush_chunk();
  scratch_.clear();
  mcap::serialize(scratch_, mcap::DataEnd{data_crc_});
  append(scratch_, false);

  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  std::vector<mcap::SummaryOffset> offsets;
  const auto group = [&](mcap::Opcode op, const std::vector<std::uint8_t>& bytes) {
    if (bytes.empty()) return;
    offsets.push_back(mcap::SummaryOffset{static_cast<std::uint8_t>(op), offset_, bytes.size()});
    summary_crc = mcap::crc32(bytes, summary_crc);
    append(bytes, false);
  };
  std::vector<std::uint8_t> bytes;
  for (const auto& [name, schema] : schemas_) mcap::serialize(bytes, schema);
  group(mcap::Opcode::kSchema, bytes);
  bytes.clear();
  for (const mcap::Channel& c : channels_) mcap::serialize(bytes, c);
  group(mcap::Opcode::kChannel, bytes);
  bytes.clear();
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
  mcap::serialize(bytes, statistics_);
  group(mcap::Opcode::kStatistics, bytes);
  bytes.clear();
  for (const mcap::ChunkIndex& ci : chunk_indexes_) mcap::serialize(bytes, ci);
  group(mcap::Opcode::kChunkIndex, bytes);

  const std::uint64_t summary_offset_start = offset_;
  bytes.clear();
  for (const mcap::SummaryOffset& so : offsets) mcap::serialize(bytes, so);
  summary_crc = mcap::crc32(bytes, summary_crc);
  append(bytes, false);

  bytes.clear();
  mcap::Footer footer{summary_start, summary_offset_start, 0};
  mcap::serialize(bytes, footer);
  // The summary CRC covers the footer up to and including summary_offset_start.
  summary_crc = mcap::crc32(std::span<const std::uint8_t>(bytes.data(), bytes.size() - 4), summary_crc);
  std::memcpy(bytes.data() + bytes.size() - 4, &summary_crc, 4);
  bytes.insert(bytes.end(), mcap::kMagic.begin(), mcap::kMagic.end());
  append(bytes, false);
  closed_ = true;
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_) != 0;
  std::fclose(file_);
  file_ = nullptr;
  if (failed) throw std::runtime_error(path_.string() + ": write failed (" + std::strerror(errno) + ")");
}

}  // namespace camstick::ros2
