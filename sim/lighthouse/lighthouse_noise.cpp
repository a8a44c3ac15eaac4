#include "sim/lighthouse/lighthouse_noise.h"
#include "core/units.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"

#include "sim/imu/imu_config.h"
#include "sim/lighthouse/lighthouse_tracker.h"

namespace camstick::sim::lighthouse {
namespace {

constexpr double kDeg = units::kRadPerDeg;

class LighthouseNoise : public TrackerNoiseModel {
 public:
  explicit LighthouseNoise(const TrackerOptions& options) : options_(options) {}

  void attach(const NoiseContext& c) override {
    const Scenario& s = c.scenario;
    const world::WorldConfig world = scenario_world(s);
    options_.imu = imu::imu_config(s).parameters;
    const world::StickFrames stick = stick_frames(s);
    check_stations_see(world, stick, s.T_W_B, c.motion, c.device, options_, c.duration_s, s.file);
    tracker_ = std::make_unique<LighthouseTracker>(world, stick, s.T_W_B, c.motion, c.device, options_, c.dataset_seed);
  }

  std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams&) override {
    if (!tracker_) throw std::logic_error("the lighthouse noise model was not attached to a scenario");
    auto out = tracker_->output(truth.t_s);
    if (out) out->device = truth.device;
    return out;
  }

  std::vector<PoseSample> take_optical_fixes() override {
    return tracker_ ? tracker_->take_optical_fixes() : std::vector<PoseSample>{};
  }

 private:
  TrackerOptions options_;
  std::unique_ptr<LighthouseTracker> tracker_;
};

}  // namespace

TrackerOptions read_tracker_options(io::YamlMap& params) {
  TrackerOptions o;
  o.sweep.generation = static_cast<int>(params.integer_or("generation", 1, 1, 1));
  o.sweep.rotor_hz = params.number_or("rotor_hz", 60.0, 1.0, 1000.0);
  o.sweep.timing_jitter_s = params.number_or("timing_jitter_s", o.sweep.timing_jitter_s, 1e-12, 1e-3);
  o.sweep.max_incidence_rad = params.number_or("max_incidence_deg", 80.0, 1.0, 90.0) * kDeg;
  o.lost_after_s = params.number_or("lost_after_s", o.lost_after_s, 0.0, 60.0);
  if (params.has("constellation")) {
    o.constellation = parse_constellation(
        params.raw("constellation"), params.file(),
        params.prefix().empty() ? "constellation" : params.prefix() + ".constellation", "the controllers");
  }
  return o;
}

std::unique_ptr<TrackerNoiseModel> make_lighthouse_noise(io::YamlMap& params) {
  return std::make_unique<LighthouseNoise>(read_tracker_options(params));
}

TrackerOptions tracker_options(const Scenario& s) {
  if (s.tracker_noise.kind != "lighthouse") {
    throw InputError(
        fmt::format("{}: tracker_noise.profile '{}' (expected 'lighthouse')", s.file, s.tracker_noise.kind));
  }
  io::YamlMap params(s.tracker_noise.params, s.tracker_noise.file, s.tracker_noise.prefix);
  params.string("profile");
  TrackerOptions o = read_tracker_options(params);
  params.finish();
  o.imu = imu::imu_config(s).parameters;
  return o;
}

world::WorldConfig scenario_world(const Scenario& s) {
  return s.world && !s.world.IsNull() ? world::parse_world(s.world, s.file, "world") : world::default_world();
}

world::StickFrames stick_frames(const Scenario& s) { return {s.stick.T_S_H1, s.stick.T_S_H2, s.stick.T_S_C}; }

}  // namespace camstick::sim::lighthouse
