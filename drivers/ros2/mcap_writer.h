#pragma once
/// Writes a ROS 2 recording as an MCAP file that Foxglove and `ros2 bag play` (rosbag2's
/// mcap storage) open as it is: header profile "ros2"; one Schema per type (encoding
/// "ros2msg", the type's full definition, message_definitions.h) and one Channel per topic
/// (message encoding "cdr", metadata offered_qos_profiles as rosbag2 records it); messages
/// in chunks (zstd or uncompressed, each with its CRC), each chunk followed by its
/// Message Index records; then Data End with the data section CRC, the summary (Schemas,
/// Channels, Statistics, Chunk Indexes, grouped by opcode, with Summary Offsets), the
/// Footer with the summary CRC and the closing magic.
///
/// Nothing is complete before close(): a writer destroyed without close() leaves a file
/// without footer, which every MCAP reader (and camstick's) takes for a cut recording.
/// Memory: one chunk, plus one Chunk Index (~100 bytes) per chunk written.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "drivers/ros2/mcap_records.h"
#include "drivers/ros2/message_stream.h"

namespace camstick::ros2 {

enum class McapCompression { kNone, kZstd };

struct McapWriterOptions {
  McapCompression compression = McapCompression::kZstd;
  int zstd_level = 3;  ///< 1 (fastest) .. 19
  /// A chunk is closed once its uncompressed records reach this size (bytes).
  std::size_t chunk_bytes = 768 * 1024;
  std::string library;  ///< the Header's library field; "" -> "camstick VERSION"
};

class McapWriter final : public BagWriter {
 public:
  /// Creates (truncates) `path` and writes the magic and Header. std::runtime_error when
  /// it cannot be written.
  McapWriter(const std::filesystem::path& path, McapWriterOptions options = {});
  ~McapWriter() override;
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  void add_topic(const TopicSpec& topic) override;
  /// publish time = log time.
  void write(std::string_view topic, std::int64_t log_time_ns, std::span<const std::uint8_t> cdr) override;
  void write(std::string_view topic, std::int64_t log_time_ns, std::int64_t publish_time_ns,
             std::span<const std::uint8_t> cdr);
  void close() override;

 private:
  void append(const std::vector<std::uint8_t>& bytes, bool data_section);
  void flush_chunk();

  std::filesystem::path path_;
  McapWriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  bool closed_ = false;

  std::map<std::string, mcap::Schema> schemas_;  ///< by type name
  std::vector<mcap::Channel> channels_;          ///< id = index + 1
  std::map<std::string, std::uint16_t, std::less<>> channel_ids_;
  std::map<std::uint16_t, std::uint32_t> sequences_;

  std::vector<std::uint8_t> chunk_;  ///< uncompressed records of the open chunk
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;
  std::map<std::uint16_t, mcap::MessageIndex> message_indexes_;
  std::vector<mcap::ChunkIndex> chunk_indexes_;
  mcap::Statistics statistics_;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace camstick::ros2
