#include "render/geometry_probe.h"

#include <cmath>

namespace camstick::render {

std::optional<Eigen::Vector2d> locate_plate_point(const GeometryImage& g, int face, const Eigen::Vector2d& q_star) {
  const auto at = [&](int u, int v) { return &g.values[(static_cast<size_t>(v) * g.width + u) * 4]; };
  const auto on_face = [&](const float* p) { return static_cast<int>(std::lround(p[2])) == face && p[3] > 0.0f; };
  double best = 1e30;
  int bu = -1, bv = -1;
  for (int v = 0; v < g.height; ++v) {
    for (int u = 0; u < g.width; ++u) {
      const float* p = at(u, v);
      if (!on_face(p)) continue;
      const double d = (Eigen::Vector2d(p[0], p[1]) - q_star).squaredNorm();
      if (d < best) best = d, bu = u, bv = v;
    }
  }
  if (bu < 2 || bv < 2 || bu >= g.width - 2 || bv >= g.height - 2) return std::nullopt;
  Eigen::Matrix<double, 25, 3> M;
  Eigen::Matrix<double, 25, 2> Q;
  int n = 0;
  for (int dv = -2; dv <= 2; ++dv) {
    for (int du = -2; du <= 2; ++du) {
      const float* p = at(bu + du, bv + dv);
      if (!on_face(p)) continue;
      M.row(n) << 1.0, du, dv;
      Q.row(n) << p[0], p[1];
      ++n;
    }
  }
  if (n < 20) return std::nullopt;
  const Eigen::MatrixXd X = M.topRows(n).colPivHouseholderQr().solve(Q.topRows(n));  // rows q0, dq/du, dq/dv
  Eigen::Matrix2d A;
  A.col(0) = X.row(1).transpose();
  A.col(1) = X.row(2).transpose();
  const Eigen::Vector2d d = A.inverse() * (q_star - X.row(0).transpose());
  return Eigen::Vector2d(bu + d.x(), bv + d.y());
}

}  // namespace camstick::render
