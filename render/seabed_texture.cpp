#include "render/seabed_texture.h"

#include <algorithm>
#include <cmath>

namespace camstick::render {
namespace {

std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1) at lattice point (i, j) of `octave`.
double lattice(std::int64_t i, std::int64_t j, int octave, std::uint64_t seed) {
  const std::uint64_t h = mix64(seed ^ mix64(static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ULL ^
                                             mix64(static_cast<std::uint64_t>(j) +
                                                   0x632BE59BD9B4E019ULL * static_cast<std::uint64_t>(octave + 1))));
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

double smooth(double t) { return t * t * (3.0 - 2.0 * t); }

double value_noise(double x, double y, int octave, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
  const double sx = smooth(x - fx), sy = smooth(y - fy);
  const double a = lattice(i, j, octave, seed), b = lattice(i + 1, j, octave, seed);
  const double c = lattice(i, j + 1, octave, seed), d = lattice(i + 1, j + 1, octave, seed);
  return (a + (b - a) * sx) * (1.0 - sy) + (c + (d - c) * sx) * sy;
}

}  // namespace

SeabedTexture make_seabed_texture(int width, int height, double size_x_m, double size_y_m, double feature_size_m,
                                  std::uint64_t seed) {
  SeabedTexture tex;
  tex.width = width;
  tex.height = height;
  tex.value.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  const int octaves = 5;
  for (int r = 0; r < height; ++r) {
    const double y = (r + 0.5) / height * size_y_m;
    for (int c = 0; c < width; ++c) {
      const double x = (c + 0.5) / width * size_x_m;
      double sum = 0.0, norm = 0.0, amplitude = 1.0, scale = 1.0 / feature_size_m;
      for (int o = 0; o < octaves; ++o) {
        sum += amplitude * value_noise(x * scale, y * scale, o, seed);
        norm += amplitude;
        amplitude *= 0.55;
        scale *= 2.1;
      }
      double v = sum / norm;  // sand: around 0.5
      // Pebbles: where a coarse noise is high, a darker or brighter patch.
      const double pebble = value_noise(x * 2.5 / feature_size_m, y * 2.5 / feature_size_m, 11, seed);
      if (pebble > 0.78) v = pebble > 0.86 ? 0.25 : 0.95;
      tex.value[static_cast<size_t>(r) * width + c] =
          static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(0.25 + 0.75 * v, 0.25, 1.0)));
    }
  }
  return tex;
}

}  // namespace camstick::render
