#pragma once
/// rosbag2 directories: what `ros2 bag record -o DIR` leaves (metadata.yaml and the
/// storage files it lists in relative_file_paths: DIR_0.db3, DIR_1.db3 ... or .mcap), read
/// as one stream, file after file (rosbag2 splits a recording by time, so the files follow
/// each other). A directory without metadata.yaml (a recorder killed before writing it) is
/// read too: its .db3 or .mcap files in the order of their numeric suffix, with a warning.
/// Refused with an InputError naming the directory: rosbag2's own compression (file or
/// message mode; `ros2 bag convert` undoes it), a listed file that is missing, a storage
/// other than sqlite3 and mcap, a directory mixing both, or one holding neither.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/ros2/bag_metadata.h"
#include "drivers/ros2/mcap_writer.h"
#include "drivers/ros2/message_stream.h"

namespace camstick::ros2 {

class BagDirectoryReader final : public MessageStream {
 public:
  explicit BagDirectoryReader(const std::filesystem::path& directory);

  const BagMessage* next() override;
  std::vector<TopicInfo> topics() const override;
  const StreamReport& report() const override { return report_; }
  /// By the files' sizes: those read, and the fraction of the one being read.
  double fraction_read() const override;
  /// The files read, in order.
  const std::vector<std::filesystem::path>& files() const { return files_; }
  /// metadata.yaml when the directory has one.
  const std::optional<BagMetadata>& metadata() const { return metadata_; }

 private:
  std::unique_ptr<MessageStream> open_file(const std::filesystem::path& file) const;
  void finish_current();

  std::filesystem::path directory_;
  std::optional<BagMetadata> metadata_;
  std::vector<std::filesystem::path> files_;
  std::size_t next_file_ = 0;
  std::vector<std::uintmax_t> sizes_;
  std::unique_ptr<MessageStream> current_;
  std::vector<TopicInfo> seen_topics_;
  StreamReport report_;
};

enum class BagStorage { kSqlite3, kMcap };

/// Writes a rosbag2 directory `directory` (created; InputError if it exists and is not
/// empty): one storage file NAME_0.db3 (or .mcap) and, on close(), metadata.yaml
/// (version 5) with the per-topic and per-file counts and times `ros2 bag info` shows.
/// NAME is `bag_name`, or the directory's own name when empty (ros2 bag record -o NAME);
/// a bag written into a staging directory that is renamed later passes its final name.
class BagDirectoryWriter final : public BagWriter {
 public:
  BagDirectoryWriter(const std::filesystem::path& directory, BagStorage storage, McapWriterOptions mcap = {},
                     std::string bag_name = "");
  ~BagDirectoryWriter() override;

  void add_topic(const TopicSpec& topic) override;
  void write(std::string_view topic, std::int64_t log_time_ns, std::span<const std::uint8_t> cdr) override;
  void close() override;
  /// The metadata close() writes (complete once closed).
  const BagMetadata& metadata() const { return metadata_; }

 private:
  std::filesystem::path directory_;
  BagStorage storage_;
  std::unique_ptr<BagWriter> file_;
  BagMetadata metadata_;
  std::int64_t first_ns_ = 0;
  std::int64_t last_ns_ = 0;
  bool closed_ = false;
};

}  // namespace camstick::ros2
