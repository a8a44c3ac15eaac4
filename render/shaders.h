#pragma once
/// GLSL 4.50 sources of the renderer, specialised per surface kind and scene by
/// preprocessor definitions (llvmpipe executes every branch of a shader under a mask,
/// so a feature that is off must be compiled out, not skipped at run time).
#include <string>

namespace camstick::render {

/// Compile-time configuration of one program.
struct ShaderConfig {
  enum class Kind { background, floor, wall, plate };
  Kind kind = Kind::wall;
  bool geometry = false;      ///< write plate coordinates, face code and distance instead of colour
  bool interpolated = false;  ///< geometry only: plate coordinates interpolated per vertex (comparison)
  bool distorted = false;     ///< any k_i != 0: Newton iterations in the unprojection
  bool water = false;
  bool sun = false;
  int lights = 0;             ///< co-moving lights (0..4)
  bool light_scatter = false; ///< backscatter of the lights from the look-up volume
  bool seabed = false;
  bool noise = false;
  bool srgb = true;
  int supersampling = 1;      ///< k x k samples per pixel on plates
};

/// Vertex shader: the fisheye projection of each mesh vertex (fixes coverage only; every
/// fragment recomputes its ray exactly).
std::string surface_vertex_shader(const ShaderConfig& config);
/// Fragment shader of a planar surface (or of the background for Kind::background).
std::string surface_fragment_shader(const ShaderConfig& config);

}  // namespace camstick::render
