#include "render/shaders.h"

#include <fmt/format.h>

namespace camstick::render {
namespace {

std::string defines(const ShaderConfig& c) {
  const int kind = static_cast<int>(c.kind);
  return fmt::format(
      "#version 450 core\n#define KIND {}\n#define GEOMETRY {}\n#define INTERPOLATED {}\n#define DISTORTED {}\n"
      "#define WATER {}\n#define SUN {}\n#define N_LIGHTS {}\n#define LIGHT_SCATTER {}\n#define SEABED {}\n"
      "#define NOISE {}\n#define SRGB {}\n#define SS {}\n",
      kind, int(c.geometry), int(c.interpolated), int(c.distorted), int(c.water), int(c.sun), c.lights,
      int(c.light_scatter), int(c.seabed), int(c.noise), int(c.srgb), c.supersampling);
}

// Shared by both stages: the camera model.
const char* kCamera = R"GLSL(
const float PI = 3.14159265358979;
// Depth buffer value = distance / DEPTH_RANGE_M (m).
const float DEPTH_RANGE_M = 16.0;
uniform vec2 u_focal;     // fx, fy (px)
uniform vec2 u_center;    // cx, cy (px)
uniform vec4 u_k;         // k1..k4
uniform float u_max_theta;
uniform vec2 u_size;      // width, height (px)
)GLSL";

const char* kVertex = R"GLSL(
layout(location = 0) in vec3 a_p_W;
layout(location = 1) in vec2 a_q;
uniform mat3 u_R_C_W;
uniform vec3 u_p_C_W;
noperspective out vec2 v_q;
// Mesh cells of a few cm never span more than a few tens of degrees at the ranges the
// camera sees them from, so triangles with a vertex this far off the axis lie outside
// the image; clipping them removes the triangles around the backward axis, whose
// vertices the fisheye maps to all sides of the image.
const float CULL_THETA = 2.1;
void main() {
#if KIND == 0
  // The background: one triangle over the viewport at the far plane.
  vec2 ndc = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(ndc, 1.0, 1.0);
  v_q = vec2(0.0);
#else
  vec3 p = u_R_C_W * a_p_W + u_p_C_W;
  float rho = length(p.xy);
  float theta = atan(rho, p.z);
  float t2 = theta * theta;
  float theta_d = theta * (1.0 + t2 * (u_k.x + t2 * (u_k.y + t2 * (u_k.z + t2 * u_k.w))));
  vec2 xy = rho > 1e-9 ? p.xy * (theta_d / rho) : p.xy / max(p.z, 1e-9);
  vec2 uv = u_focal * xy + u_center;
  // Pixel centre (u, v) = (i, j) sits at window coordinate (i + 0.5, j + 0.5).
  // Depth: the distance, interpolated between vertices (surfaces hide each other to
  // within the interpolation error, ~0.2 mm at 0.3 m for 2 cm cells).
  float depth = clamp(length(p) / DEPTH_RANGE_M, 0.0, 1.0);
  gl_Position = vec4((uv + 0.5) / u_size * 2.0 - 1.0, 2.0 * depth - 1.0, 1.0);
  gl_ClipDistance[0] = CULL_THETA - theta;
  v_q = a_q;
#endif
}
)GLSL";

const char* kFragment = R"GLSL(
layout(location = 0) out vec4 out_color;
noperspective in vec2 v_q;

uniform mat3 u_R_W_C;
uniform vec3 u_p_W_C;
// The surface's plane frame P (plate coordinates in its xy-plane, normal z) seen from C.
uniform mat3 u_R_P_C;
uniform vec3 u_p_P_C;
uniform vec3 u_n_W;        // P's z-axis in W
uniform vec4 u_bounds;     // x0, y0, x1, y1 of the surface in P (m)
uniform float u_code;      // geometry output: face index, or -2 floor, -3 wall
uniform vec3 u_albedo;
uniform vec3 u_albedo_back;

uniform vec3 u_tank;       // half x extent, half y extent, depth (m)
uniform float u_level;     // water surface height (m)
uniform vec3 u_c;          // beam attenuation (1/m)
uniform vec3 u_b;          // scattering (1/m)
uniform vec3 u_kd;         // diffuse attenuation of the sun light (1/m)
uniform vec3 u_sun_E;
uniform vec3 u_background;
uniform vec3 u_light_p_W[4];
uniform vec3 u_light_axis_W[4];
uniform vec3 u_light_I[4];
uniform float u_light_m[4];
uniform float u_camera_in_water;
uniform sampler3D u_scatter_lut;
uniform float u_scatter_range_m;
uniform sampler2D u_seabed_tex;
uniform float u_exposure;
uniform float u_noise;
uniform uint u_seed;

uniform int u_marker_count;
uniform vec2 u_marker_center[4];
uniform uvec2 u_marker_code[4];
uniform int u_bits;
uniform float u_marker_size;

// Unit ray in C through pixel uv (xyz) and its angle from the optical axis (w).
vec4 pixel_ray(vec2 uv) {
  vec2 xd = (uv - u_center) / u_focal;
  float theta_d = max(length(xd), 1e-20);
  float theta = theta_d;
#if DISTORTED
  for (int i = 0; i < 6; ++i) {
    float t2 = theta * theta;
    float f = theta * (1.0 + t2 * (u_k.x + t2 * (u_k.y + t2 * (u_k.z + t2 * u_k.w)))) - theta_d;
    float df = 1.0 + t2 * (3.0 * u_k.x + t2 * (5.0 * u_k.y + t2 * (7.0 * u_k.z + t2 * 9.0 * u_k.w)));
    theta -= f / df;
  }
#endif
  return vec4(xd * (sin(theta) / theta_d), cos(theta), theta);
}

#if WATER
// [s0, s1] of o + s r (0 <= s <= s_max) inside the water: the tank box up to the surface.
vec2 water_span(vec3 o, vec3 r, float s_max) {
  vec3 rs = mix(r, vec3(1e-20), lessThan(abs(r), vec3(1e-20)));
  vec3 t0 = (vec3(-u_tank.x, -u_tank.y, 0.0) - o) / rs;
  vec3 t1 = (vec3(u_tank.x, u_tank.y, u_level) - o) / rs;
  vec3 lo = min(t0, t1);
  vec3 hi = max(t0, t1);
  return vec2(max(max(lo.x, lo.y), max(lo.z, 0.0)), min(min(hi.x, hi.y), min(hi.z, s_max)));
}
float water_length(vec3 o, vec3 r, float s_max) {
  vec2 span = water_span(o, r, s_max);
  return max(span.y - span.x, 0.0);
}
#endif

// Backscatter along the ray r_W of pixel uv up to distance s_max (m).
vec3 backscatter(vec2 uv, vec3 r_W, float s_max) {
  vec3 B = vec3(0.0);
#if WATER && SUN
  // In-scattering of the diffuse downwelling light E_d(z): b E_d / (2 pi) per metre
  // (scalar irradiance 2 E_d, scattered isotropically), integrated in closed form.
  vec2 span = water_span(u_p_W_C, r_W, s_max);
  float len = max(span.y - span.x, 0.0);
  float z0 = u_p_W_C.z + span.x * r_W.z;
  vec3 kappa = u_kd * r_W.z - u_c;
  vec3 integral = mix((exp(kappa * len) - 1.0) / kappa, vec3(len), lessThan(abs(kappa * len), vec3(1e-4)));
  B += u_b / (2.0 * PI) * u_sun_E * exp(-u_kd * clamp(u_level - z0, 0.0, u_level)) * integral;
#endif
#if WATER && LIGHT_SCATTER
  // The lights move with the camera: their backscatter is a fixed function of the pixel
  // and the distance, tabulated once (see FisheyeRenderer).
  vec3 w = vec3((uv + 0.5) / u_size, sqrt(clamp(s_max / u_scatter_range_m, 0.0, 1.0)));
  B += u_camera_in_water * texture(u_scatter_lut, w).rgb;
#endif
  return B;
}

vec3 irradiance(vec3 p, vec3 n) {
  vec3 E = vec3(0.0);
#if SUN
  // A uniform bright upper hemisphere gives E (1 + n_z) / 2 on a surface of normal n.
#if WATER
  E += u_sun_E * exp(-u_kd * clamp(u_level - p.z, 0.0, u_level)) * (0.5 * (1.0 + n.z));
#else
  E += u_sun_E * (0.5 * (1.0 + n.z));
#endif
#endif
#if N_LIGHTS > 0
  for (int l = 0; l < N_LIGHTS; ++l) {
    vec3 d = u_light_p_W[l] - p;
    float dist = length(d);
    vec3 w = d / dist;
    float cos_surface = max(dot(n, w), 0.0);
    float spot = pow(max(dot(-w, u_light_axis_W[l]), 0.0), u_light_m[l]);
#if WATER
    vec3 T = exp(-u_c * water_length(p, w, dist));
#else
    vec3 T = vec3(1.0);
#endif
    E += u_light_I[l] * (spot * cos_surface / (dist * dist)) * T;
  }
#endif
  return E;
}

float marker_white(vec2 q) {
  float half_size = 0.5 * u_marker_size;
  float cells = float(u_bits + 2);
  float white = 1.0;
  for (int m = 0; m < u_marker_count; ++m) {
    vec2 d = q - u_marker_center[m];
    if (abs(d.x) <= half_size && abs(d.y) <= half_size) {
      // Row 0 is the top of the printed marker (+y in M); the outer ring is black.
      int col = clamp(int(floor((d.x + half_size) / u_marker_size * cells)), 0, u_bits + 1);
      int row = clamp(int(floor((half_size - d.y) / u_marker_size * cells)), 0, u_bits + 1);
      int bit = clamp((row - 1) * u_bits + (col - 1), 0, 63);
      uint word = bit < 32 ? u_marker_code[m].x : u_marker_code[m].y;
      bool inner = col > 0 && row > 0 && col <= u_bits && row <= u_bits;
      white = inner && ((word >> uint(bit & 31)) & 1u) != 0u ? 1.0 : 0.0;
    }
  }
  return white;
}

uint hash_u32(uint x) {
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return x;
}

// About standard normal per channel (Irwin–Hall: the sum of four uniforms, rescaled)
// from one integer hash of the pixel and frame seed, stepped by xorshift: the same on
// every run and thread count.
vec3 gaussian_noise(uvec2 pixel) {
  uint h = hash_u32(pixel.x * 0x9E3779B1u ^ hash_u32(pixel.y ^ u_seed)) | 1u;
  vec3 sum = vec3(0.0);
  for (int i = 0; i < 4; ++i) {
    // 30 bits per step, in three 10-bit uniforms (one per channel).
    h ^= h << 13; h ^= h >> 17; h ^= h << 5;
    sum += vec3(uvec3(h, h >> 10, h >> 20) & 1023u) * (1.0 / 1024.0);
  }
  return (sum - 2.0 + 2.0 / 1024.0) * 1.7320508;
}

vec4 sensor(vec3 radiance, float alpha) {
  vec3 value = radiance * u_exposure;
#if NOISE
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  value += u_noise * gaussian_noise(pixel);
#endif
  value = clamp(value, 0.0, 1.0);
#if SRGB
  // sRGB encoding by a fit in square roots (within 0.2 of an 8-bit step of the exact
  // curve above 0.0031308; pow() costs llvmpipe several ms per frame).
  vec3 s1 = sqrt(value);
  vec3 s2 = sqrt(s1);
  vec3 s3 = sqrt(s2);
  vec3 fit = 0.662002687 * s1 + 0.684122060 * s2 - 0.323583601 * s3 - 0.0225411470 * value;
  value = mix(fit, 12.92 * value, vec3(lessThanEqual(value, vec3(0.0031308))));
#endif
  return vec4(value, alpha);
}

void main() {
  // Pixel (u, v) with (0, 0) the centre of the first pixel; buffer row j is v = j.
  vec2 uv = gl_FragCoord.xy - 0.5;
  vec4 ray = pixel_ray(uv);
  vec3 r_W = u_R_W_C * ray.xyz;
#if KIND == 0
  if (ray.w > u_max_theta) { out_color = sensor(vec3(0.0), 1.0); return; }
  vec3 L_sky = u_background;
#if SUN
  L_sky += u_sun_E * (0.5 / PI) * max(r_W.z, 0.0);
#endif
#if WATER
  L_sky *= exp(-u_c * water_length(u_p_W_C, r_W, 1e3));
#endif
  out_color = sensor(L_sky + backscatter(uv, r_W, 1e3), 1.0);
#else
  vec3 r_P = u_R_P_C * ray.xyz;
  float t = -u_p_P_C.z / r_P.z;
  vec2 q = u_p_P_C.xy + t * r_P.xy;
#if KIND == 3 && SS > 1 && !GEOMETRY
  // Plate coordinates of the sub-pixel samples, to first order from the neighbours
  // (the map is smooth: the second-order term is below 1e-3 px); taken before discard.
  vec2 q_du = dFdxFine(q);
  vec2 q_dv = dFdyFine(q);
  float coverage = 0.0;
  float white_sum = 0.0;
  for (int sy = 0; sy < SS; ++sy) {
    for (int sx = 0; sx < SS; ++sx) {
      vec2 o = (vec2(float(sx), float(sy)) + 0.5) / float(SS) - 0.5;
      vec2 qs = q + o.x * q_du + o.y * q_dv;
      bool inside = all(greaterThanEqual(qs, u_bounds.xy)) && all(lessThanEqual(qs, u_bounds.zw));
      coverage += inside ? 1.0 : 0.0;
      white_sum += inside ? marker_white(qs) : 0.0;
    }
  }
  bool covered = coverage > 0.0;
#else
  bool covered = all(greaterThanEqual(q, u_bounds.xy)) && all(lessThanEqual(q, u_bounds.zw));
#endif
#if KIND == 3
  // The plate's outline is exact: a fragment whose ray misses the rectangle is dropped.
  if (!(t > 0.0) || !covered || ray.w > u_max_theta) discard;
#endif
#if GEOMETRY
#if INTERPOLATED
  out_color = vec4(v_q, u_code, t);
#else
  out_color = vec4(q, u_code, t);
#endif
#else
  bool front = r_P.z < 0.0;  // the ray runs against P's normal: it sees the front
  vec3 n_W = front ? u_n_W : -u_n_W;
  vec3 p_W = u_p_W_C + t * r_W;
  float alpha = 1.0;
#if KIND == 1
#if SEABED
  vec3 albedo = u_albedo * texture(u_seabed_tex, q / (2.0 * u_tank.xy) + 0.5).r;
#else
  vec3 albedo = u_albedo;
#endif
#elif KIND == 2
  vec3 albedo = u_albedo;
#else
#if SS > 1
  alpha = coverage / float(SS * SS);
  float white = white_sum / max(coverage, 1.0);
#else
  float white = marker_white(q);
#endif
  vec3 albedo = front ? mix(vec3(0.04), u_albedo, white) : u_albedo_back;
#endif
  vec3 L = albedo / PI * irradiance(p_W, n_W);
#if WATER
  L *= exp(-u_c * water_length(u_p_W_C, r_W, t));
#endif
  out_color = sensor(L + backscatter(uv, r_W, t), alpha);
#endif
#endif
}
)GLSL";

}  // namespace

std::string surface_vertex_shader(const ShaderConfig& config) { return defines(config) + kCamera + kVertex; }

std::string surface_fragment_shader(const ShaderConfig& config) { return defines(config) + kCamera + kFragment; }

}  // namespace camstick::render
