// The HIL's steps that no middleware is part of (drivers/hil/hil_steps.h), each on its own,
// without a ROS master: what a HIL over another middleware reuses.
#include "drivers/hil/hil_steps.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/support/temp_dir.h"

namespace camstick::drivers::hil {
namespace {

using ::testing::HasSubstr;

HilOptions short_run(const std::filesystem::path& out) {
  HilOptions o;
  o.scenario = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml";
  o.duration_s = 4.0;
  o.out_dir = out;
  o.plot = false;
  return o;
}

TEST(HilSteps, ValidateNamesTheOptionOutOfRange) {
  HilOptions o = short_run("/tmp/x");
  o.duration_s = 0.5;
  EXPECT_THROW(validate(o), InputError);
  o = short_run("/tmp/x");
  o.filter = "kalman";
  EXPECT_THROW(validate(o), InputError);
  o = short_run("");
  EXPECT_THROW(validate(o), InputError);
}

TEST(HilSteps, InjectPlaysTheOutageAndTheFaults) {
  HilOptions o = short_run("/tmp/x");
  o.faults = {"dropout:1:1.0:1.5"};
  const SimulatedRun run = simulate(o);
  const PlayedInput in = inject(o, run);
  EXPECT_GT(in.injected.at("outage_controller_2"), 0);
  EXPECT_GT(in.injected.at("outage_both"), 0);
  EXPECT_GT(in.injected.at("dropout"), 0);
  EXPECT_TRUE(in.dataset_like);
  for (const PoseSample& s : in.stream) {
    EXPECT_FALSE(s.device == 1 && s.t_s >= 1.0 && s.t_s < 1.5) << s.t_s;
    EXPECT_FALSE(s.device == 2 && s.t_s >= in.outage.a0 && s.t_s < in.outage.a1) << s.t_s;
  }
  EXPECT_TRUE(in.imu.empty());  // eskf takes no IMU samples
  std::vector<PoseSample> stream = in.stream;
  EXPECT_THAT(
      [&] {
        try {
          inject_fault(stream, "jump:1:2", 1);
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("expected jump:DEVICE:T0_S:T1_S:DX_M"));
  EXPECT_THROW(inject_fault(stream, "melt:1:0.5", 1), InputError);
  EXPECT_EQ(inject_fault(stream, "reorder:2:0", 1).second, 0);
}

TEST(HilSteps, ThePlayOrderIsTheCausalRule) {
  PlayedInput in;
  for (int k = 0; k < 4; ++k) in.stream.push_back({1.0 * k, 1, Pose::Identity(), std::nullopt, true});
  in.images = {{0.5, "a.png"}, {2.0, "b.png"}};
  using Kind = PlayEvent::Kind;
  const std::vector<PlayEvent> events = play_order(in);
  std::vector<Kind> kinds;
  for (const PlayEvent& e : events) kinds.push_back(e.kind);
  // The image at 2.0 goes after the sample at 2.0 and before the one at 3.0.
  EXPECT_EQ(kinds, (std::vector<Kind>{Kind::kSample, Kind::kImage, Kind::kSample, Kind::kSample, Kind::kImage,
                                      Kind::kSample}));
}

TEST(HilSteps, TheNodesConfigurationIsWrittenAsTheNodeReadsIt) {
  const testing::TempDir dir;
  HilOptions o = short_run(dir.path());
  o.filter = "imu-eskf";
  const SimulatedRun run = simulate(o);
  const PlayedInput in = inject(o, run);
  ASSERT_FALSE(in.imu.empty());
  const NodeConfig config = node_config(o, run, in, dir.path() / "handeye.yaml", dir.path() / "node");
  write_node_inputs(dir.path(), run, config);
  const NodeConfig read = NodeConfig::load((dir.path() / "node.yaml").string(), YAML::Node(), "");
  EXPECT_EQ(read.filter, "imu-eskf");
  EXPECT_EQ(read.imu_topics[0], "/controller_1/imu");
  EXPECT_EQ(read.merge_max_wait_s, o.merge_max_wait_s);
  EXPECT_EQ(read.fusion.history_size, config.default_history_size());
  EXPECT_EQ(read.fusion.timeout_s, run.fusion.timeout_s);
  EXPECT_TRUE(std::filesystem::exists(read.calibration));
}

TEST(HilSteps, TheVerdictFailsOnEveryBrokenCheck) {
  HilOptions o = short_run("/tmp/x");
  HilReport ok;
  ok.invalid_after_s = 0.1;
  ok.recovery_after_s = 0.01;
  verdict(o, ok);
  EXPECT_TRUE(ok.passed) << ::testing::PrintToString(ok.failures);
  HilReport bad = ok;
  bad.failures.clear();
  bad.equality_max_translation_m = 1e-6;
  bad.dropped = 3;
  verdict(o, bad);
  EXPECT_FALSE(bad.passed);
  EXPECT_EQ(bad.failures.size(), 2u);
}

}  // namespace
}  // namespace camstick::drivers::hil
