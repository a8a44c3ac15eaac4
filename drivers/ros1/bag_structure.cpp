#include "drivers/ros1/bag_structure.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "core/errors.h"

namespace camstick::drivers {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
constexpr std::uint8_t kOpMessageData = 0x02, kOpChunk = 0x05, kOpIndexData = 0x04, kOpChunkInfo = 0x06,
                       kOpConnection = 0x07;
/// Largest record header read (bytes): real ones hold a few fields (< 1 KiB).
constexpr std::uint32_t kMaxHeaderBytes = 1u << 20;

struct Header {
  std::optional<std::uint8_t> op;
  std::string compression;
  std::optional<std::uint32_t> size, count, ver;
};

class Walker {
 public:
  // Reads by seeking, never the whole file: a bag with images may be many gigabytes.
  Walker(const std::filesystem::path& bag, std::ifstream& in) : bag_(bag), in_(in) {}

  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InputError(fmt::format("{}: byte {}: {} (expected a rosbag 2.0 record structure; the file is damaged)",
                                 bag_.string(), at, what));
  }

  std::string bytes(std::size_t at, std::size_t n) const {
    std::string out(n, '\0');
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    if (!in_.read(out.data(), static_cast<std::streamsize>(n))) fail(at, "cannot read");
    return out;
  }

  std::uint32_t u32(std::size_t at, std::size_t end) const {
    if (at > end || end - at < 4) fail(at, "a length runs past the end");
    const std::string b = bytes(at, 4);
    std::uint32_t v;
    std::memcpy(&v, b.data(), 4);  // little endian, as this machine
    return v;
  }

  Header header(std::size_t at, std::size_t end) const {
    const std::string text = bytes(at, end - at);
    Header h;
    std::size_t k = 0;
    while (k < text.size()) {
      if (text.size() - k < 4) fail(at + k, "a header field length runs past the header");
      std::uint32_t n;
      std::memcpy(&n, text.data() + k, 4);
      if (n > text.size() - k - 4)
        fail(at + k, fmt::format("a header field of {} bytes in {} left", n, text.size() - k - 4));
      const std::string_view field = std::string_view(text).substr(k + 4, n);
      const std::size_t eq = field.find('=');
      if (eq == std::string_view::npos) fail(at + k, "a header field without '='");
      const std::string_view name = field.substr(0, eq), value = field.substr(eq + 1);
      const auto read_u32 = [&](std::optional<std::uint32_t>& out) {
        if (value.size() != 4)
          fail(at + k, fmt::format("header field '{}' of {} bytes (expected 4)", name, value.size()));
        std::uint32_t v;
        std::memcpy(&v, value.data(), 4);
        out = v;
      };
      if (name == "op") {
        if (value.size() != 1) fail(at + k, "an op field that is not one byte");
        h.op = static_cast<std::uint8_t>(value[0]);
      } else if (name == "compression") {
        h.compression = std::string(value);
      } else if (name == "size") {
        read_u32(h.size);
      } else if (name == "count") {
        read_u32(h.count);
      } else if (name == "ver") {
        read_u32(h.ver);
      }
      k += 4 + n;
    }
    return h;
  }

  /// The records in [at, end); inside an uncompressed chunk as well, whose message records'
  /// offsets (from `at`) go to `message_offsets`. An index record follows its chunk, and
  /// librosbag parses a message header wherever an index entry points: so each entry must
  /// point at a message record of the chunk before it (uncompressed), or inside it.
  void records(std::size_t at, std::size_t end, std::set<std::uint32_t>* message_offsets = nullptr) const {
    const std::size_t base = at;
    bool after_chunk = false;
    std::uint32_t chunk_size = 0;
    std::optional<std::set<std::uint32_t>> chunk_messages;  // empty when compressed
    while (at < end) {
      const std::size_t start = at;
      const std::uint32_t header_length = u32(at, end);
      if (header_length > end - at - 4 || header_length > kMaxHeaderBytes) {
        fail(start, fmt::format("a record header of {} bytes in {} left", header_length, end - at - 4));
      }
      const Header h = header(at + 4, at + 4 + header_length);
      if (!h.op) fail(start, "a record without an op field");
      if (message_offsets && *h.op == kOpMessageData) message_offsets->insert(static_cast<std::uint32_t>(start - base));
      at += 4 + header_length;
      const std::uint32_t data_length = u32(at, end);
      if (static_cast<std::size_t>(data_length) > end - at - 4) {
        fail(start, fmt::format("record data of {} bytes in {} left", data_length, end - at - 4));
      }
      at += 4;
      if (*h.op == kOpChunk) {
        if (!h.size) fail(start, "a chunk without its size");
        after_chunk = true;
        chunk_size = *h.size;
        chunk_messages.reset();
        if (h.compression == "none") {
          if (*h.size != data_length)
            fail(start, fmt::format("an uncompressed chunk of size {} holding {} bytes", *h.size, data_length));
          chunk_messages.emplace();
          records(at, at + data_length, &*chunk_messages);
        } else if (*h.size > kMaxChunkBytes) {
          fail(start, fmt::format("a {} chunk claiming {} bytes (at most {})", h.compression, *h.size, kMaxChunkBytes));
        }
      } else if (*h.op == kOpConnection) {
        // Its data is a header too (topic, type, md5sum, definition), which librosbag
        // parses with ros::Header::parse, which reads past a field that outgrows it.
        header(at, at + data_length);
      } else if (*h.op == kOpIndexData || *h.op == kOpChunkInfo) {
        // Index data 1: 12 bytes per message; chunk info 1: 8 bytes per connection.
        const std::uint64_t entry = *h.op == kOpIndexData ? 12 : 8;
        if (!h.count || static_cast<std::uint64_t>(*h.count) * entry > data_length) {
          fail(start, fmt::format("an index record whose count does not fit its {} data bytes", data_length));
        }
        if (*h.op == kOpIndexData && h.ver == 1u) {
          if (!after_chunk) fail(start, "an index record before any chunk");
          const std::string entries = bytes(at, static_cast<std::size_t>(*h.count) * 12);
          for (std::uint32_t i = 0; i < *h.count; ++i) {
            std::uint32_t offset;
            std::memcpy(&offset, entries.data() + 12 * i + 8, 4);
            const bool points_at_message = chunk_messages ? chunk_messages->count(offset) > 0 : offset < chunk_size;
            if (!points_at_message) {
              fail(start, fmt::format("index entry {} points at byte {} of its chunk, where no message record begins",
                                      i, offset));
            }
          }
        }
      }
      at += data_length;
    }
  }

 private:
  const std::filesystem::path& bag_;
  std::ifstream& in_;
};

}  // namespace

void check_bag_structure(const std::filesystem::path& bag) {
  std::ifstream in(bag, std::ios::binary);
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(bag, error);
  if (!in || error) throw InputError(fmt::format("{}: cannot read (expected a rosbag file)", bag.string()));
  std::string magic(kMagic.size(), '\0');
  if (!in.read(magic.data(), static_cast<std::streamsize>(magic.size())) || magic != kMagic) {
    throw InputError(fmt::format("{}: not a rosbag 2.0 file (expected it to begin with '#ROSBAG V2.0')", bag.string()));
  }
  const Walker walker(bag, in);
  walker.records(kMagic.size(), static_cast<std::size_t>(size));
}

}  // namespace camstick::drivers
