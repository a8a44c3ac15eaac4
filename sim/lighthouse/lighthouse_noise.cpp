#include "sim/lighthouse/lighthouse_noise.h"
#include "core/units.h"

#include <cmath>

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
    const world::WorldConfig world =
        s.world && !s.world.IsNull() ? world::parse_world(s.world, s.file, "world") : world::default_world();
    const imu::ImuConfig imu = imu::imu_config(s);
    options_.imu = imu.parameters;
    const world::StickFrames stick{s.stick.T_S_H1, s.stick.T_S_H2, s.stick.T_S_C};
    check_stations_see(world, stick, s.T_W_B, c.motion, c.device, options_, c.duration_s, s.file);
    tracker_ = std::make_unique<LighthouseTracker>(world, stick, s.T_W_B, c.motion, c.device, options_, c.dataset_seed);
  }

  std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams&) override {
    if (!tracker_) throw std::logic_error("the lighthouse noise model was not attached to a scenario");
    auto out = tracker_->output(truth.t_s);
    if (out) out->device = truth.device;
    return out;
  }

 private:
  TrackerOptions options_;
  std::unique_ptr<LighthouseTracker> tracker_;
};

}  // namespace

std::unique_ptr<TrackerNoiseModel> make_lighthouse_noise(io::YamlMap& params) {
  TrackerOptions o;
  o.sweep.generation = static_cast<int>(params.integer_or("generation", 1, 1, 1));
  o.sweep.rotor_hz = params.number_or("rotor_hz", 60.0, 1.0, 1000.0);
  o.sweep.timing_jitter_s = params.number_or("timing_jitter_s", o.sweep.timing_jitter_s, 1e-12, 1e-3);
  o.sweep.max_incidence_rad = params.number_or("max_incidence_deg", 80.0, 1.0, 90.0) * kDeg;
  o.lost_after_s = params.number_or("lost_after_s", o.lost_after_s, 0.0, 60.0);
  if (params.has("constellation")) {
    o.constellation = parse_constellation(params.raw("constellation"), params.file(),
                                          params.prefix().empty() ? "constellation" : params.prefix() + ".constellation",
                                          "the controllers");
  }
  return std::make_unique<LighthouseNoise>(o);
}

}  // namespace camstick::sim::lighthouse
