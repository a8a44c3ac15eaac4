#pragma once
/// Backscatter of co-moving lights, tabulated once per camera and water. The lights are
/// fixed in the camera frame C and the water is homogeneous, so the single-scattered
/// light along a pixel's ray up to distance s is a fixed function B(u, v, s): this table
/// samples it on a coarse pixel grid (it is smooth across the image) and on distances
/// s_k = range ((k + 1/2) / n_s)^2, denser near the camera where it changes fastest.
/// B = sum over lights of  int_0^s b p_HG(cos) I cos^m(beam) / d^2 exp(-c (d + sigma)) dsigma,
/// with d the light-to-point distance (floored at 1 cm); both paths are taken to be
/// under water (the camera is, when the table is used).
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "render/render_options.h"

namespace camstick::render {

struct LightScatterTable {
  int nu = 0, nv = 0, ns = 0;  ///< grid over u, v (texel centres span the image) and s
  double range_m = 0.0;        ///< distance of the last sample's edge (m)
  std::vector<float> rgba;     ///< nu * nv * ns texels, u fastest, then v, then s
};

/// The table for `lights` in `water` seen by `camera`, up to `range_m`.
LightScatterTable make_light_scatter_table(const FisheyeCamera& camera, const std::vector<LightOptions>& lights,
                                           const WaterOptions& water, double range_m, int nu, int nv, int ns);

/// Henyey–Greenstein phase function (1/sr) at the cosine of the scattering angle.
double henyey_greenstein(double g, double cos_angle);

/// Exponent m of a cos^m beam whose intensity halves at `half_angle_rad`.
double beam_exponent(double half_angle_rad);

}  // namespace camstick::render
