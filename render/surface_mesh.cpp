#include "render/surface_mesh.h"

#include <algorithm>
#include <cmath>

namespace camstick::render {

SurfaceMesh make_surface_mesh(const PlanarSurface& s, double cell_m, double margin_m) {
  const double x0 = s.bounds[0] - margin_m, y0 = s.bounds[1] - margin_m;
  const double x1 = s.bounds[2] + margin_m, y1 = s.bounds[3] + margin_m;
  const int nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell_m)));
  const int ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell_m)));
  SurfaceMesh mesh;
  mesh.vertices.reserve(static_cast<size_t>((nx + 1) * (ny + 1) * 5));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const Eigen::Vector3d q(x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny, 0.0);
      const Eigen::Vector3d p_W = s.T_W_P * q;
      mesh.vertices.insert(mesh.vertices.end(), {static_cast<float>(p_W.x()), static_cast<float>(p_W.y()),
                                                 static_cast<float>(p_W.z()), static_cast<float>(q.x()),
                                                 static_cast<float>(q.y())});
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const unsigned a = static_cast<unsigned>(j * (nx + 1) + i), b = a + 1;
      const unsigned c = a + static_cast<unsigned>(nx + 1), d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  }
  return mesh;
}

std::vector<PlanarSurface> tank_surfaces(const Eigen::Vector3d& size_m) {
  const double hx = 0.5 * size_m.x(), hy = 0.5 * size_m.y(), depth = size_m.z();
  std::vector<PlanarSurface> out;
  PlanarSurface floor;
  floor.kind = PlanarSurface::Kind::floor;
  floor.bounds = {-hx, -hy, hx, hy};
  out.push_back(floor);
  // x walls: P = (y_W, z_W, x_W); y walls: P = (x_W, z_W, -y_W).
  Eigen::Matrix3d R_x;
  R_x << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Eigen::Matrix3d R_y;
  R_y << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  for (int side = -1; side <= 1; side += 2) {
    PlanarSurface wall;
    wall.kind = PlanarSurface::Kind::wall;
    wall.T_W_P.linear() = R_x;
    wall.T_W_P.translation() = Eigen::Vector3d(side * hx, 0.0, 0.0);
    wall.bounds = {-hy, 0.0, hy, depth};
    out.push_back(wall);
    wall.T_W_P.linear() = R_y;
    wall.T_W_P.translation() = Eigen::Vector3d(0.0, side * hy, 0.0);
    wall.bounds = {-hx, 0.0, hx, depth};
    out.push_back(wall);
  }
  return out;
}

}  // namespace camstick::render
