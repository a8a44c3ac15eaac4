// A filter registered through the one filter table (core/fusion/filter_registry.h), and
// nothing else, is known wherever a filter is named: `camstick fuse --filter` (the command
// run in this process, with --smooth too), the nodes' configuration check, the smoother's
// list and the experiments' comparisons. The throw-away filter is eskf under another
// name, so its runs must be eskf's: the registered filter is the one that ran. (Here, not
// in tests/core: it needs the program's commands and the node's configuration.)
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli/command.h"
#include "core/errors.h"
#include "core/fusion/eskf.h"
#include "core/fusion/filter_registry.h"
#include "core/io/atomic_file.h"
#include "drivers/live/node_config.h"
#include "experiments/estimators.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

constexpr const char* kName = "test-throwaway";

/// eskf under the name kName.
class ThrowAwayFilter : public fusion::Eskf {
 public:
  using Eskf::Eskf;
  std::string name() const override { return kName; }
  std::unique_ptr<fusion::PoseFilter> clone() const override { return std::make_unique<ThrowAwayFilter>(*this); }
  void assign(const fusion::PoseFilter& other) override { *this = static_cast<const ThrowAwayFilter&>(other); }
};

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// Runs `camstick ARGS` in this process, as the program's main does (commands set up after
/// the registration, so that their help and checks see the table as it is now).
void run_camstick(const std::string& args, std::string* help_of_fuse = nullptr) {
  CLI::App app;
  app.require_subcommand(1);
  for (const auto& [name, setup] : cli::registered_commands()) setup(app);
  if (help_of_fuse) *help_of_fuse = app.get_subcommand("fuse")->help();
  app.parse(args, false);
}

drivers::NodeConfig node_config_with_filter(const std::string& filter) {
  return drivers::NodeConfig::from_yaml(YAML::Load("filter: " + filter), "node.yaml");
}

class FilterRegistration : public ::testing::Test {
 protected:
  void TearDown() override {
    if (contains(fusion::filter_names(), kName)) fusion::unregister_filter(kName);
  }
  static void register_throwaway() {
    fusion::FilterDescriptor d;
    d.name = kName;
    d.description = "eskf under another name (a test's)";
    d.make = [](const fusion::FusionOptions& o) { return std::make_unique<ThrowAwayFilter>(o); };
    d.gates_itself = true;
    d.smoother = fusion::filter_descriptor("eskf").smoother;
    fusion::register_filter(d);
  }
};

TEST_F(FilterRegistration, UnknownBeforeItIsRegistered) {
  EXPECT_FALSE(contains(fusion::filter_names(), kName));
  EXPECT_THROW(node_config_with_filter(kName), InputError);
  EXPECT_FALSE(contains(experiments::compared_filters(), kName));
}

TEST_F(FilterRegistration, IsInEveryListAfterOneRegistration) {
  register_throwaway();
  EXPECT_TRUE(contains(fusion::filter_names(), kName));
  EXPECT_TRUE(contains(fusion::smoothable_filters(), kName));
  EXPECT_EQ(node_config_with_filter(kName).filter, kName);
  EXPECT_TRUE(contains(experiments::compared_filters(), kName));
  EXPECT_FALSE(contains(experiments::baseline_filters(), kName));
  EXPECT_TRUE(contains(experiments::vive_real_estimators(), kName));
  EXPECT_TRUE(contains(experiments::vive_real_estimators(), fusion::smoother_name(kName)));
  // A second registration of the name, and the removal of a built-in filter, are refused.
  EXPECT_THROW(register_throwaway(), InputError);
  EXPECT_THROW(fusion::unregister_filter("eskf"), InputError);
}

TEST_F(FilterRegistration, FuseRunsItCausallyAndSmoothed) {
  testing::TempDir tmp;
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = 4.0;
  const std::filesystem::path data = tmp.path() / "square";
  sim::write_dataset(sim::simulate(scenario, 1), scenario, data);
  const std::string fuse = "fuse " + data.string() + " --calib " + (data / "truth/handeye.yaml").string();
  const auto trajectory = [](const std::filesystem::path& out) {
    const std::string text = io::read_file(out / "camera.tum");
    return text.substr(text.find('\n') + 1);  // without the header, which names the filter
  };

  EXPECT_THROW(run_camstick(fuse + " --filter " + kName + " --out " + (tmp.path() / "none").string()), InputError);
  register_throwaway();
  std::string help;
  run_camstick(fuse + " --filter " + kName + " --out " + (tmp.path() / "throwaway").string(), &help);
  EXPECT_NE(help.find(kName), std::string::npos) << help;
  run_camstick(fuse + " --filter eskf --out " + (tmp.path() / "eskf").string());
  EXPECT_EQ(trajectory(tmp.path() / "throwaway"), trajectory(tmp.path() / "eskf"));
  EXPECT_NE(io::read_file(tmp.path() / "throwaway" / "camera.tum").find(kName), std::string::npos);

  run_camstick(fuse + " --smooth --filter " + kName + " --out " + (tmp.path() / "throwaway_smoothed").string());
  run_camstick(fuse + " --smooth --out " + (tmp.path() / "eskf_smoothed").string());
  EXPECT_EQ(trajectory(tmp.path() / "throwaway_smoothed"), trajectory(tmp.path() / "eskf_smoothed"));
  EXPECT_NE(io::read_file(tmp.path() / "throwaway_smoothed" / "camera.tum").find(fusion::smoother_name(kName)),
            std::string::npos);
}

}  // namespace
}  // namespace camstick
