#include "drivers/ros2/chunk_compression.h"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <memory>

#include "core/errors.h"

namespace camstick::ros2::mcap {

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  // zlib takes uInt lengths: feed a large span in pieces.
  const std::uint8_t* p = bytes.data();
  std::size_t left = bytes.size();
  uLong value = crc;
  while (left > 0) {
    const uInt piece = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
    value = ::crc32(value, p, piece);
    p += piece;
    left -= piece;
  }
  return static_cast<std::uint32_t>(value);
}

namespace {

[[noreturn]] void damaged(std::string_view where, const std::string& what) {
  throw InputError(std::string(where) + ": " + what);
}

void zstd_decompress(std::span<const std::uint8_t> in, std::uint64_t size, std::vector<std::uint8_t>& out,
                     std::string_view where) {
  out.resize(size);
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(n)) damaged(where, std::string("zstd chunk does not decompress: ") + ZSTD_getErrorName(n));
  if (n != size) {
    damaged(where, "zstd chunk decompresses to " + std::to_string(n) + " bytes (its uncompressed_size says " +
                       std::to_string(size) + ")");
  }
}

void lz4_decompress(std::span<const std::uint8_t> in, std::uint64_t size, std::vector<std::uint8_t>& out,
                    std::string_view where) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) {
    throw std::runtime_error("liblz4: cannot create a decompression context");
  }
  const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> context(raw,
                                                                                     &LZ4F_freeDecompressionContext);
  out.resize(size);
  std::size_t read = 0;
  std::size_t written = 0;
  std::size_t hint = 1;
  while (hint != 0) {
    if (read == in.size()) damaged(where, "lz4 chunk ends inside its frame");
    std::size_t in_bytes = in.size() - read;
    std::size_t out_bytes = out.size() - written;
    hint = LZ4F_decompress(context.get(), out.data() + written, &out_bytes, in.data() + read, &in_bytes, nullptr);
    if (LZ4F_isError(hint)) damaged(where, std::string("lz4 chunk does not decompress: ") + LZ4F_getErrorName(hint));
    read += in_bytes;
    written += out_bytes;
    if (in_bytes == 0 && out_bytes == 0 && hint != 0) {
      damaged(where, "lz4 chunk decompresses to more than its uncompressed_size of " + std::to_string(size) + " bytes");
    }
  }
  if (written != size || read != in.size()) {
    damaged(where, "lz4 chunk decompresses to " + std::to_string(written) + " bytes from " + std::to_string(read) +
                       " of its " + std::to_string(in.size()) + " (expected " + std::to_string(size) +
                       " bytes from all of them)");
  }
}

}  // namespace

void decompress_chunk(std::string_view compression, std::span<const std::uint8_t> compressed,
                      std::uint64_t uncompressed_size, std::vector<std::uint8_t>& out, std::string_view where) {
  if (compression.empty()) {
    if (compressed.size() != uncompressed_size) {
      damaged(where, "uncompressed chunk of " + std::to_string(compressed.size()) +
                         " bytes (its uncompressed_size says " + std::to_string(uncompressed_size) + ")");
    }
    out.assign(compressed.begin(), compressed.end());
  } else if (compression == "zstd") {
    zstd_decompress(compressed, uncompressed_size, out, where);
  } else if (compression == "lz4") {
    lz4_decompress(compressed, uncompressed_size, out, where);
  } else {
    damaged(where, "chunk compression '" + std::string(compression) + "' (expected \"\", \"zstd\" or \"lz4\")");
  }
}

std::vector<std::uint8_t> zstd_compress(std::span<const std::uint8_t> data, int level) {
  std::vector<std::uint8_t> out(ZSTD_compressBound(data.size()));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), level);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

}  // namespace camstick::ros2::mcap
