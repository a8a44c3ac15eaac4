// `camstick import` / `camstick export` on rosbags, run as users run them: a bag without
// the expected topics exits 2 with one line listing what it has; NaN samples are refused
// and counted; export then import gives
// the dataset back; a bag recorded as vive_ros publishes evaluates like the dataset it
// came from.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/dataset.h"
#include "core/io/dataset_io.h"
#include "drivers/live/process.h"
#include "drivers/ros1/conversions.h"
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
  EXPECT_EQ(
      run({"import", (tmp.path() / "other.bag").string(), "--out", (tmp.path() / "ds").string()}, tmp.path(), &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("no topic /tf (the bag has: /chatter [std_msgs/String])"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "ds/dataset.yaml"));
}

// A driver that lost tracking publishes NaN: the import refuses those samples, says how
// many on stderr, and writes only finite poses.
TEST(BagCli, NanSamplesAreRefusedCountedAndNeverWritten) {
  TempDir tmp;
  {
    rosbag::Bag bag((tmp.path() / "lost.bag").string(), rosbag::bagmode::Write);
    for (int i = 0; i < 10; ++i) {
      tf2_msgs::TFMessage tf;
      for (int k = 1; k <= 2; ++k) {
        auto t = transform_stamped_msg(Pose::Identity(), 0.004 * i, 1700000000LL * 1000000000LL, "world",
                                       "controller_" + std::to_string(k));
        if (k == 1 && (i == 3 || i == 4)) t.transform.translation.x = std::nan("");
        if (k == 2 && i == 6) t.transform.rotation.w = 0.5;  // a quaternion that is no rotation
        tf.transforms.push_back(t);
      }
      bag.write("/tf", stamp_at(0.004 * i, 1700000000LL * 1000000000LL), tf);
    }
  }
  std::string err;
  const std::vector<std::string> args = {"import", (tmp.path() / "lost.bag").string(), "--out",
                                         (tmp.path() / "ds").string()};
  ASSERT_EQ(run(args, tmp.path(), &err), 0) << err;
  EXPECT_NE(err.find("lost.bag: 3 samples refused for their values: /tf world -> controller_1: non-finite translation "
                     "2; /tf world -> controller_2: quaternion norm not 1 (beyond 1e-3) 1"),
            std::string::npos)
      << err;
  const std::string c1 = io::read_file(tmp.path() / "ds/tracking/controller_1.tum");
  EXPECT_EQ(c1.find("nan"), std::string::npos);
  const Dataset d = io::load_dataset(tmp.path() / "ds");
  EXPECT_EQ(d.controller_1.size(), 8u);
  EXPECT_EQ(d.controller_2.size(), 9u);
}

TEST(BagCli, ExportThenImportGivesTheDatasetBack) {
  TempDir tmp;
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = 2.0;
  sim::write_dataset(sim::simulate(scenario, 1), scenario, tmp.path() / "sim");
  std::string err;
  ASSERT_EQ(
      run({"export", (tmp.path() / "sim").string(), "--bag", (tmp.path() / "sim.bag").string()}, tmp.path(), &err), 0)
      << err;
  ASSERT_EQ(
      run({"import", (tmp.path() / "sim.bag").string(), "--out", (tmp.path() / "back").string()}, tmp.path(), &err), 0)
      << err;
  const Dataset a = io::load_dataset(tmp.path() / "sim"), b = io::load_dataset(tmp.path() / "back");
  ASSERT_EQ(a.controller_2.size(), b.controller_2.size());
  for (size_t k = 0; k < a.controller_2.size(); ++k) {
    EXPECT_EQ(std::llround(a.controller_2[k].t_s * 1e9), std::llround(b.controller_2[k].t_s * 1e9));
    EXPECT_LT((a.controller_2[k].pose.matrix() - b.controller_2[k].pose.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_EQ(a.images.size(), b.images.size());
}

// A recording as a ROS workstation makes it (`rosbag record /tf /camera/camera_info` with
// vive_ros: one TFMessage per controller sample at wall-clock stamps near 1.7e9 s, no
// camstick metadata): import, then evaluate, gives the numbers evaluate gives on the
// simulated dataset the samples came from (same samples, times shifted by the whole-second
// origin, stamps exact to the ns: the rigidity and camera agreement agree to 1e-6 mm).
TEST(BagCli, EvaluateRunsOnABagRecordedAsViveRosPublishes) {
  TempDir tmp;
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = 6.0;
  const sim::SimulatedDataset simulated = sim::simulate(scenario, 1);
  sim::write_dataset(simulated, scenario, tmp.path() / "sim");
  const std::int64_t origin_ns = 1700000000LL * 1000000000LL;
  {
    rosbag::Bag bag((tmp.path() / "recording.bag").string(), rosbag::bagmode::Write);
    for (const PoseSample& sample : simulated.measured.pose_stream()) {
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(transform_stamped_msg(sample.T_W_H, sample.t_s, origin_ns, "world",
                                                    sample.device == 1 ? "controller_1" : "controller_2"));
      bag.write("/tf", stamp_at(sample.t_s, origin_ns), tf);
    }
    for (const ImageStamp& image : simulated.measured.images) {
      sensor_msgs::CameraInfo info;
      info.header.stamp = stamp_at(image.t_s, origin_ns);
      bag.write("/camera/camera_info", info.header.stamp, info);
    }
  }
  std::string err;
  ASSERT_EQ(
      run({"import", (tmp.path() / "recording.bag").string(), "--out", (tmp.path() / "ds").string()}, tmp.path(), &err),
      0)
      << err;
  const std::string calibration = (tmp.path() / "sim/truth/handeye.yaml").string();
  for (const char* name : {"sim", "ds"}) {
    ASSERT_EQ(run({"evaluate", (tmp.path() / name).string(), "--calib", calibration, "--no-figures"}, tmp.path(), &err),
              0)
        << name << ": " << err;
  }
  const auto json = [&](const char* name) {
    return nlohmann::json::parse(io::read_file(tmp.path() / name / "evaluation" / "evaluation.json"));
  };
  const nlohmann::json a = json("sim"), b = json("ds");
  for (const char* key : {"mean_mm", "std_mm", "max_dev_mm"}) {
    EXPECT_NEAR(a.at("rigidity").at("distance").at(key).get<double>(),
                b.at("rigidity").at("distance").at(key).get<double>(), 1e-6)
        << key;
  }
  EXPECT_NEAR(a.at("camera_agreement").at("translation").at("mean_mm").get<double>(),
              b.at("camera_agreement").at("translation").at("mean_mm").get<double>(), 1e-6);
  EXPECT_GT(b.at("rigidity").at("distance").at("std_mm").get<double>(), 0.0);
  EXPECT_TRUE(a.contains("truth"));   // the simulated dataset carries its truth
  EXPECT_FALSE(b.contains("truth"));  // a recording has none
}

TEST(BagCli, TheVivePresetAndTwoSerialsNameVivesFrames) {
  // vive_ros: world_vive -> "controller_" + the serial with '-' as '_', the preset table
  // the ROS 2 import shares (drivers/tf/tracker_presets.h).
  TempDir tmp;
  const std::int64_t origin_ns = 1700000000LL * 1000000000LL;
  {
    rosbag::Bag bag((tmp.path() / "vive.bag").string(), rosbag::bagmode::Write);
    for (int i = 0; i < 100; ++i) {
      Pose T = Pose::Identity();
      T.translation() = Eigen::Vector3d(0.01 * i, 0.5, 1.0);
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(transform_stamped_msg(T, 0.004 * i, origin_ns, "world_vive",
                                                    i % 2 ? "controller_LHR_5D6E7F80" : "controller_LHR_1F2A3B4C"));
      bag.write("/tf", stamp_at(0.004 * i, origin_ns), tf);
    }
  }
  std::string err;
  ASSERT_EQ(run({"import", (tmp.path() / "vive.bag").string(), "--out", (tmp.path() / "ds").string(), "--preset",
                 "vive_ros", "--trackers", "LHR-1F2A3B4C,LHR-5D6E7F80"},
                tmp.path(), &err),
            0)
      << err;
  const Dataset d = io::load_dataset(tmp.path() / "ds");
  ASSERT_EQ(d.controller_1.size(), 50u);
  ASSERT_EQ(d.controller_2.size(), 50u);
  EXPECT_NEAR(d.controller_2[0].pose.translation().x(), 0.01, 1e-12);
  // Without the serials the preset says what it needs.
  EXPECT_EQ(run({"import", (tmp.path() / "vive.bag").string(), "--out", (tmp.path() / "ds2").string(), "--preset",
                 "vive_ros"},
                tmp.path(), &err),
            2);
  EXPECT_NE(err.find("--preset vive_ros needs --trackers SERIAL1,SERIAL2"), std::string::npos) << err;
}

// export --bag writes a temporary beside the bag and renames it when whole: an export that
// fails half-way (an image that is not a PNG) exits 2, leaves the earlier bag as it was
// and no temporary.
TEST(BagCli, AFailedExportLeavesTheEarlierBagAndNoTemporary) {
  TempDir tmp;
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = 2.0;
  sim::write_dataset(sim::simulate(scenario, 1), scenario, tmp.path() / "sim");
  std::string err;
  const std::string bag = (tmp.path() / "out.bag").string();
  ASSERT_EQ(run({"export", (tmp.path() / "sim").string(), "--bag", bag}, tmp.path(), &err), 0) << err;
  const std::string before = io::read_file(bag);
  const Dataset d = io::load_dataset(tmp.path() / "sim");
  io::write_file_atomically(tmp.path() / "sim" / "images" / d.images[3].file, "not a png");
  EXPECT_EQ(run({"export", (tmp.path() / "sim").string(), "--bag", bag}, tmp.path(), &err), 2);
  EXPECT_NE(err.find(d.images[3].file + ": cannot read as an image"), std::string::npos) << err;
  EXPECT_EQ(io::read_file(bag), before);
  for (const auto& entry : std::filesystem::directory_iterator(tmp.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace camstick::drivers
