#include "render/fisheye_renderer.h"

#include <fmt/format.h>

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GL/osmesa.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <map>
#include <stdexcept>

#include "core/errors.h"
#include "core/vision/aruco_dictionary.h"
#include "render/gl_context.h"
#include "render/light_scatter_table.h"
#include "render/seabed_texture.h"
#include "render/shaders.h"
#include "render/surface_mesh.h"

namespace camstick::render {
namespace {

constexpr int kMaxMarkersPerFace = 4;
constexpr vision::Face kFaces[3] = {vision::Face::xy, vision::Face::yz, vision::Face::zx};
// Mesh cells: small enough that the fisheye image of a cell's edge bows by well under
// its margin at the closest range the camera comes to a surface (a few cm).
constexpr double kTankCellM = 0.05, kTankMarginM = 0.02;
constexpr double kPlateCellM = 0.01, kPlateMarginM = 0.01;

int face_index(vision::Face face) { return face == vision::Face::xy ? 0 : face == vision::Face::yz ? 1 : 2; }

// Linear albedos: matte white plate and black ink, a grey plate back, grey-blue tank
// walls, a sand-coloured floor; a dark room around the tank.
const Eigen::Vector3f kWhite(0.85f, 0.85f, 0.85f);
const Eigen::Vector3f kBack(0.35f, 0.35f, 0.35f);
const Eigen::Vector3f kWall(0.45f, 0.50f, 0.55f);
const Eigen::Vector3f kFloor(0.60f, 0.55f, 0.45f);
const Eigen::Vector3f kBackground(0.02f, 0.02f, 0.02f);

struct MarkerDraw {
  Eigen::Vector2f center;  ///< in the plate's coordinates (m)
  std::uint32_t code[2] = {0, 0};
};

struct SurfaceDraw {
  PlanarSurface surface;
  std::vector<MarkerDraw> markers;
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
};

ShaderConfig::Kind shader_kind(PlanarSurface::Kind kind) {
  switch (kind) {
    case PlanarSurface::Kind::floor: return ShaderConfig::Kind::floor;
    case PlanarSurface::Kind::wall: return ShaderConfig::Kind::wall;
    case PlanarSurface::Kind::plate: return ShaderConfig::Kind::plate;
  }
  return ShaderConfig::Kind::wall;
}

void set3(GLuint program, const char* name, const Eigen::Vector3f& v) {
  glUniform3fv(glGetUniformLocation(program, name), 1, v.data());
}

void set_mat3(GLuint program, const char* name, const Eigen::Matrix3d& m) {
  const Eigen::Matrix3f f = m.cast<float>();
  glUniformMatrix3fv(glGetUniformLocation(program, name), 1, GL_FALSE, f.data());
}

}  // namespace

struct FisheyeRenderer::State {
  FisheyeCamera camera;
  RenderScene scene;
  std::array<Pose, 3> T_B_F;
  GlContext context;
  std::vector<SurfaceDraw> surfaces;
  std::map<std::tuple<int, bool, bool>, GLuint> programs;  ///< (kind, geometry, interpolated)
  GLuint background_vao = 0, seabed = 0, scatter_lut = 0;
  GLuint geometry_fbo = 0, geometry_color = 0, geometry_depth = 0;
  bool light_scatter = false;
  double scatter_range_m = 0.0;

  State(const FisheyeCamera& c, const RenderScene& s) : camera(c), scene(s), context(c.width_px, c.height_px) {}

  ShaderConfig config(ShaderConfig::Kind kind, bool geometry, bool interpolated) const {
    const RenderOptions& o = scene.options;
    ShaderConfig c;
    c.kind = kind;
    c.geometry = geometry;
    c.interpolated = interpolated;
    c.distorted = camera.distortion[0] != 0.0 || camera.distortion[1] != 0.0 || camera.distortion[2] != 0.0 ||
                  camera.distortion[3] != 0.0;
    c.water = !o.water.in_air();
    c.sun = o.sun.enabled;
    c.lights = static_cast<int>(o.lights.size());
    c.light_scatter = light_scatter;
    c.seabed = o.seabed.enabled && kind == ShaderConfig::Kind::floor;
    c.noise = o.sensor.noise_sigma > 0.0;
    c.srgb = o.sensor.encoding == "srgb";
    c.supersampling = o.supersampling;
    return c;
  }

  GLuint program(ShaderConfig::Kind kind, bool geometry, bool interpolated);
  void set_static_uniforms(GLuint program) const;
  void draw(const Pose& T_W_C, bool geometry, bool interpolated, std::uint32_t seed);
};

GLuint FisheyeRenderer::State::program(ShaderConfig::Kind kind, bool geometry, bool interpolated) {
  const auto key = std::make_tuple(static_cast<int>(kind), geometry, interpolated);
  const auto it = programs.find(key);
  if (it != programs.end()) return it->second;
  const ShaderConfig c = config(kind, geometry, interpolated);
  const GLuint p = compile_program(surface_vertex_shader(c), surface_fragment_shader(c));
  set_static_uniforms(p);
  programs[key] = p;
  return p;
}

void FisheyeRenderer::State::set_static_uniforms(GLuint p) const {
  glUseProgram(p);
  const RenderOptions& o = scene.options;
  glUniform2f(glGetUniformLocation(p, "u_focal"), static_cast<float>(camera.fx_px), static_cast<float>(camera.fy_px));
  glUniform2f(glGetUniformLocation(p, "u_center"), static_cast<float>(camera.cx_px), static_cast<float>(camera.cy_px));
  const auto& k = camera.distortion;
  glUniform4f(glGetUniformLocation(p, "u_k"), static_cast<float>(k[0]), static_cast<float>(k[1]),
              static_cast<float>(k[2]), static_cast<float>(k[3]));
  glUniform1f(glGetUniformLocation(p, "u_max_theta"), static_cast<float>(camera.max_incidence_rad));
  glUniform2f(glGetUniformLocation(p, "u_size"), static_cast<float>(camera.width_px),
              static_cast<float>(camera.height_px));
  set3(p, "u_tank",
       Eigen::Vector3f(0.5f * static_cast<float>(o.tank.size_m.x()), 0.5f * static_cast<float>(o.tank.size_m.y()),
                       static_cast<float>(o.tank.size_m.z())));
  glUniform1f(glGetUniformLocation(p, "u_level"), static_cast<float>(o.tank.water_level_m));
  set3(p, "u_c", o.water.attenuation_per_m.cast<float>());
  set3(p, "u_b", o.water.scattering_per_m.cast<float>());
  set3(p, "u_kd", o.water.downwelling_per_m.cast<float>());
  set3(p, "u_sun_E", o.sun.irradiance.cast<float>());
  set3(p, "u_background", kBackground);
  set3(p, "u_albedo_back", kBack);
  for (size_t l = 0; l < o.lights.size(); ++l) {
    set3(p, fmt::format("u_light_I[{}]", l).c_str(), o.lights[l].intensity.cast<float>());
    glUniform1f(glGetUniformLocation(p, fmt::format("u_light_m[{}]", l).c_str()),
                static_cast<float>(beam_exponent(o.lights[l].beam_half_angle_deg * M_PI / 180.0)));
  }
  glUniform1i(glGetUniformLocation(p, "u_seabed_tex"), 0);
  glUniform1i(glGetUniformLocation(p, "u_scatter_lut"), 1);
  glUniform1f(glGetUniformLocation(p, "u_scatter_range_m"), static_cast<float>(scatter_range_m));
  glUniform1f(glGetUniformLocation(p, "u_exposure"), static_cast<float>(o.sensor.exposure));
  glUniform1f(glGetUniformLocation(p, "u_noise"), static_cast<float>(o.sensor.noise_sigma));
  glUniform1f(glGetUniformLocation(p, "u_marker_size"), static_cast<float>(scene.target.marker_size_m));
}

FisheyeRenderer::FisheyeRenderer(const FisheyeCamera& camera, const RenderScene& scene) {
  camera.validate("renderer");
  scene.options.validate("renderer");
  scene.target.validate("renderer");
  state_ = std::make_unique<State>(camera, scene);
  State& s = *state_;
  const RenderOptions& o = scene.options;
  for (int f = 0; f < 3; ++f) {
    Pose T = Pose::Identity();
    T.linear() = vision::face_rotation(kFaces[f]);
    const auto error = o.target_build_error.find(kFaces[f]);
    s.T_B_F[f] = error == o.target_build_error.end() ? T : T * error->second;
  }

  for (const PlanarSurface& wall : tank_surfaces(o.tank.size_m)) s.surfaces.push_back({wall, {}});
  for (int f = 0; f < 3; ++f) {
    SurfaceDraw plate;
    plate.surface.kind = PlanarSurface::Kind::plate;
    plate.surface.T_W_P = scene.T_W_B * s.T_B_F[f];
    plate.surface.bounds = {0.0, 0.0, scene.target.plate_size_m, scene.target.plate_size_m};
    plate.surface.face = f;
    s.surfaces.push_back(plate);
  }
  int bits = 0;
  for (const vision::MarkerPlacement& marker : scene.target.markers) {
    if (!marker.face) {
      throw InputError(
          fmt::format("renderer: target marker {} has no face (expected face: xy|yz|zx to draw it)", marker.id));
    }
    const Eigen::Matrix3d R_B_F = vision::face_rotation(*marker.face);
    if ((marker.T_B_M.linear() - R_B_F).norm() > 1e-9) {
      throw InputError(
          fmt::format("renderer: target marker {} is not aligned with its {} face (expected the face's "
                      "axes, as on the drawing)",
                      marker.id, vision::face_name(*marker.face)));
    }
    SurfaceDraw& plate = s.surfaces[s.surfaces.size() - 3 + face_index(*marker.face)];
    if (static_cast<int>(plate.markers.size()) == kMaxMarkersPerFace) {
      throw InputError(fmt::format("renderer: more than {} markers on the {} face", kMaxMarkersPerFace,
                                   vision::face_name(*marker.face)));
    }
    const Eigen::Vector3d c_F = R_B_F.transpose() * marker.T_B_M.translation();
    const vision::MarkerBits code = vision::marker_bits(scene.target.dictionary, marker.id, "renderer: target");
    bits = code.bits;
    MarkerDraw draw;
    draw.center = c_F.head<2>().cast<float>();
    for (int b = 0; b < code.bits * code.bits; ++b) {
      if (code.white[static_cast<size_t>(b)]) draw.code[b / 32] |= 1u << (b % 32);
    }
    plate.markers.push_back(draw);
  }

  for (SurfaceDraw& d : s.surfaces) {
    const bool plate = d.surface.kind == PlanarSurface::Kind::plate;
    const SurfaceMesh mesh =
        make_surface_mesh(d.surface, plate ? kPlateCellM : kTankCellM, plate ? kPlateMarginM : kTankMarginM);
    glGenVertexArrays(1, &d.vao);
    glBindVertexArray(d.vao);
    glGenBuffers(1, &d.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, d.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &d.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(unsigned)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    d.index_count = static_cast<GLsizei>(mesh.indices.size());
  }
  glGenVertexArrays(1, &s.background_vao);

  if (o.seabed.enabled) {
    // About 1 mm per texel over the paper's tank; trilinear mip-mapping keeps the floor
    // from aliasing (anisotropic filtering would sharpen grazing views but costs
    // llvmpipe 6 ms a frame).
    const int width = 2048;
    const int height = std::max(16, static_cast<int>(std::lround(width * o.tank.size_m.y() / o.tank.size_m.x())));
    const SeabedTexture tex = make_seabed_texture(width, height, o.tank.size_m.x(), o.tank.size_m.y(),
                                                  o.seabed.feature_size_m, o.seabed.seed);
    glGenTextures(1, &s.seabed);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, s.seabed);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, tex.width, tex.height, 0, GL_RED, GL_UNSIGNED_BYTE, tex.value.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 1.0f);
  }
  s.light_scatter = !o.water.in_air() && !o.lights.empty();
  s.scatter_range_m = o.tank.size_m.norm() + 0.1;
  if (s.light_scatter) {
    const LightScatterTable table = make_light_scatter_table(camera, o.lights, o.water, s.scatter_range_m, 96, 72, 48);
    glGenTextures(1, &s.scatter_lut);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_3D, s.scatter_lut);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32F, table.nu, table.nv, table.ns, 0, GL_RGBA, GL_FLOAT, table.rgba.data());
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
      glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
    }
    glActiveTexture(GL_TEXTURE0);
  }
  for (auto kind : {ShaderConfig::Kind::background, ShaderConfig::Kind::floor, ShaderConfig::Kind::wall,
                    ShaderConfig::Kind::plate}) {
    s.program(kind, false, false);
  }
  for (SurfaceDraw& d : s.surfaces) {
    if (d.surface.kind != PlanarSurface::Kind::plate) continue;
    const GLuint p = s.program(ShaderConfig::Kind::plate, false, false);
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "u_bits"), bits);
  }
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("renderer: OpenGL error while setting up the scene");
}

FisheyeRenderer::~FisheyeRenderer() {
  if (!state_) return;
  State& s = *state_;
  s.context.make_current();
  for (SurfaceDraw& d : s.surfaces) {
    glDeleteVertexArrays(1, &d.vao);
    glDeleteBuffers(1, &d.vbo);
    glDeleteBuffers(1, &d.ebo);
  }
  glDeleteVertexArrays(1, &s.background_vao);
  for (GLuint tex : {s.seabed, s.scatter_lut, s.geometry_color, s.geometry_depth}) {
    if (tex) glDeleteTextures(1, &tex);
  }
  if (s.geometry_fbo) glDeleteFramebuffers(1, &s.geometry_fbo);
  for (const auto& [key, program] : s.programs) glDeleteProgram(program);
}

const FisheyeCamera& FisheyeRenderer::camera() const { return state_->camera; }

void FisheyeRenderer::set_exposure(double exposure) {
  if (!(exposure > 0.0)) throw InputError(fmt::format("renderer: exposure {} (expected > 0)", exposure));
  State& s = *state_;
  s.context.make_current();
  s.scene.options.sensor.exposure = exposure;
  for (const auto& [key, program] : s.programs) {
    glUseProgram(program);
    glUniform1f(glGetUniformLocation(program, "u_exposure"), static_cast<float>(exposure));
  }
}

Pose FisheyeRenderer::T_B_F(vision::Face face) const { return state_->T_B_F[face_index(face)]; }

void FisheyeRenderer::State::draw(const Pose& T_W_C, bool geometry, bool interpolated, std::uint32_t seed) {
  const RenderOptions& o = scene.options;
  const Pose T_C_W = T_W_C.inverse();
  const Eigen::Vector3d p_W_C = T_W_C.translation();
  const Eigen::Vector3d half(0.5 * o.tank.size_m.x(), 0.5 * o.tank.size_m.y(), o.tank.water_level_m);
  const bool camera_in_water =
      std::abs(p_W_C.x()) < half.x() && std::abs(p_W_C.y()) < half.y() && p_W_C.z() > 0.0 && p_W_C.z() < half.z();
  const auto set_frame = [&](GLuint p) {
    glUseProgram(p);
    set_mat3(p, "u_R_C_W", T_C_W.linear());
    set3(p, "u_p_C_W", T_C_W.translation().cast<float>());
    set_mat3(p, "u_R_W_C", T_W_C.linear());
    set3(p, "u_p_W_C", p_W_C.cast<float>());
    glUniform1f(glGetUniformLocation(p, "u_camera_in_water"), camera_in_water ? 1.0f : 0.0f);
    glUniform1ui(glGetUniformLocation(p, "u_seed"), seed);
    for (size_t l = 0; l < o.lights.size(); ++l) {
      const Pose T_W_L = T_W_C * o.lights[l].T_C_L;
      set3(p, fmt::format("u_light_p_W[{}]", l).c_str(), T_W_L.translation().cast<float>());
      set3(p, fmt::format("u_light_axis_W[{}]", l).c_str(), T_W_L.linear().col(2).cast<float>());
    }
  };
  glViewport(0, 0, camera.width_px, camera.height_px);
  glClearColor(0.0f, 0.0f, geometry ? -1.0f : 0.0f, geometry ? -1.0f : 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glEnable(GL_CLIP_DISTANCE0);
  if (seabed) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, seabed);
  }
  if (scatter_lut) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_3D, scatter_lut);
    glActiveTexture(GL_TEXTURE0);
  }
  std::map<GLuint, bool> framed;
  const auto draw_surface = [&](const SurfaceDraw& d) {
    const bool plate = d.surface.kind == PlanarSurface::Kind::plate;
    const GLuint p = program(shader_kind(d.surface.kind), geometry, interpolated);
    if (!framed[p]) {
      set_frame(p);
      framed[p] = true;
    }
    glUseProgram(p);
    const Pose T_P_C = d.surface.T_W_P.inverse() * T_W_C;
    set_mat3(p, "u_R_P_C", T_P_C.linear());
    set3(p, "u_p_P_C", T_P_C.translation().cast<float>());
    set3(p, "u_n_W", d.surface.T_W_P.linear().col(2).cast<float>());
    const Eigen::Vector4f bounds = d.surface.bounds.cast<float>();
    glUniform4fv(glGetUniformLocation(p, "u_bounds"), 1, bounds.data());
    const float code = plate                                          ? static_cast<float>(d.surface.face)
                       : d.surface.kind == PlanarSurface::Kind::floor ? -2.0f
                                                                      : -3.0f;
    glUniform1f(glGetUniformLocation(p, "u_code"), code);
    set3(p, "u_albedo", plate ? kWhite : d.surface.kind == PlanarSurface::Kind::floor ? kFloor : kWall);
    if (plate) {
      glUniform1i(glGetUniformLocation(p, "u_marker_count"), static_cast<int>(d.markers.size()));
      for (size_t m = 0; m < d.markers.size(); ++m) {
        glUniform2fv(glGetUniformLocation(p, fmt::format("u_marker_center[{}]", m).c_str()), 1,
                     d.markers[m].center.data());
        glUniform2ui(glGetUniformLocation(p, fmt::format("u_marker_code[{}]", m).c_str()), d.markers[m].code[0],
                     d.markers[m].code[1]);
      }
    }
    glBindVertexArray(d.vao);
    glDrawElements(GL_TRIANGLES, d.index_count, GL_UNSIGNED_INT, nullptr);
  };
  // The tank, then the background where it left nothing (at the far plane, behind it).
  glDisable(GL_BLEND);
  for (const SurfaceDraw& d : surfaces) {
    if (d.surface.kind != PlanarSurface::Kind::plate) draw_surface(d);
  }
  if (!geometry) {
    const GLuint p = program(ShaderConfig::Kind::background, false, false);
    set_frame(p);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glBindVertexArray(background_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }
  // The target stands inside the tank: nothing of the tank hides it, even where a plate
  // built off its drawing dips behind the wall it leans on. Its plates hide each other
  // (seen from behind) and blend their antialiased outlines over what is drawn.
  glClear(GL_DEPTH_BUFFER_BIT);
  if (!geometry) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  for (const SurfaceDraw& d : surfaces) {
    if (d.surface.kind == PlanarSurface::Kind::plate) draw_surface(d);
  }
  glDisable(GL_BLEND);
}

ImageView FisheyeRenderer::render(const Pose& T_W_C, std::uint32_t frame_seed) {
  State& s = *state_;
  s.context.make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  s.draw(T_W_C, false, false, frame_seed);
  glFinish();
  ImageView view{s.camera.width_px, s.camera.height_px, s.context.pixels()};
  const double blur = s.scene.options.sensor.blur_sigma_px;
  if (blur > 0.0) {
    cv::Mat image(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra));
    cv::GaussianBlur(image, image, cv::Size(0, 0), blur, blur, cv::BORDER_REPLICATE);
  }
  return view;
}

GeometryImage FisheyeRenderer::render_geometry(const Pose& T_W_C, bool interpolated) {
  State& s = *state_;
  s.context.make_current();
  const int w = s.camera.width_px, h = s.camera.height_px;
  if (!s.geometry_fbo) {
    glGenTextures(1, &s.geometry_color);
    glBindTexture(GL_TEXTURE_2D, s.geometry_color);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
    glGenTextures(1, &s.geometry_depth);
    glBindTexture(GL_TEXTURE_2D, s.geometry_depth);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, w, h, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    glGenFramebuffers(1, &s.geometry_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.geometry_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.geometry_color, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, s.geometry_depth, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("renderer: float framebuffer incomplete");
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, s.geometry_fbo);
  s.draw(T_W_C, true, interpolated, 0);
  GeometryImage out;
  out.width = w;
  out.height = h;
  out.values.resize(static_cast<size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, out.values.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

}  // namespace camstick::render
