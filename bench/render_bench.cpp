// Speed of the renderer at the paper's 1600 x 1200 fisheye: one iteration renders a view
// of the target and leaves its pixels in CPU memory (OSMesa draws into the renderer's
// buffer; glFinish waits for it), for the scenes the experiments use. A plain textured
// full-screen frame on the same context is the floor llvmpipe sets. The geometry
// benchmarks also report, as counters, the largest distance of a rendered marker corner
// from cv::fisheye-equal projection, for the exact per-fragment rays and for the plain
// per-vertex technique (plate coordinates interpolated between projected mesh vertices).
#include <benchmark/benchmark.h>

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GL/osmesa.h>

#include "core/geometry/look_at.h"
#include "render/fisheye_renderer.h"
#include "render/geometry_probe.h"
#include "render/gl_context.h"
#include "render/scenario_scene.h"
#include "sim/scenario.h"

namespace camstick {
namespace {

sim::Scenario scenario(const std::string& file) {
  return sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/" + file);
}

Pose view(const Pose& T_W_B, double distance_m, double roll_rad) {
  const Eigen::Vector3d aim = T_W_B * Eigen::Vector3d(0.06, 0.06, 0.06);
  const Eigen::Vector3d eye = aim + T_W_B.linear() * (distance_m * Eigen::Vector3d(1.0, 1.0, 0.8).normalized());
  return look_at(eye, aim, roll_rad);
}

void render_scene(benchmark::State& state, const std::string& file, int supersampling) {
  const sim::Scenario s = scenario(file);
  render::RenderScene scene = render::make_render_scene(s);
  scene.options.supersampling = supersampling;
  render::FisheyeRenderer renderer(s.camera, scene);
  int i = 0;
  for (auto _ : state) {
    const render::ImageView v =
        renderer.render(view(s.T_W_B, 0.4 + 0.01 * (i % 40), 0.01 * i), static_cast<std::uint32_t>(i));
    benchmark::DoNotOptimize(v.bgra[(v.height / 2 * v.width + v.width / 2) * 4]);
    ++i;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// In air under room light (paper_handeye_rendered.yaml, E2R's images).
BENCHMARK_CAPTURE(render_scene, in_air_1x1, "paper_handeye_rendered.yaml", 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(render_scene, in_air_3x3, "paper_handeye_rendered.yaml", 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Clear water, sun, textured seabed (vision_accuracy.yaml).
BENCHMARK_CAPTURE(render_scene, clear_water_seabed_3x3, "vision_accuracy.yaml", 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Dyed, scattering water, sun and two co-moving lights with backscatter, seabed.
BENCHMARK_CAPTURE(render_scene, turbid_mixed_lights_3x3, "vision_turbid.yaml", 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The floor: one full-screen textured triangle, 1600 x 1200, into the same kind of buffer.
void BM_PlainTexturedFrame(benchmark::State& state) {
  render::GlContext context(1600, 1200);
  const GLuint program = render::compile_program(
      "#version 450 core\nout vec2 v_uv;\nvoid main() { vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, "
      "float((gl_VertexID & 2) << 1) - 1.0); v_uv = 0.5 * p + 0.5; gl_Position = vec4(p, 0.0, 1.0); }\n",
      "#version 450 core\nin vec2 v_uv;\nuniform sampler2D u_tex;\nout vec4 c;\nvoid main() { c = texture(u_tex, "
      "v_uv * 4.0); }\n");
  std::vector<std::uint8_t> texels(256 * 256 * 4);
  for (size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 24);
  GLuint tex = 0, vao = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glUseProgram(program);
  glViewport(0, 0, 1600, 1200);
  for (auto _ : state) {
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    benchmark::DoNotOptimize(context.pixels()[4 * 800]);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  glDeleteTextures(1, &tex);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(program);
}
BENCHMARK(BM_PlainTexturedFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Geometry pass (centre rays into a float buffer, read back) and the largest corner
/// error over the views, for the exact technique or the per-vertex one.
void geometry(benchmark::State& state, bool interpolated) {
  const sim::Scenario s = scenario("paper_handeye_rendered.yaml");
  const render::RenderScene scene = render::make_render_scene(s);
  render::FisheyeRenderer renderer(s.camera, scene);
  double max_error = 0.0;
  int i = 0;
  for (auto _ : state) {
    const Pose T_W_C = view(s.T_W_B, 0.3 + 0.05 * (i % 10), 0.7 * i);
    const render::GeometryImage g = renderer.render_geometry(T_W_C, interpolated);
    state.PauseTiming();
    const Pose T_C_B = T_W_C.inverse() * s.T_W_B;
    for (const vision::MarkerPlacement& m : scene.target.markers) {
      const int face = m.face == vision::Face::xy ? 0 : m.face == vision::Face::yz ? 1 : 2;
      for (const Eigen::Vector3d& p_B : scene.target.corners_B(m)) {
        const auto rendered =
            render::locate_plate_point(g, face, (vision::face_rotation(*m.face).transpose() * p_B).head<2>());
        const auto expected = s.camera.project(T_C_B * p_B);
        if (rendered && expected) max_error = std::max(max_error, (*rendered - *expected).norm());
      }
    }
    ++i;
    state.ResumeTiming();
  }
  state.counters["max_corner_error_px"] = max_error;
}
BENCHMARK_CAPTURE(geometry, exact_rays, false)->Unit(benchmark::kMillisecond)->Iterations(20)->UseRealTime();
BENCHMARK_CAPTURE(geometry, per_vertex_1cm_cells, true)->Unit(benchmark::kMillisecond)->Iterations(20)->UseRealTime();

}  // namespace
}  // namespace camstick
