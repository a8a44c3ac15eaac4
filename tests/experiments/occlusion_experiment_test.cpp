// E7 on short runs: the scenario's layout (the paper's rule: the operator never between
// the stations and the controllers) loses neither controller, while a single low
// station behind the operator has blind cells on the map and outages along the square.
#include "experiments/occlusion_experiment.h"

#include <gtest/gtest.h>

namespace camstick::experiments {
namespace {

TEST(OcclusionExperiment, ThePapersLayoutLosesNothingAndALowStationBehindTheOperatorIsBlind) {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 30.0;
  options.figures = false;
  options.progress = false;
  const OcclusionResult r = run_occlusion(options);
  ASSERT_GE(r.layouts.size(), 2u);
  const LayoutOutcome& own = r.layouts.front();
  ASSERT_TRUE(own.refused.empty()) << own.refused;
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(own.controller[c].outages, 0) << "controller " << c + 1;
    EXPECT_EQ(own.controller[c].lost_percent, 0.0) << "controller " << c + 1;
  }
  EXPECT_EQ(own.map_blind_percent, 0.0);
  EXPECT_EQ(own.map_full_coverage_percent, 100.0);
  const LayoutOutcome& low = r.layouts.back();
  ASSERT_TRUE(low.refused.empty()) << low.refused;
  EXPECT_EQ(low.stations_W.size(), 1u);
  EXPECT_GT(low.map_blind_percent, 0.0);
  EXPECT_EQ(low.map_min_diodes, 0.0);
  EXPECT_GT(std::max(low.controller[0].lost_percent, low.controller[1].lost_percent), 0.0);
  for (const LayoutOutcome& l : r.layouts) {
    for (int c = 0; c < 2; ++c) {
      // An outage count and a lost share describe the same stamps.
      EXPECT_EQ(l.controller[c].outages > 0, l.controller[c].lost_percent > 0.0) << l.name;
      EXPECT_LE(l.controller[c].longest_s, r.duration_s) << l.name;
    }
  }
  const ExperimentResult report = report_occlusion(r);
  EXPECT_EQ(report.json["layouts"].size(), r.layouts.size());
}

}  // namespace
}  // namespace camstick::experiments
