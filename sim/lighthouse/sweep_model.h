#pragma once
/// The first-generation lighthouse sweep model. A base station's frame L is camera-like
/// (x right, y down, z along its optical axis). Its horizontal rotor sweeps a plane that
/// contains L's y axis, its vertical rotor a plane that contains L's x axis, so a point
/// p_L is hit at the sweep angles
///   horizontal = atan2(x_L, z_L),   vertical = atan2(y_L, z_L)   (rad),
/// measured from the optical axis. Each angle is a time: the rotor turns at rotor_hz,
/// so angle = 2 pi rotor_hz (t_hit - t_sync) + const and a timing jitter sigma_t (s)
/// is an angle error 2 pi rotor_hz sigma_t (rad). Generation 1 (the paper's Vive Pro
/// controllers of 2018 pair with 1.0 stations): one sweep per slot of 1 / (2 rotor_hz),
/// station 1 horizontal, station 1 vertical, station 2 horizontal, ... so a full cycle
/// over N stations lasts N / rotor_hz (1/30 s for two stations at 60 Hz).
/// A diode is seen in a sweep when it is inside the station's field of view (|h| <=
/// hfov/2, |v| <= vfov/2), faces the station (angle between its normal and the
/// direction to the station below max_incidence) and the line to the station is clear.
#include <random>
#include <vector>

#include "sim/lighthouse/constellation.h"
#include "sim/world/scene.h"

namespace camstick::sim::lighthouse {

struct SweepAngles {
  double horizontal_rad = 0.0, vertical_rad = 0.0;
};

/// The sweep angles of a point in L (z_L > 0).
inline SweepAngles sweep_angles(const Eigen::Vector3d& p_L) {
  return {std::atan2(p_L.x(), p_L.z()), std::atan2(p_L.y(), p_L.z())};
}

/// Whether p_L lies in the station's field of view (full opening angles, rad).
bool in_field_of_view(const Eigen::Vector3d& p_L, double horizontal_fov_rad, double vertical_fov_rad);

struct SweepOptions {
  int generation = 1;              ///< only 1 is modelled
  double rotor_hz = 60.0;          ///< rotor speed (Hz)
  double timing_jitter_s = 2.5e-7; ///< std of a hit's time stamp (s)
  double max_incidence_rad = 80.0 * 3.14159265358979323846 / 180.0;  ///< diode acceptance half angle
  /// Angle error of one sweep (rad) from the timing jitter.
  double angle_sigma_rad() const { return 2.0 * 3.14159265358979323846 * rotor_hz * timing_jitter_s; }
  /// Length of one sweep slot (s).
  double slot_s() const { return 1.0 / (2.0 * rotor_hz); }
};

/// One sweep hit: which station, which axis (0 horizontal, 1 vertical), which diode, the
/// measured angle (rad) and its time (s).
struct SweepHit {
  int station = 0;
  int axis = 0;
  int diode = 0;
  double angle_rad = 0.0;
  double t_s = 0.0;
};

/// Why a diode was not seen in a sweep (counted per reason).
struct VisibilityCounts {
  long field_of_view = 0, facing_away = 0, occluded = 0, seen = 0;
};

/// The hits of one sweep of `station` about `axis` at t_s over the constellation of
/// controller `device` at T_W_H, with the scene already at the stick pose of t_s.
/// Angles carry the timing jitter drawn from `rng`.
void sweep(const world::Scene& scene, int station, int axis, double t_s, const Pose& T_W_H, int device,
           const Constellation& constellation, const SweepOptions& options, std::mt19937_64& rng,
           std::vector<SweepHit>& hits, VisibilityCounts* counts = nullptr);

/// Whether a diode at p_W with normal n_W is seen by the station (geometry only).
enum class Visibility { kSeen, kOutsideFieldOfView, kFacingAway, kOccluded };
Visibility diode_visibility(const world::Scene& scene, const world::BaseStationConfig& station,
                            const Eigen::Vector3d& p_W, const Eigen::Vector3d& n_W, double max_incidence_rad,
                            std::optional<world::BodyId> own_body);

}  // namespace camstick::sim::lighthouse
