// The lighthouse tracker profile end to end on short runs of lighthouse_square: its bad
// inputs (a base station that sees nothing, an unknown body) and dropouts from geometry
// (a hand over both controllers): the fusion is invalid after the timeout.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/fusion_yaml.h"
#include "core/fusion/streaming_fusion.h"
#include "core/geometry/se3.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/support/scenario_text.h"

namespace camstick::sim {
namespace {

using camstick::testing::replaced;
using camstick::testing::scenario_text;

Scenario short_run(double duration_s, const std::string& covers = "") {
  std::string text = scenario_text("lighthouse_square.yaml");
  text = replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [" + std::to_string(duration_s) + "]");
  text = replaced(text, "count: 5", "count: 1");
  if (!covers.empty()) text = replaced(text, "  base_stations:\n", "  covers: " + covers + "\n  base_stations:\n");
  return parse_scenario(text, "lighthouse_square.yaml");
}

struct FusedRun {
  std::vector<fusion::CameraEstimate> estimates;
  std::vector<Pose> truth;
};

FusedRun fuse(const SimulatedDataset& d, const Scenario& s, const std::string& filter) {
  const fusion::FusionOptions options = fusion::read_fusion_options(s.fusion, s.file);
  fusion::StreamingFusion f(fusion::make_filter(filter, options), d.T_H1_C, d.T_H2_C, options);
  FusedRun out;
  size_t next = 0;
  const std::vector<ImuSample>& imu = d.imu.at(1);
  size_t next_imu = 0;
  for (size_t k = 0; k < d.truth_camera.size(); ++k) {
    const double t = d.truth_camera[k].t_s;
    while (next_imu < imu.size() && imu[next_imu].t_s <= t) f.push(imu[next_imu++]);
    while (next < d.delivered.size() && d.delivered[next].t_s <= t) f.push(d.delivered[next++]);
    out.estimates.push_back(f.estimate(t));
    out.truth.push_back(d.truth_camera[k].pose);
  }
  return out;
}

TEST(LighthouseTracker, BaseStationThatSeesNothingIsAnInputErrorNamingIt) {
  std::string text = scenario_text("lighthouse_square.yaml");
  text = replaced(text, "count: 5", "count: 1");
  text = replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [2]");
  text = replaced(text, "{name: lighthouse_2, position_W: [2.1, -1.6, 2.3], look_at_W: [0.0, 0.0, 1.0]",
                  "{name: lighthouse_2, position_W: [2.1, -1.6, 2.3], look_at_W: [6.0, -4.0, 2.0]");
  const Scenario s = parse_scenario(text, "s.yaml");
  try {
    simulate(s, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("base station 'lighthouse_2' sees no diode"), std::string::npos) << e.what();
  }
}

TEST(LighthouseTracker, UnknownBodyInTheWorldIsAnInputErrorAtLoad) {
  std::string text = scenario_text("lighthouse_square.yaml");
  text = replaced(text, "  base_stations:\n", "  table: {size_m: [1, 1, 1]}\n  base_stations:\n");
  try {
    parse_scenario(text, "s.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown body 'world.table'"), std::string::npos) << e.what();
  }
}

TEST(LighthouseTracker, LossOfBothControllersIsInvalidAfterTheTimeout) {
  const Scenario s = short_run(6.0, "[{controller: 1, from_s: 3.0, to_s: 5.0}, {controller: 2, from_s: 3.0, to_s: 5.0}]");
  const SimulatedDataset d = simulate(s, 1);
  const fusion::FusionOptions options = fusion::read_fusion_options(s.fusion, s.file);
  const FusedRun run = fuse(d, s, "eskf");
  // The trackers keep delivering IMU poses for lost_after_s (0.5 s) after the last fix,
  // then stop; the fusion is invalid from timeout_s after the last accepted sample.
  for (const fusion::CameraEstimate& e : run.estimates) {
    if (e.t_s > 3.0 + 0.5 + options.timeout_s + 0.05 && e.t_s < 5.0) {  // braces: gtest macros are if-else
      EXPECT_FALSE(e.valid) << e.t_s;
      EXPECT_EQ(e.status, fusion::CameraEstimate::Status::kTimedOut) << e.t_s;
    }
    if (e.t_s > 1.0 && e.t_s < 3.0) {
      EXPECT_TRUE(e.valid) << e.t_s;
    }
  }
}

}  // namespace
}  // namespace camstick::sim
