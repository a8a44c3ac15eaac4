// E7: how often and how long the physical tracker loses each controller along the square,
// per base-station layout, and where in the tank the stations see the controllers
// (experiments/occlusion_experiment.h).
#include "experiments/occlusion_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/errors.h"
#include "core/version.h"
#include "sim/lighthouse/lighthouse_noise.h"
#include "sim/lighthouse/sweep_model.h"
#include "sim/motion.h"
#include "sim/simulator.h"
#include "sim/world/scene.h"

namespace camstick::experiments {
namespace {

constexpr double kGridStep_m = 0.1;
constexpr double kGridHalfX_m = 1.0, kGridHalfY_m = 0.4;  // inside the 2.2 x 1 m tank

struct LayoutSpec {
  std::string name;
  std::string stations_yaml;  ///< world.base_stations override; empty: the scenario's own
};

/// A station at (x, y, z) (m) looking at the tank's centre 1 m above the floor, with the
/// paper's field of view; z defaults to the paper's 2.3 m.
std::string station(const std::string& name, double x, double y, double z = 2.3) {
  return fmt::format(
      "{{name: {}, position_W: [{:.1f}, {:.1f}, {:.1f}], look_at_W: [0.0, 0.0, 1.0], fov_deg: [150.0, 110.0]}}", name,
      x, y, z);
}

std::vector<LayoutSpec> layouts() {
  return {{"scenario's layout (far side)", ""},
          {"both behind the operator",
           "[" + station("near_left", -2.1, 1.6) + ", " + station("near_right", 2.1, 1.6) + "]"},
          {"diagonal", "[" + station("far_left", -2.1, -1.6) + ", " + station("near_right", 2.1, 1.6) + "]"},
          {"one station", "[" + station("far_left", -2.1, -1.6) + "]"},
          {"both behind the operator, low",
           "[" + station("near_left_low", -2.1, 1.6, 1.5) + ", " + station("near_right_low", 2.1, 1.6, 1.5) + "]"},
          {"one station behind the operator, low", "[" + station("near_centre_low", 0.0, 1.6, 1.5) + "]"}};
}

/// Outages of `device` from the delivered samples over the tracking stamps, counted from
/// the controller's first valid pose.
ControllerOutages outages_of(const sim::SimulatedDataset& d, int device, std::vector<bool>& lost) {
  std::set<double> delivered;
  for (const PoseSample& s : d.delivered_samples()) {
    if (s.device == device) delivered.insert(s.t_s);
  }
  ControllerOutages out;
  const Trajectory& stamps = d.truth_controller_1;
  lost.assign(stamps.size(), false);
  if (delivered.empty()) {
    out.lost_percent = 100.0;
    std::fill(lost.begin(), lost.end(), true);
    return out;
  }
  const double first = *delivered.begin();
  const double dt = stamps.size() > 1 ? stamps[1].t_s - stamps[0].t_s : 0.0;
  long counted = 0, lost_count = 0, run = 0;
  double total_outage_s = 0.0;
  const auto close_run = [&] {
    if (run == 0) return;
    ++out.outages;
    out.longest_s = std::max(out.longest_s, run * dt);
    total_outage_s += run * dt;
    run = 0;
  };
  for (size_t k = 0; k < stamps.size(); ++k) {
    if (stamps[k].t_s < first) continue;
    ++counted;
    lost[k] = !delivered.count(stamps[k].t_s);
    if (lost[k]) {
      ++lost_count;
      ++run;
    } else {
      close_run();
    }
  }
  close_run();
  out.lost_percent = counted ? 100.0 * lost_count / counted : 0.0;
  out.mean_s = out.outages ? total_outage_s / out.outages : 0.0;
  return out;
}

/// Per grid cell: the diodes of the worse-seen controller that the stations see (summed
/// over stations), and in `fixable` whether every station sees >= min_diodes of both.
std::vector<MapCell> coverage_map(const sim::Scenario& s, const sim::Motion& motion,
                                  std::vector<int>& stations_seeing) {
  const sim::world::WorldConfig world = sim::lighthouse::scenario_world(s);
  const sim::lighthouse::TrackerOptions options = sim::lighthouse::tracker_options(s);
  const sim::world::StickFrames stick = sim::lighthouse::stick_frames(s);
  sim::world::Scene scene(world, stick, s.T_W_B);
  const int stations = static_cast<int>(world.base_stations.size());
  stations_seeing.clear();
  const Pose start = motion.T_W_S(0.0);
  std::vector<MapCell> cells;
  const int nx = static_cast<int>(std::lround(2 * kGridHalfX_m / kGridStep_m));
  const int ny = static_cast<int>(std::lround(2 * kGridHalfY_m / kGridStep_m));
  for (int iy = 0; iy <= ny; ++iy) {
    for (int ix = 0; ix <= nx; ++ix) {
      Pose T_W_S = start;
      T_W_S.translation().x() = -kGridHalfX_m + ix * kGridStep_m;
      T_W_S.translation().y() = -kGridHalfY_m + iy * kGridStep_m;
      scene.set_stick_pose(T_W_S);
      int worse = stations, worse_diodes = std::numeric_limits<int>::max();
      for (int device = 1; device <= 2; ++device) {
        const Pose T_W_H = T_W_S * (device == 1 ? stick.T_S_H1 : stick.T_S_H2);
        int seeing = 0, diodes = 0;
        for (const sim::world::BaseStationConfig& station : world.base_stations) {
          int seen = 0;
          for (const sim::lighthouse::Diode& diode : options.constellation.diodes) {
            if (sim::lighthouse::diode_visibility(scene, station, T_W_H * diode.p_H, T_W_H.linear() * diode.n_H,
                                                  options.sweep.max_incidence_rad, scene.controller_body(device)) ==
                sim::lighthouse::Visibility::kSeen) {
              ++seen;
            }
          }
          if (seen >= options.solver.min_diodes) ++seeing;
          diodes += seen;
        }
        worse = std::min(worse, seeing);
        worse_diodes = std::min(worse_diodes, diodes);
      }
      cells.push_back({T_W_S.translation().x(), T_W_S.translation().y(), static_cast<double>(worse_diodes)});
      stations_seeing.push_back(worse);
    }
  }
  return cells;
}

}  // namespace

OcclusionResult run_occlusion(const ReproduceOptions& options) {
  OcclusionResult result;
  result.grid_step_m = kGridStep_m;
  ReproduceOptions one = options;
  one.max_datasets = 1;
  for (const LayoutSpec& spec : layouts()) {
    progress(options, "E7", "layout: " + spec.name);
    ReproduceOptions o = one;
    if (!spec.stations_yaml.empty()) o.overrides.push_back({"world.base_stations", spec.stations_yaml});
    const sim::Scenario s = load_scenario_for(o, "lighthouse_square.yaml");
    result.scenario_file = s.file;
    result.duration_s = s.durations_s.front();
    result.tracking_hz = s.rates.tracking_hz;
    result.min_diodes = sim::lighthouse::tracker_options(s).solver.min_diodes;
    LayoutOutcome layout;
    layout.name = spec.name;
    for (const auto& station : sim::lighthouse::scenario_world(s).base_stations)
      layout.stations_W.push_back(station.position_W);
    try {
      const sim::SimulatedDataset d = sim::simulate(s, 1, sim::ImuStreams::kSkip);
      std::vector<bool> lost[2];
      for (int device = 1; device <= 2; ++device)
        layout.controller[device - 1] = outages_of(d, device, lost[device - 1]);
      long both = 0;
      for (size_t k = 0; k < lost[0].size(); ++k) both += lost[0][k] && lost[1][k];
      layout.both_lost_percent = lost[0].empty() ? 0.0 : 100.0 * both / static_cast<double>(lost[0].size());
      std::vector<int> seeing;
      const auto motion = sim::make_motion(s, d.seed);
      layout.map = coverage_map(s, *motion, seeing);
      const int stations = static_cast<int>(layout.stations_W.size());
      long full = 0, blind = 0;
      for (const int n : seeing) {
        full += n == stations;
        blind += n == 0;
      }
      layout.map_min_diodes = std::numeric_limits<double>::max();
      for (const MapCell& c : layout.map) {
        layout.map_min_diodes = std::min(layout.map_min_diodes, c.value);
        layout.map_mean_diodes += c.value / static_cast<double>(layout.map.size());
      }
      layout.map_full_coverage_percent = 100.0 * full / static_cast<double>(layout.map.size());
      layout.map_blind_percent = 100.0 * blind / static_cast<double>(layout.map.size());
    } catch (const InputError& e) {
      // A layout the simulator refuses (a station that sees no diode) is a result too.
      layout.refused = e.what();
    }
    result.layouts.push_back(std::move(layout));
  }
  if (options.figures) {
    std::vector<LayoutMap> maps;
    double most = 1.0;
    for (const LayoutOutcome& l : result.layouts) {
      if (!l.refused.empty()) continue;
      maps.push_back({l.name, l.map});
      for (const MapCell& c : l.map) most = std::max(most, c.value);
    }
    if (!maps.empty()) {
      result.figures.push_back(plot_layout_maps(
          options.out_dir, "e7_occlusion_map.png",
          fmt::format("E7: diodes of the worse-seen controller in view (lighthouse_square, commit {})", git_commit()),
          "diodes seen", most, maps));
    }
  }
  return result;
}

CAMSTICK_REGISTER_RUN_AND_REPORT("E7",
                                 "Occlusion: how often and how long each controller is lost, per base-station layout",
                                 run_occlusion, report_occlusion);

}  // namespace camstick::experiments
