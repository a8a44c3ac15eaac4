#include "render/light_scatter_table.h"

#include <cmath>

namespace camstick::render {

double henyey_greenstein(double g, double cos_angle) {
  return (1.0 - g * g) / (4.0 * M_PI * std::pow(1.0 + g * g - 2.0 * g * cos_angle, 1.5));
}

double beam_exponent(double half_angle_rad) { return std::log(0.5) / std::log(std::cos(half_angle_rad)); }

LightScatterTable make_light_scatter_table(const FisheyeCamera& camera, const std::vector<LightOptions>& lights,
                                           const WaterOptions& water, double range_m, int nu, int nv, int ns) {
  LightScatterTable table;
  table.nu = nu;
  table.nv = nv;
  table.ns = ns;
  table.range_m = range_m;
  table.rgba.assign(static_cast<size_t>(nu) * nv * ns * 4, 0.0f);
  const Eigen::Array3d c = water.attenuation_per_m.array(), b = water.scattering_per_m.array();
  constexpr int kSubsteps = 4;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const Eigen::Vector2d uv((i + 0.5) / nu * camera.width_px - 0.5, (j + 0.5) / nv * camera.height_px - 0.5);
      const Eigen::Vector3d r = camera.unproject(uv);
      Eigen::Array3d sum = Eigen::Array3d::Zero();
      double s_prev = 0.0;
      for (int k = 0; k < ns; ++k) {
        const double a = (k + 0.5) / ns;
        const double s = range_m * a * a;
        const double step = (s - s_prev) / kSubsteps;
        for (int m = 0; m < kSubsteps; ++m) {
          const double sigma = s_prev + (m + 0.5) * step;
          const Eigen::Vector3d x = sigma * r;
          for (const LightOptions& light : lights) {
            const Eigen::Vector3d d = x - light.T_C_L.translation();
            const double dist = std::max(d.norm(), 0.01);
            const Eigen::Vector3d w = d / dist;
            const double cos_axis = w.dot(light.T_C_L.linear().col(2));
            if (cos_axis <= 0.0) continue;
            const double spot = std::pow(cos_axis, beam_exponent(light.beam_half_angle_deg * M_PI / 180.0));
            const double phase = henyey_greenstein(water.phase_g, w.dot(-r));
            sum += b * light.intensity.array() * (phase * spot / (dist * dist) * step) * (-c * (dist + sigma)).exp();
          }
        }
        s_prev = s;
        float* texel = &table.rgba[((static_cast<size_t>(k) * nv + j) * nu + i) * 4];
        for (int ch = 0; ch < 3; ++ch) texel[ch] = static_cast<float>(sum[ch]);
        texel[3] = 1.0f;
      }
    }
  }
  return table;
}

}  // namespace camstick::render
