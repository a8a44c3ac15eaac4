#pragma once
/// Measuring where a surface point appears in a rendered geometry image
/// (FisheyeRenderer::render_geometry): for the accuracy tests and benchmarks of the
/// projection.
#include <optional>

#include "render/fisheye_renderer.h"

namespace camstick::render {

/// Sub-pixel position (u, v) (px) where the plate coordinates of target face `face`
/// (0 xy, 1 yz, 2 zx) equal q_F (m): the pixel of the nearest centre-ray hit, then an
/// affine fit q = q0 + A (uv - uv0) over its 5 x 5 neighbourhood, inverted. Over +-2 px
/// the curvature of the map moves the answer by about 0.01 px. nullopt when the point is
/// not on a visible part of the face or too close to the image border.
std::optional<Eigen::Vector2d> locate_plate_point(const GeometryImage& geometry, int face, const Eigen::Vector2d& q_F);

}  // namespace camstick::render
