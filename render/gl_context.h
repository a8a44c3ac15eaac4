#pragma once
/// An off-screen OpenGL 4.5 core context on Mesa's OSMesa (llvmpipe): no display, no
/// libGL. The context draws into a BGRA8 buffer in this object's memory (row 0 first),
/// so a finished frame needs no separate read-back. OSMesa binds a context to the
/// calling thread: every GL call on a context's objects must follow its make_current().
/// The buffer has a 24-bit depth buffer beside it.
#include <cstdint>
#include <string>
#include <vector>

namespace camstick::render {

class GlContext {
 public:
  /// Creates the context and its width x height (px) colour buffer; throws
  /// std::runtime_error when OSMesa cannot give OpenGL 4.5 core or the size exceeds the
  /// driver's limit (InputError for the size, naming it).
  GlContext(int width_px, int height_px);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  void make_current();
  int width() const { return width_; }
  int height() const { return height_; }
  /// The colour buffer, BGRA8, width*height*4 bytes, row 0 = the first image row.
  const std::uint8_t* pixels() const { return buffer_.data(); }

 private:
  void* context_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
};

/// Compiles and links a program from GLSL sources; throws std::runtime_error with the
/// compiler's log on failure. Returns the GL program name.
unsigned compile_program(const std::string& vertex_source, const std::string& fragment_source);

}  // namespace camstick::render
