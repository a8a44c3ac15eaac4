#include "sim/random_streams.h"

#include <cmath>

namespace camstick::sim {

std::uint64_t stream_seed(std::uint64_t dataset_seed, std::string_view source, int device) {
  std::uint64_t hash = 14695981039346656037ULL;  // FNV-1a 64
  for (unsigned char c : source) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  std::uint64_t z = dataset_seed ^ hash ^ (static_cast<std::uint64_t>(device) << 56);
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double standard_normal(std::mt19937_64& rng) {
  // Box–Muller, one value per call (the second is discarded so that a stream's n-th draw
  // never depends on how earlier draws were consumed).
  double u1 = uniform01(rng);
  while (u1 <= 0.0) u1 = uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace camstick::sim
