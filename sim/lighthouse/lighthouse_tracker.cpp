#include "sim/lighthouse/lighthouse_tracker.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/fusion/chi_square.h"
#include "core/geometry/se3.h"
#include "sim/random_streams.h"

namespace camstick::sim::lighthouse {
namespace {

fusion::ImuNoise filter_noise(const imu::ImuParameters& p) {
  fusion::ImuNoise n = p.noise;
  // A perfect simulated bias is still not known exactly to the tracker's filter.
  n.initial_gyro_bias_sigma = std::max(n.initial_gyro_bias_sigma, 1e-6);
  n.initial_accel_bias_sigma = std::max(n.initial_accel_bias_sigma, 1e-6);
  return n;
}

}  // namespace

LighthouseTracker::LighthouseTracker(const world::WorldConfig& world, const world::StickFrames& stick,
                                     const Pose& T_W_B, const Motion& motion, int device, const TrackerOptions& options,
                                     std::uint64_t dataset_seed)
    : motion_(motion),
      device_(device),
      options_(options),
      stick_(stick),
      T_S_H_(device == 1 ? stick.T_S_H1 : stick.T_S_H2),
      scene_(world, stick, T_W_B),
      imu_(options.imu, make_stream(dataset_seed, "imu", device)),
      jitter_(make_stream(dataset_seed, "lighthouse.jitter", device)),
      fixed_(filter_noise(options.imu)),
      current_(filter_noise(options.imu)),
      gate_threshold_(options.gate_probability >= 1.0 ? 1e300
                                                      : fusion::chi_square_quantile(options.gate_probability, 6)) {
  counts_.diodes_seen_per_station.assign(world.base_stations.size(), 0);
}

Pose LighthouseTracker::T_W_H_true(double t_s) const { return motion_.T_W_S(t_s) * T_S_H_; }

void LighthouseTracker::run_cycle(long cycle) {
  const int stations = static_cast<int>(scene_.config().base_stations.size());
  const double slot = options_.sweep.slot_s();
  const double start = static_cast<double>(cycle) * 2 * stations * slot;
  hits_.clear();
  for (int s = 0; s < stations; ++s) {
    for (int axis = 0; axis < 2; ++axis) {
      const double t = start + (2 * s + axis + 0.5) * slot;
      const Pose T_W_S = motion_.T_W_S(t);
      scene_.set_stick_pose(T_W_S, t);
      const size_t before = hits_.size();
      sweep(scene_, s, axis, t, T_W_S * T_S_H_, device_, options_.constellation, options_.sweep, jitter_, hits_,
            &counts_.visibility);
      counts_.diodes_seen_per_station[s] += static_cast<long>(hits_.size() - before);
    }
  }
  ++counts_.cycles;
  const double t_fix = start + stations * slot;  // the mean of the slot times
  const double next_start = start + 2 * stations * slot;
  // Bring the filter from its last fix to the fix time through the IMU samples before it.
  fusion::ImuNavigation at_fix = fixed_;
  size_t used = 0;
  for (; used < since_fix_.size() && since_fix_[used].t_s <= t_fix; ++used) {
    at_fix.propagate(since_fix_[used].t_s);
    at_fix.set_imu(since_fix_[used]);
  }
  at_fix.propagate(t_fix);
  const bool tracking = at_fix.initialized() && t_fix - last_fix_s_ <= options_.lost_after_s;
  const Pose initial = tracking ? at_fix.T_W_I() : T_W_H_true(t_fix);
  // The sweeps are taken at different times while the stick moves (~1 mm in a cycle at
  // the square's speed, more than the angle noise): a tracker that is tracking refers
  // each hit to the fix time with its IMU's motion, as real trackers do. A first lock
  // has no motion estimate and takes the sweeps as simultaneous.
  std::map<double, Pose> T_H_Ht;  // at each slot time of this cycle's hits
  if (tracking) {
    for (const SweepHit& h : hits_) T_H_Ht.emplace(h.t_s, Pose::Identity());
    const Pose T_H_W_fix = at_fix.T_W_I().inverse();
    fusion::ImuNavigation at = fixed_;
    size_t k = 0;
    for (auto& [t_s, T] : T_H_Ht) {  // increasing times: one pass through the IMU samples
      for (; k < since_fix_.size() && since_fix_[k].t_s <= t_s; ++k) {
        at.propagate(since_fix_[k].t_s);
        at.set_imu(since_fix_[k]);
      }
      fusion::ImuNavigation at_t = at;
      at_t.propagate(t_s);
      T = T_H_W_fix * at_t.T_W_I();
    }
  }
  const HitMotion motion = tracking ? HitMotion([&T_H_Ht](double t_s) { return T_H_Ht.at(t_s); }) : HitMotion();
  const SolveResult r = solve_pose(hits_, options_.constellation, scene_.config().base_stations, initial,
                                   options_.sweep.angle_sigma_rad(), options_.solver, motion);
  bool fused = false;
  // A first lock's sweeps are taken as simultaneous, an error its covariance leaves out:
  // only the motion-compensated solutions are offered as fixes (the others counted).
  if (r.solution && tracking)
    optical_fixes_.push_back({t_fix, device_, r.solution->T_W_H, r.solution->covariance, true});
  if (r.solution && !tracking) ++counts_.uncompensated_solutions;
  if (!r.solution) {
    ++counts_.failures[to_string(r.failure)];
  } else if (!tracking) {
    at_fix.initialize(t_fix, r.solution->T_W_H, r.solution->covariance);
    const ImuSample* held = used > 0 ? &since_fix_[used - 1] : (last_folded_ ? &*last_folded_ : nullptr);
    if (held) at_fix.set_imu(*held);
    fused = true;
  } else if (at_fix.mahalanobis2(r.solution->T_W_H, r.solution->covariance, Pose::Identity()) > gate_threshold_) {
    ++counts_.gated;
  } else {
    at_fix.update(r.solution->T_W_H, r.solution->covariance, Pose::Identity());
    fused = true;
  }
  if (fused) {
    ++counts_.fixes;
    fixed_ = at_fix;
    last_fix_s_ = t_fix;
    if (used > 0) last_folded_ = since_fix_[used - 1];
    since_fix_.erase(since_fix_.begin(), since_fix_.begin() + static_cast<long>(used));
  }
  // Every later fix is after next_start: the samples before it can be folded into the
  // filter, so an output never re-applies more than one cycle of IMU samples.
  size_t folded = 0;
  for (; folded < since_fix_.size() && since_fix_[folded].t_s <= next_start; ++folded) {
    fixed_.propagate(since_fix_[folded].t_s);
    fixed_.set_imu(since_fix_[folded]);
    last_folded_ = since_fix_[folded];
  }
  since_fix_.erase(since_fix_.begin(), since_fix_.begin() + static_cast<long>(folded));
  // The output state: the filter brought up to the newest IMU sample.
  current_ = fixed_;
  for (const ImuSample& sample : since_fix_) {
    current_.propagate(sample.t_s);
    current_.set_imu(sample);
  }
}

std::optional<PoseSample> LighthouseTracker::output(double t_s) {
  const double imu_dt = 1.0 / options_.imu.rate_hz;
  const int stations = static_cast<int>(scene_.config().base_stations.size());
  const double cycle_s = 2 * stations * options_.sweep.slot_s();
  // Events in time order: IMU samples and the ends of sweep cycles (when a fix is known).
  for (;;) {
    const double t_imu = static_cast<double>(next_imu_) * imu_dt;
    const double t_cycle_end = static_cast<double>(next_cycle_ + 1) * cycle_s;
    if (t_imu > t_s && t_cycle_end > t_s) break;
    if (t_imu <= t_cycle_end) {
      since_fix_.push_back(imu_.sample(kinematics(motion_, t_imu, T_S_H_), t_imu, device_));
      current_.propagate(t_imu);
      current_.set_imu(since_fix_.back());
      ++next_imu_;
    } else {
      run_cycle(next_cycle_++);
    }
  }
  if (!fixed_.initialized()) return std::nullopt;
  fusion::ImuNavigation now = current_;
  now.propagate(t_s);
  PoseSample out;
  out.t_s = t_s;
  out.device = device_;
  out.T_W_H = now.T_W_I();
  out.covariance = now.pose_covariance(Pose::Identity());
  out.valid = t_s - last_fix_s_ <= options_.lost_after_s;
  return out;
}

void check_stations_see(const world::WorldConfig& world, const world::StickFrames& stick, const Pose& T_W_B,
                        const Motion& motion, int device, const TrackerOptions& options, double duration_s,
                        const std::string& file, int samples) {
  world::Scene scene(world, stick, T_W_B);
  const Pose T_S_H = device == 1 ? stick.T_S_H1 : stick.T_S_H2;
  for (size_t s = 0; s < world.base_stations.size(); ++s) {
    bool seen = false;
    for (int k = 0; k < samples && !seen; ++k) {
      const double t = duration_s * k / std::max(1, samples - 1);
      const Pose T_W_S = motion.T_W_S(t);
      scene.set_stick_pose(T_W_S);
      const Pose T_W_H = T_W_S * T_S_H;
      for (const Diode& d : options.constellation.diodes) {
        if (diode_visibility(scene, world.base_stations[s], T_W_H * d.p_H, T_W_H.linear() * d.n_H,
                             options.sweep.max_incidence_rad, scene.controller_body(device)) == Visibility::kSeen) {
          seen = true;
          break;
        }
      }
    }
    if (!seen) {
      throw InputError(
          fmt::format("{}: base station '{}' sees no diode of controller {} at any of {} poses along "
                      "the motion (expected it to face the tracked volume: check position_W and look_at_W)",
                      file, world.base_stations[s].name, device, samples));
    }
  }
}

}  // namespace camstick::sim::lighthouse
