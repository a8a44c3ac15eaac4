#pragma once
/// The simulated Vive tracker of one controller: lighthouse sweeps through the Bullet
/// scene, the open pose solver once per sweep cycle, and the controller's IMU fused
/// with the optical poses in an error-state filter (core/fusion/imu_navigation.h), as a
/// tracker does: poses come at the output rate from the IMU-propagated state, the
/// optical solutions correct it, and while no optical solution comes the poses drift
/// and, after lost_after_s, are flagged invalid.
/// Timing: each sweep is taken at its own slot time (the stick moves between slots);
/// the solution of a cycle is referred to the mean time of its slots and fused there,
/// with the IMU samples since then re-applied (a delayed measurement, causal).
/// Acquisition is not modelled: the first lock and a re-lock after a loss start the
/// solver at the true pose; every other solve starts at the filter's prediction.
/// Besides its fused poses it gives every optical solution (take_optical_fixes), as
/// libsurvive can publish its optical-only poses: a filter that takes the controller's
/// IMU itself must fuse these, or it counts the IMU twice. They are independent from fix
/// to fix but for the IMU's share in them: the motion within one cycle and the solver's
/// starting point come from the tracker's IMU filter.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/fusion/imu_navigation.h"
#include "core/stream/pose_sample.h"
#include "sim/imu/imu_model.h"
#include "sim/lighthouse/pose_solver.h"
#include "sim/motion.h"
#include "sim/world/scene.h"

namespace camstick::sim::lighthouse {

struct TrackerOptions {
  SweepOptions sweep;
  SolverOptions solver;
  Constellation constellation = vive_controller_constellation();
  imu::ImuParameters imu;
  /// The tracker stops calling its pose valid this long after the last optical fix (s).
  double lost_after_s = 0.5;
  /// An optical solution farther than this chi-square(6) probability from the
  /// prediction is not fused (a wrong solve).
  double gate_probability = 0.99999;
};

/// Counters of what the tracker saw and did (for reports: nothing is dropped silently).
struct TrackerCounts {
  VisibilityCounts visibility;
  long cycles = 0, fixes = 0, gated = 0;
  /// Solutions of a first lock or re-lock (the sweeps taken as simultaneous): fused, but
  /// not offered as optical fixes (take_optical_fixes).
  long uncompensated_solutions = 0;
  std::map<std::string, long> failures;  ///< solve failures by reason
  std::vector<long> diodes_seen_per_station;
};

class LighthouseTracker {
 public:
  /// `device` is 1 or 2; the motion and the scene's config must outlive the tracker.
  LighthouseTracker(const world::WorldConfig& world, const world::StickFrames& stick, const Pose& T_W_B,
                    const Motion& motion, int device, const TrackerOptions& options, std::uint64_t dataset_seed);

  /// The tracker's output at t_s (increasing): the pose with its covariance, valid while
  /// a fix is recent; nullopt before the first fix.
  std::optional<PoseSample> output(double t_s);

  /// The optical solutions since the last call, in time order: stamped at their fix time
  /// (the mean of the cycle's slot times, before output() returns the cycle's end), with
  /// the solver's covariance (pose_solver.h), `valid`, device this tracker's. Every
  /// solution the solver accepted while tracking, also one the tracker's own gate then
  /// refused; not those of a first lock (TrackerCounts::uncompensated_solutions).
  std::vector<PoseSample> take_optical_fixes() { return std::exchange(optical_fixes_, {}); }

  const TrackerCounts& counts() const { return counts_; }
  /// Time of the last optical fix (s), -inf before the first.
  double last_fix_s() const { return last_fix_s_; }

 private:
  Pose T_W_H_true(double t_s) const;
  void run_cycle(long cycle);

  const Motion& motion_;
  int device_;
  TrackerOptions options_;
  world::StickFrames stick_;
  Pose T_S_H_;
  world::Scene scene_;
  imu::ImuModel imu_;
  std::mt19937_64 jitter_;
  fusion::ImuNavigation fixed_;           ///< the filter at the last fix
  fusion::ImuNavigation current_;         ///< fixed_ through every IMU sample since
  std::vector<ImuSample> since_fix_;      ///< IMU samples after fixed_'s time
  std::optional<ImuSample> last_folded_;  ///< the newest sample already in fixed_
  long next_imu_ = 0, next_cycle_ = 0;
  double gate_threshold_;
  double last_fix_s_ = -1e300;
  TrackerCounts counts_;
  std::vector<SweepHit> hits_;
  std::vector<PoseSample> optical_fixes_;  ///< solved since the last take_optical_fixes()
};

/// Checks that every station sees at least one diode of controller `device` at one of
/// `samples` poses along [0, duration_s] of the motion; InputError naming the station
/// otherwise (a station that sees nothing is a misplaced station).
void check_stations_see(const world::WorldConfig& world, const world::StickFrames& stick, const Pose& T_W_B,
                        const Motion& motion, int device, const TrackerOptions& options, double duration_s,
                        const std::string& file, int samples = 40);

}  // namespace camstick::sim::lighthouse
