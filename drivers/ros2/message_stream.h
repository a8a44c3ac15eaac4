#pragma once
/// One interface over every ROS 2 recording camstick reads (an MCAP file, a rosbag2
/// sqlite3 .db3, a rosbag2 directory of either) and one over the ones it writes. The
/// dataset import pulls messages one at a time: memory is bounded by the reader's
/// working set (an MCAP chunk, an sqlite row), never by the recording's length.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/ros2/decoded_message.h"
#include "drivers/ros2/qos_profile.h"

namespace camstick::ros2 {

/// One recorded message. The views stay valid until the stream's next call of next().
struct BagMessage {
  std::string_view topic;      ///< "/tf"
  std::string_view type_name;  ///< "tf2_msgs/msg/TFMessage"
  /// When the recorder received it (ns since the epoch of the recording's clock):
  /// MCAP log_time, the sqlite3 messages.timestamp.
  std::int64_t log_time_ns = 0;
  /// When it was published (MCAP publish_time; sqlite3 has none: = log_time_ns).
  std::int64_t publish_time_ns = 0;
  std::span<const std::uint8_t> cdr;  ///< the CDR message, encapsulation header included
  /// "FILE: Message at offset N on '/tf'" / "FILE: messages row N on '/tf'", for errors.
  std::string_view where;

  /// The message decoded by its type (decoded_message.h); InputError naming `where` for an
  /// unknown type or malformed CDR.
  DecodedMessage decode() const;
};

/// A topic the recording declares.
struct TopicInfo {
  std::string name;
  std::string type_name;
  std::string serialization_format;  ///< "cdr"
  /// rosbag2's offered_qos_profiles text, as recorded ("" when absent).
  std::string offered_qos_profiles;
  std::string type_description_hash;  ///< "RIHS01_..." when recorded, else ""
  std::string message_definition;     ///< the schema text when the file has one
};

/// What a reader met besides messages: every message it could not deliver is accounted
/// for here, never silently dropped.
struct StreamReport {
  std::uint64_t messages = 0;  ///< delivered so far
  /// Bytes at the end of a cut file (recorder killed) that held no complete record.
  std::uint64_t bytes_lost = 0;
  /// Messages delivered with a log time earlier than the one before (file order kept).
  std::uint64_t out_of_order = 0;
  std::vector<std::string> warnings;  ///< one line each, naming the file
};

class MessageStream {
 public:
  virtual ~MessageStream() = default;
  /// The next message, or nullptr at the end. Throws InputError naming file, record
  /// and what was expected for damaged input (a cut file is not damage: see report()).
  virtual const BagMessage* next() = 0;
  /// The topics declared so far (an MCAP file without summary declares them as it goes).
  virtual std::vector<TopicInfo> topics() const = 0;
  virtual const StreamReport& report() const = 0;
  /// How much of the recording has been read, 0..1 (for progress and an ETA): MCAP by
  /// bytes, sqlite3 by rows; < 0 when unknown.
  virtual double fraction_read() const { return -1.0; }
};

/// A topic to write: each gets its type's full definition (message_definitions.h).
struct TopicSpec {
  std::string name;       ///< "/tf"
  std::string type_name;  ///< "tf2_msgs/msg/TFMessage"; must have a definition
  QosProfile qos;         ///< what the recorder saw offered (qos_profile.h)
};

class BagWriter {
 public:
  virtual ~BagWriter() = default;
  /// Declares a topic before its first message; InputError for a duplicate or a type
  /// without a definition.
  virtual void add_topic(const TopicSpec& topic) = 0;
  /// One message of a declared topic: `cdr` with its encapsulation header, log time =
  /// receive time (ns since the epoch).
  virtual void write(std::string_view topic, std::int64_t log_time_ns, std::span<const std::uint8_t> cdr) = 0;
  /// Finishes the file(s): index, summary, metadata. Nothing is complete before.
  virtual void close() = 0;
};

/// Opens a recording by what `path` is: a `.mcap` file, a `.db3` file, or a rosbag2
/// directory (bag_directory.h). InputError when it is none of those.
std::unique_ptr<MessageStream> open_recording(const std::filesystem::path& path);

}  // namespace camstick::ros2
