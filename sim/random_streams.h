#pragma once
/// One seeded random stream per (dataset seed, noise source, device): changing or adding
/// one source never reshuffles another (after OpenVINS' per-source generators). The
/// stream seed is a fixed hash (FNV-1a + splitmix64) of the names, so it is the same on
/// every platform and thread count.
#include <cstdint>
#include <random>
#include <string_view>

namespace camstick::sim {

/// Seed for the stream `source` of `device` (0 for device-less sources).
std::uint64_t stream_seed(std::uint64_t dataset_seed, std::string_view source, int device);

/// A generator seeded by stream_seed.
inline std::mt19937_64 make_stream(std::uint64_t dataset_seed, std::string_view source,
                                   int device) {
  return std::mt19937_64(stream_seed(dataset_seed, source, device));
}

/// Standard normal draws that do not depend on the standard library's
/// normal_distribution (whose algorithm is implementation-defined): Box–Muller on
/// 53-bit uniforms, so that files are identical across compilers.
double standard_normal(std::mt19937_64& rng);
/// Uniform in [0, 1) with 53 random bits.
double uniform01(std::mt19937_64& rng);

}  // namespace camstick::sim
