#pragma once
/// The compressions of MCAP chunks (the MCAP registry: "" none, "zstd" a Zstandard
/// frame, "lz4" an LZ4 frame — the frame format, not a raw LZ4 block), through Debian's
/// libzstd and liblz4, and the CRC32 (IEEE 802.3, as zlib computes it) MCAP uses.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace camstick::ros2::mcap {

/// CRC32 of `bytes` continuing from `crc` (0 to start).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

/// Decompresses `compressed` into `out`, which must come out exactly `uncompressed_size`
/// bytes; InputError naming `where` for an unknown compression (listing the known ones),
/// a damaged frame or a size other than the declared one.
void decompress_chunk(std::string_view compression, std::span<const std::uint8_t> compressed,
                      std::uint64_t uncompressed_size, std::vector<std::uint8_t>& out, std::string_view where);

/// A Zstandard frame of `data` (its content size recorded) at `level` (1..19).
std::vector<std::uint8_t> zstd_compress(std::span<const std::uint8_t> data, int level);

}  // namespace camstick::ros2::mcap
