#pragma once
// Hand-assembled MCAP files for the reader's tests: records in any order, damaged or
// cut, through the record serialisers (drivers/ros2/mcap_records.h).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "drivers/ros2/chunk_compression.h"
#include "drivers/ros2/mcap_records.h"
#include "drivers/ros2/message_codec.h"
#include "drivers/ros2/message_definitions.h"

namespace camstick::ros2::testing {

using Bytes = std::vector<std::uint8_t>;

inline mcap::Schema ros2_schema(std::uint16_t id, const std::string& type) {
  return mcap::Schema{id, type, "ros2msg", full_message_definition(type)};
}

inline mcap::Channel cdr_channel(std::uint16_t id, std::uint16_t schema, const std::string& topic) {
  return mcap::Channel{id, schema, topic, "cdr", {}};
}

/// A Vector3 message whose x is `x` at log time `t`.
inline Bytes vector3_message(std::uint16_t channel, std::uint64_t t, double x) {
  static thread_local Bytes payload;
  payload = encode_cdr(msg::Vector3{x, 0, 0});
  Bytes out;
  mcap::serialize(out, mcap::Message{channel, 0, t, t, payload});
  return out;
}

/// A Chunk record holding `records`, compressed by `compression` ("" or "zstd").
inline Bytes chunk_of(const Bytes& records, std::uint64_t start, std::uint64_t end, const std::string& compression = "",
                      bool with_crc = true) {
  Bytes compressed = compression == "zstd" ? mcap::zstd_compress(records, 3) : records;
  mcap::Chunk c;
  c.message_start_time = start;
  c.message_end_time = end;
  c.uncompressed_size = records.size();
  c.uncompressed_crc = with_crc ? mcap::crc32(records) : 0;
  c.compression = compression;
  c.records = compressed;
  Bytes out;
  mcap::serialize(out, c);
  return out;
}

class RawMcap {
 public:
  RawMcap() {
    bytes_.assign(mcap::kMagic.begin(), mcap::kMagic.end());
    mcap::serialize(bytes_, mcap::Header{"ros2", "test"});
  }
  template <typename Record>
  RawMcap& add(const Record& r) {
    mcap::serialize(bytes_, r);
    return *this;
  }
  RawMcap& raw(const Bytes& b) {
    bytes_.insert(bytes_.end(), b.begin(), b.end());
    return *this;
  }
  /// Data End (with the data CRC), an empty summary, Footer and magic.
  RawMcap& close() {
    mcap::serialize(bytes_, mcap::DataEnd{mcap::crc32(bytes_)});
    mcap::serialize(bytes_, mcap::Footer{0, 0, 0});
    bytes_.insert(bytes_.end(), mcap::kMagic.begin(), mcap::kMagic.end());
    return *this;
  }
  Bytes& bytes() { return bytes_; }
  std::filesystem::path write(const std::filesystem::path& path) const {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes_.data()), static_cast<std::streamsize>(bytes_.size()));
    return path;
  }

 private:
  Bytes bytes_;
};

inline Bytes read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

inline void write_file(const std::filesystem::path& path, const Bytes& b) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

}  // namespace camstick::ros2::testing
