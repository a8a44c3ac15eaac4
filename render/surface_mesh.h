#pragma once
/// The planar surfaces of the scene (tank floor and walls, target face plates) and the
/// grid meshes that give the rasteriser their coverage. A mesh only decides which
/// fragments are shaded: it is the surface's rectangle grown by a margin and cut into
/// cells small enough that the fisheye image of every cell is nearly straight-edged;
/// each fragment then intersects its own exact ray with the plane and discards itself
/// outside the rectangle, so coverage errors of the mesh never reach the image.
#include <vector>

#include "core/geometry/types.h"

namespace camstick::render {

struct PlanarSurface {
  enum class Kind { floor, wall, plate };
  Kind kind = Kind::wall;
  Pose T_W_P = Pose::Identity();  ///< plane frame: the surface is z_P = 0 (m)
  Eigen::Vector4d bounds{0, 0, 1, 1};  ///< x0, y0, x1, y1 of the rectangle in P (m)
  int face = -1;  ///< target face index (0 xy, 1 yz, 2 zx) for plates
};

/// Vertices (p_W xyz, q_P xy) and triangle indices of a surface's coverage mesh with
/// cells of at most `cell_m` and the rectangle grown by `margin_m` on every side (m).
struct SurfaceMesh {
  std::vector<float> vertices;  ///< 5 floats per vertex
  std::vector<unsigned> indices;
};
SurfaceMesh make_surface_mesh(const PlanarSurface& surface, double cell_m, double margin_m);

/// The tank of x, y extent and depth `size_m` (floor z = 0, centred at x = y = 0 in W):
/// its floor and four walls.
std::vector<PlanarSurface> tank_surfaces(const Eigen::Vector3d& size_m);

}  // namespace camstick::render
