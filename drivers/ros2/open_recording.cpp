// open_recording() and BagMessage::decode() (message_stream.h).
#include <cstring>
#include <fstream>

#include "core/errors.h"
#include "drivers/ros2/bag_directory.h"
#include "drivers/ros2/mcap_reader.h"
#include "drivers/ros2/message_stream.h"
#include "drivers/ros2/sqlite_bag_reader.h"

namespace camstick::ros2 {

DecodedMessage BagMessage::decode() const { return decode_message(type_name, cdr, where); }

std::unique_ptr<MessageStream> open_recording(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) return std::make_unique<BagDirectoryReader>(path);
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string() + ": no such file or directory");
  // By content, so that a renamed file is still recognised.
  char start[16] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(start, sizeof start);
  if (std::memcmp(start, "\x89MCAP0\r\n", 8) == 0) return std::make_unique<McapReader>(path);
  if (std::memcmp(start, "SQLite format 3", 16) == 0) return std::make_unique<SqliteBagReader>(path);
  throw InputError(path.string() +
                   ": neither an MCAP file nor an sqlite3 database (expected a ROS 2 recording: .mcap, .db3 or a "
                   "rosbag2 directory)");
}

}  // namespace camstick::ros2
