// E4 on a shortened paper scenario: the report has every filter's error, the ordering the
// issue expects, and the paper's values beside ours.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/fusion/filter_registry.h"
#include "experiments/experiment.h"
#include "tests/support/temp_dir.h"

namespace camstick::experiments {
namespace {

TEST(FusionUkfExperiment, ReportsEveryFilterAndTheBestBeatsThePaper) {
  const testing::TempDir dir;
  ReproduceOptions o;
  o.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  o.out_dir = dir.path();
  o.max_duration_s = 20.0;
  o.max_datasets = 2;
  o.figures = true;
  o.progress = false;
  const ExperimentResult r = registered_experiments().at("E4").run(o);
  ASSERT_EQ(r.json["datasets"].size(), 2u);
  EXPECT_EQ(r.json["best_filter"], "eskf");
  EXPECT_DOUBLE_EQ(r.json["paper"]["paper_ukf_mm"].get<double>(), 2.44);
  EXPECT_DOUBLE_EQ(r.json["paper"]["paper_ukf_deg"].get<double>(), 0.09);
  EXPECT_EQ(r.json["paper_real"].size(), 5u);
  for (const auto& d : r.json["datasets"]) {
    for (const char* key : {"controller1", "controller2", "average", "paper_ukf", "best_filter", "smoother"}) {
      ASSERT_TRUE(d.contains(std::string(key) + "_mm")) << key;
      ASSERT_TRUE(d.contains(std::string(key) + "_deg")) << key;
    }
    const auto v = [&](const char* key) { return d[key].get<double>(); };
    // Fused beats each controller and their average; the best causal filter is clearly
    // better than the paper's 2.44 mm / 0.09 deg (E4: by 7x and 4x, so a factor 2 is a
    // wide margin over the 20 s sampling error); the smoother better still.
    EXPECT_LT(v("paper_ukf_mm"), v("average_mm"));
    EXPECT_LT(v("average_mm"), std::min(v("controller1_mm"), v("controller2_mm")));
    EXPECT_LT(v("best_filter_mm"), 0.5 * 2.44);
    EXPECT_LT(v("best_filter_deg"), 0.5 * 0.09);
    EXPECT_LT(v("smoother_mm"), v("best_filter_mm"));
    EXPECT_LT(v("smoother_deg"), v("best_filter_deg"));
    EXPECT_TRUE(d["best_filter_nees"].contains("within"));
  }
  ASSERT_EQ(r.figures.size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / r.figures[0]));
  EXPECT_NE(r.markdown.find("paper sim UKF: **2.44**"), std::string::npos);
  EXPECT_EQ(r.json["process_noise_sweep"].size(), 9u);
  // Every registered filter is a column, or is named as one this dataset cannot drive
  // (so "rl-ukf" appears as soon as core/fusion registers it).
  for (const std::string& name : fusion::filter_names()) {
    std::string key = name;
    std::replace(key.begin(), key.end(), '-', '_');
    const bool column = r.json["datasets"][0].contains(key + "_mm");
    const bool named = r.json["unavailable_filters"].contains(name);
    EXPECT_TRUE(column || named) << name;
    if (column) EXPECT_NE(r.markdown.find("| " + name + " |"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace camstick::experiments
