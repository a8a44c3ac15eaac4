// `camstick import` / `camstick export` on rosbags, run as users run them: a bag without
// the expected topics exits 2 with one line listing what it has; export then import gives
// the dataset back.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>

#include <fstream>
#include <sstream>

#include "core/io/dataset_io.h"
#include "core/io/dataset.h"
#include "drivers/ros1/process.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/support/temp_dir.h"

namespace camstick::drivers {
namespace {

using camstick::testing::TempDir;

int run(const std::vector<std::string>& args, const std::filesystem::path& dir, std::string* err) {
  std::vector<std::string> argv = {CAMSTICK_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  const int status = wait_process(spawn_process(argv, {}, dir / "out.txt", dir / "err.txt"), 120.0);
  std::ifstream in(dir / "err.txt");
  std::stringstream s;
  s << in.rdbuf();
  *err = s.str();
  return status;
}

TEST(BagCli, BagWithoutTheTopicsExitsTwoListingWhatItHas) {
  TempDir tmp;
  {
    rosbag::Bag bag;
    bag.open((tmp.path() / "other.bag").string(), rosbag::bagmode::Write);
    std_msgs::String s;
    s.data = "x";
    bag.write("/chatter", ros::Time(5, 0), s);
  }
  std::string err;
  EXPECT_EQ(run({"import", (tmp.path() / "other.bag").string(), "--out", (tmp.path() / "ds").string()}, tmp.path(), &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("no topic /tf (the bag has: /chatter [std_msgs/String])"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "ds/dataset.yaml"));
}

TEST(BagCli, ExportThenImportGivesTheDatasetBack) {
  TempDir tmp;
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = 2.0;
  sim::write_dataset(sim::simulate(scenario, 1), scenario, tmp.path() / "sim");
  std::string err;
  ASSERT_EQ(run({"export", (tmp.path() / "sim").string(), "--bag", (tmp.path() / "sim.bag").string()}, tmp.path(), &err), 0)
      << err;
  ASSERT_EQ(run({"import", (tmp.path() / "sim.bag").string(), "--out", (tmp.path() / "back").string()}, tmp.path(), &err), 0)
      << err;
  const Dataset a = io::load_dataset(tmp.path() / "sim"), b = io::load_dataset(tmp.path() / "back");
  ASSERT_EQ(a.controller_2.size(), b.controller_2.size());
  for (size_t k = 0; k < a.controller_2.size(); ++k) {
    EXPECT_EQ(std::llround(a.controller_2[k].t_s * 1e9), std::llround(b.controller_2[k].t_s * 1e9));
    EXPECT_LT((a.controller_2[k].pose.matrix() - b.controller_2[k].pose.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_EQ(a.images.size(), b.images.size());
}

}  // namespace
}  // namespace camstick::drivers
