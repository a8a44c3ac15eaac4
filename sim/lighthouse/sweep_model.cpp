#include "sim/lighthouse/sweep_model.h"

#include <cmath>

#include "sim/random_streams.h"

namespace camstick::sim::lighthouse {

bool in_field_of_view(const Eigen::Vector3d& p_L, double horizontal_fov_rad, double vertical_fov_rad) {
  if (!(p_L.z() > 0.0)) return false;
  const SweepAngles a = sweep_angles(p_L);
  return std::abs(a.horizontal_rad) <= 0.5 * horizontal_fov_rad && std::abs(a.vertical_rad) <= 0.5 * vertical_fov_rad;
}

Visibility diode_visibility(const world::Scene& scene, const world::BaseStationConfig& station,
                            const Eigen::Vector3d& p_W, const Eigen::Vector3d& n_W, double max_incidence_rad,
                            std::optional<world::BodyId> own_body) {
  const Eigen::Vector3d p_L = station.T_W_L.inverse() * p_W;
  if (!in_field_of_view(p_L, station.horizontal_fov_rad, station.vertical_fov_rad)) {
    return Visibility::kOutsideFieldOfView;
  }
  const Eigen::Vector3d to_station = (station.position_W - p_W).normalized();
  if (n_W.dot(to_station) < std::cos(max_incidence_rad)) return Visibility::kFacingAway;
  // Traced from the station to 1 mm off the diode: a ray that starts inside a convex body
  // (a hand closed over the controller) is not reported by Bullet, one that enters it is.
  if (!scene.clear_line(station.position_W, p_W + 1e-3 * to_station, own_body)) return Visibility::kOccluded;
  return Visibility::kSeen;
}

void sweep(const world::Scene& scene, int station, int axis, double t_s, const Pose& T_W_H, int device,
           const Constellation& constellation, const SweepOptions& options, std::mt19937_64& rng,
           std::vector<SweepHit>& hits, VisibilityCounts* counts) {
  const world::BaseStationConfig& s = scene.config().base_stations.at(station);
  const Pose T_L_W = s.T_W_L.inverse();
  const double sigma = options.angle_sigma_rad();
  const world::BodyId own = scene.controller_body(device);
  for (size_t i = 0; i < constellation.diodes.size(); ++i) {
    const Diode& d = constellation.diodes[i];
    const Eigen::Vector3d p_W = T_W_H * d.p_H;
    const Eigen::Vector3d n_W = T_W_H.linear() * d.n_H;
    // The jitter is drawn for every diode, seen or not, so that occlusion elsewhere does
    // not reshuffle the noise of the diodes that are seen.
    const double noise = sigma * standard_normal(rng);
    const Visibility v = diode_visibility(scene, s, p_W, n_W, options.max_incidence_rad, own);
    if (counts) {
      switch (v) {
        case Visibility::kSeen: ++counts->seen; break;
        case Visibility::kOutsideFieldOfView: ++counts->field_of_view; break;
        case Visibility::kFacingAway: ++counts->facing_away; break;
        case Visibility::kOccluded: ++counts->occluded; break;
      }
    }
    if (v != Visibility::kSeen) continue;
    const SweepAngles a = sweep_angles(T_L_W * p_W);
    hits.push_back({station, axis, static_cast<int>(i), (axis == 0 ? a.horizontal_rad : a.vertical_rad) + noise, t_s});
  }
}

}  // namespace camstick::sim::lighthouse
