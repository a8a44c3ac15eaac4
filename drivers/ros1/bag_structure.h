#pragma once
/// The record structure of a rosbag 2.0 file, checked before librosbag reads it.
/// librosbag trusts the lengths it reads: a damaged header length makes it allocate
/// gigabytes (found by tests/fuzz/rosbag_fuzz.cpp), which is not an error message. The
/// check walks every record (format: wiki.ros.org/Bags/Format/2.0): after the magic
/// "#ROSBAG V2.0\n", records of header length (4 bytes, little endian), header fields
/// (each a 4-byte length and "name=value"), data length and data; inside an uncompressed
/// chunk the same records again; a connection record's data is a header too. It refuses
/// a length beyond what holds it, a record without an "op" field, a compressed chunk
/// claiming more than kMaxChunkBytes, and an index record whose count does not fit its
/// data or whose entries do not point at a message record of the chunk before it
/// (librosbag parses a header wherever an entry points, and ros::Header::parse reads past
/// a damaged one). Plain C++, no ROS.
#include <cstdint>
#include <filesystem>

namespace camstick::drivers {

/// Largest uncompressed chunk accepted (bytes); librosbag writes 768 KiB chunks.
inline constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;

/// Throws InputError "FILE: byte N: ..." naming the first damaged record.
void check_bag_structure(const std::filesystem::path& bag);

}  // namespace camstick::drivers
