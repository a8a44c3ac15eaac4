#pragma once
/// A procedural seabed for the tank floor: sand-like multi-octave value noise with
/// scattered pebbles, from integer hashes of the seed (the same texture on every
/// platform). Values are albedo factors in [0.25, 1].
#include <cstdint>
#include <vector>

namespace camstick::render {

struct SeabedTexture {
  int width = 0, height = 0;       ///< texels; the texture spans the whole floor
  std::vector<std::uint8_t> value; ///< row-major, row 0 at floor y = -size_y / 2; 255 = factor 1
};

/// A texture of `width` x `height` texels over a floor of `size_x_m` x `size_y_m`, with
/// features up to `feature_size_m` (m).
SeabedTexture make_seabed_texture(int width, int height, double size_x_m, double size_y_m,
                                  double feature_size_m, std::uint64_t seed);

}  // namespace camstick::render
