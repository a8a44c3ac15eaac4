#pragma once
/// Streams the messages of an MCAP file (written from the MCAP specification, major
/// version 0) holding a ROS 2 recording: channels with message encoding "cdr" and
/// schemas "ros2msg" or "ros2idl" whose name is the ROS 2 type. Any other channel is an
/// InputError naming the channel, its topic and what was expected.
///
/// Reading is one pass from the start: chunked and unchunked files, with or without a
/// summary and index, chunks uncompressed, zstd or lz4. Checked: both magics, the record
/// framing, every length against its record, chunk CRCs (uncompressed_crc), the data
/// section CRC (Data End), the summary CRC (Footer), attachment CRCs, duplicate schema and
/// channel ids (identical as the spec requires), and the summary against the data: every
/// Chunk Index points at a chunk that was read, the Statistics counts equal what was
/// read. Records of unknown opcodes (reserved 0x10-0x7f, private 0x80-0xff) are skipped
/// by their length, as the specification says; opcode 0x00 is an error. Message Index
/// records are skipped (a single pass needs no index).
///
/// Order: messages outside chunks come in file order. Messages in chunks come in log-time
/// order (ties in file order): a chunk's messages are held in a heap, and before the next
/// chunk (whose record states its earliest log time S) is opened, every held message with
/// log time <= S is delivered first. Chunks that do not overlap in time are so delivered
/// one after the other, in file order; overlapping ones are merged. Memory is bounded by
/// the chunks whose time ranges overlap (one chunk for a recorder's file), not the file.
///
/// A cut file (no trailing magic: the recorder was killed) delivers every complete
/// message; the incomplete last record is reported in report().bytes_lost and a warning.
/// In a file that ends with the magic, a record running past the end is damage
/// (InputError). Errors read "FILE: RECORD at offset N: what (expected ...)".
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "drivers/ros2/mcap_records.h"
#include "drivers/ros2/message_stream.h"

namespace camstick::ros2 {

struct McapReaderOptions {
  /// Largest uncompressed chunk (and any other record) accepted, bytes: the bound on the
  /// reader's memory; a larger declared size is an InputError naming the chunk.
  std::uint64_t max_chunk_bytes = std::uint64_t{1} << 30;
};

class McapReader final : public MessageStream {
 public:
  explicit McapReader(const std::filesystem::path& path, McapReaderOptions options = {});
  ~McapReader() override;

  const BagMessage* next() override;
  std::vector<TopicInfo> topics() const override;
  const StreamReport& report() const override { return report_; }
  double fraction_read() const override {
    return size_ > 0 ? static_cast<double>(offset_) / static_cast<double>(size_) : 1.0;
  }

  const mcap::Header& header() const { return header_; }
  /// True once the Footer and closing magic were read.
  bool complete() const { return complete_; }

 private:
  struct ChannelState {
    mcap::Channel channel;
    std::string type_name;
  };
  struct Held {
    std::uint64_t log_time;
    std::uint64_t order;  ///< file order, for ties
    std::shared_ptr<const std::vector<std::uint8_t>> buffer;
    std::size_t offset;  ///< the Message record content in buffer
    std::size_t length;
    std::uint64_t chunk_offset;   ///< file offset of its Chunk record (in_chunk)
    std::uint64_t record_offset;  ///< in the chunk's records, or in the file when !in_chunk
    bool in_chunk;
    bool operator>(const Held& o) const { return log_time != o.log_time ? log_time > o.log_time : order > o.order; }
  };
  enum class Staged { kNothing, kChunk, kMessage };

  bool read_record();  ///< false at the end of the data (footer, cut or EOF)
  void handle(std::uint8_t opcode, std::uint64_t record_offset, std::shared_ptr<std::vector<std::uint8_t>> content);
  void load_chunk();
  void add_schema(mcap::Schema schema, const std::string& where);
  void add_channel(mcap::Channel channel, const std::string& where);
  const BagMessage* deliver(const Held& held);
  void check_summary_record(std::uint8_t opcode, std::span<const std::uint8_t> content, const std::string& where);
  void finish_footer(std::span<const std::uint8_t> content, const std::string& where);
  void read_declared_summary();
  std::string where(const char* record, std::uint64_t offset) const;
  bool read_bytes(std::uint8_t* out, std::size_t size);
  void skip_with_crc(std::uint64_t size, std::uint32_t* attachment_crc);

  std::filesystem::path path_;
  std::string file_;  ///< path as text, for messages
  McapReaderOptions options_;
  std::FILE* file_handle_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;  ///< next byte to read
  bool closed_file_ = false;  ///< ends with the magic: a truncated record is damage
  bool data_ended_ = false;   ///< no more data records to read
  bool in_summary_ = false;
  bool complete_ = false;
  bool seen_header_ = false;
  std::uint32_t data_crc_ = 0;
  std::uint32_t summary_crc_ = 0;
  std::uint64_t summary_begin_ = 0;

  mcap::Header header_;
  std::map<std::uint16_t, mcap::Schema> schemas_;
  std::map<std::uint16_t, ChannelState> channels_;
  std::map<std::uint16_t, ChannelState> declared_;  ///< from the summary, read at open
  /// (chunk offset, record length) of every chunk read, in file order (so sorted): the one
  /// state that grows with the file, 16 bytes per chunk, to check the summary's Chunk Indexes.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> chunk_lengths_;
  std::map<std::uint16_t, std::uint64_t> messages_per_channel_;
  std::uint64_t messages_read_ = 0;
  std::uint32_t attachments_read_ = 0;
  std::uint32_t metadata_read_ = 0;

  Staged staged_ = Staged::kNothing;
  std::shared_ptr<std::vector<std::uint8_t>> staged_content_;
  std::uint64_t staged_offset_ = 0;
  std::uint64_t staged_time_ = 0;
  std::priority_queue<Held, std::vector<Held>, std::greater<>> held_;
  std::uint64_t order_ = 0;

  Held current_;
  BagMessage message_;
  std::string message_where_;
  std::int64_t last_log_time_ = INT64_MIN;
  StreamReport report_;
};

}  // namespace camstick::ros2
