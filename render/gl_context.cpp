#include "render/gl_context.h"

#include <fmt/format.h>

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/glcorearb.h>

#include <stdexcept>

#include "core/errors.h"

namespace camstick::render {

GlContext::GlContext(int width_px, int height_px) : width_(width_px), height_(height_px) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                            OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: no OpenGL 4.5 core context (Mesa llvmpipe 20+ needed)");
  // The limits are only known once a context exists: make it current on a 1x1 buffer.
  buffer_.assign(4, 0);
  make_current();
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  GLint max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  const int limit = std::min<int>(max_size, std::min(max_viewport[0], max_viewport[1]));
  if (width_px < 1 || height_px < 1 || width_px > limit || height_px > limit) {
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
    context_ = nullptr;
    throw InputError(fmt::format("image size {} x {} px cannot be rendered (expected 1..{} px per side)",
                                 width_px, height_px, limit));
  }
  buffer_.assign(static_cast<size_t>(width_px) * static_cast<size_t>(height_px) * 4, 0);
  make_current();
}

GlContext::~GlContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void GlContext::make_current() {
  const int w = buffer_.size() == 4 ? 1 : width_;
  const int h = buffer_.size() == 4 ? 1 : height_;
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, w, h)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

namespace {

GLuint compile_shader(GLenum type, const std::string& source) {
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(fmt::format("GLSL {} shader does not compile: {}",
                                         type == GL_VERTEX_SHADER ? "vertex" : "fragment", log));
  }
  return shader;
}

}  // namespace

unsigned compile_program(const std::string& vertex_source, const std::string& fragment_source) {
  const GLuint vs = compile_shader(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile_shader(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(fmt::format("GLSL program does not link: {}", log));
  }
  return program;
}

}  // namespace camstick::render
