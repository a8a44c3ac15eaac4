#include "core/vision/edge_refinement.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <optional>

#include "core/errors.h"

namespace camstick::vision {

void EdgeRefinementOptions::validate(const std::string& context) const {
  if (samples_per_edge < 6 || samples_per_edge > 1000) {
    throw InputError(fmt::format("{}: edges.samples_per_edge is {} (expected 6..1000)", context, samples_per_edge));
  }
  if (!(max_half_window_px >= 1.0 && max_half_window_px <= 50.0)) {
    throw InputError(fmt::format("{}: edges.max_half_window_px is {} (expected 1..50)", context, max_half_window_px));
  }
  if (!(min_contrast > 0.0 && min_contrast < 1.0)) {
    throw InputError(fmt::format("{}: edges.min_contrast is {} (expected in (0, 1))", context, min_contrast));
  }
}

namespace {

class LinearSampler {
 public:
  LinearSampler(const GrayImage& image, bool srgb) : image_(image) {
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      lut_[i] = srgb ? (c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4)) : c;
    }
  }
  /// Bilinear interpolation of linear intensity at (u, v) (px), nullopt outside.
  std::optional<double> at(const Eigen::Vector2d& uv) const {
    const double fu = std::floor(uv.x()), fv = std::floor(uv.y());
    const int u = static_cast<int>(fu), v = static_cast<int>(fv);
    if (u < 0 || v < 0 || u + 1 >= image_.width || v + 1 >= image_.height) return std::nullopt;
    const double a = uv.x() - fu, b = uv.y() - fv;
    const std::uint8_t* row0 = image_.data + static_cast<size_t>(v) * image_.stride_bytes;
    const std::uint8_t* row1 = row0 + image_.stride_bytes;
    return (1 - b) * ((1 - a) * lut_[row0[u]] + a * lut_[row0[u + 1]]) +
           b * ((1 - a) * lut_[row1[u]] + a * lut_[row1[u + 1]]);
  }

 private:
  const GrayImage& image_;
  std::array<double, 256> lut_{};
};

/// Offset (px, along `outward`) of the dark-to-bright step through `p`, by area
/// conservation over [-w, w]: for a box-filtered step the trapezoid integral of the
/// samples equals the step's, so the estimate is exact up to noise.
std::optional<double> edge_offset(const LinearSampler& image, const Eigen::Vector2d& p, const Eigen::Vector2d& outward,
                                  double w, double min_contrast) {
  constexpr double h = 0.25;
  const int n = static_cast<int>(std::floor(w / h));
  std::vector<double> profile;
  profile.reserve(static_cast<size_t>(2 * n + 1));
  for (int i = -n; i <= n; ++i) {
    const auto value = image.at(p + (i * h) * outward);
    if (!value) return std::nullopt;
    profile.push_back(*value);
  }
  const int plateau = 2;  // samples averaged for each level (0.5 px)
  double dark = 0.0, bright = 0.0;
  for (int i = 0; i < plateau; ++i) {
    dark += profile[static_cast<size_t>(i)] / plateau;
    bright += profile[profile.size() - 1 - static_cast<size_t>(i)] / plateau;
  }
  if (!(bright - dark > min_contrast)) return std::nullopt;
  double area = 0.0;
  for (size_t i = 0; i + 1 < profile.size(); ++i) area += 0.5 * h * (profile[i] + profile[i + 1]);
  const double a = -n * h, b = n * h;
  const double e = (area + a * dark - b * bright) / (dark - bright);
  if (!(std::abs(e) < b - 0.5)) return std::nullopt;
  return e;
}

/// Normal of the plane through the camera centre that best contains the rays.
std::optional<Eigen::Vector3d> fit_plane(const std::vector<Eigen::Vector3d>& rays) {
  if (rays.size() < 6) return std::nullopt;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& r : rays) S += r * r.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S);
  return eig.eigenvectors().col(0);
}

/// Unit ray between r0 and r1 at fraction t along their great circle.
Eigen::Vector3d slerp(const Eigen::Vector3d& r0, const Eigen::Vector3d& r1, double t) {
  const double angle = std::acos(std::clamp(r0.dot(r1), -1.0, 1.0));
  if (angle < 1e-12) return r0;
  return (std::sin((1 - t) * angle) * r0 + std::sin(t * angle) * r1) / std::sin(angle);
}

std::optional<std::array<Eigen::Vector2d, 4>> refine_marker(const LinearSampler& image, const MarkerObservation& o,
                                                            const FisheyeCamera& camera, int cells,
                                                            const EdgeRefinementOptions& options) {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  for (const auto& c : o.corners_px) center += 0.25 * c;
  std::array<Eigen::Vector3d, 4> corner_rays;
  for (int k = 0; k < 4; ++k) corner_rays[k] = camera.unproject(o.corners_px[k]);
  std::array<Eigen::Vector2d, 4> corners = o.corners_px;
  for (int pass = 0; pass < 2; ++pass) {
    std::array<Eigen::Vector3d, 4> normals;
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) % 4;
      const double length_px = (corners[k1] - corners[k]).norm();
      const double w = std::clamp(0.4 * length_px / cells, 1.0, options.max_half_window_px);
      std::vector<Eigen::Vector3d> rays;
      for (int j = 0; j < options.samples_per_edge; ++j) {
        // Stay clear of the corners, where the neighbouring edge enters the profile.
        const double t = 0.15 + 0.7 * j / (options.samples_per_edge - 1);
        const double dt = 1e-3;
        Eigen::Vector2d p, tangent;
        if (pass == 0) {
          p = corners[k] + t * (corners[k1] - corners[k]);
          tangent = corners[k1] - corners[k];
        } else {
          const auto a = camera.project_unbounded(slerp(corner_rays[k], corner_rays[k1], t));
          const auto b = camera.project_unbounded(slerp(corner_rays[k], corner_rays[k1], t + dt));
          if (!a || !b) continue;
          p = *a;
          tangent = *b - *a;
        }
        Eigen::Vector2d outward(tangent.y(), -tangent.x());
        outward.normalize();
        if (outward.dot(p - center) < 0.0) outward = -outward;
        const auto e = edge_offset(image, p, outward, w, options.min_contrast);
        if (!e) continue;
        rays.push_back(camera.unproject(p + *e * outward));
      }
      const auto normal = fit_plane(rays);
      if (!normal) return std::nullopt;
      normals[k] = *normal;
    }
    for (int k = 0; k < 4; ++k) {
      // Corner k joins edge k-1 (from corner k-1) and edge k (to corner k+1).
      Eigen::Vector3d ray = normals[(k + 3) % 4].cross(normals[k]);
      if (ray.norm() < 1e-9) return std::nullopt;
      ray.normalize();
      if (ray.dot(corner_rays[k]) < 0.0) ray = -ray;
      const auto uv = camera.project_unbounded(ray);
      if (!uv || (*uv - o.corners_px[k]).norm() > 3.0) return std::nullopt;
      corner_rays[k] = ray;
      corners[k] = *uv;
    }
  }
  return corners;
}

}  // namespace

std::vector<MarkerObservation> refine_corners_on_edges(const GrayImage& image,
                                                       const std::vector<MarkerObservation>& observations,
                                                       const FisheyeCamera& camera, int cells,
                                                       const EdgeRefinementOptions& options) {
  if (!options.enabled) return observations;
  const LinearSampler sampler(image, options.srgb_input);
  std::vector<MarkerObservation> out = observations;
  for (MarkerObservation& o : out) {
    if (const auto corners = refine_marker(sampler, o, camera, cells, options)) o.corners_px = *corners;
  }
  return out;
}

}  // namespace camstick::vision
