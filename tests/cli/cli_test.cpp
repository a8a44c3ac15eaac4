// The camstick program as a user meets it: exit codes, one-line errors, --help.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/run_camstick.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "core/io/atomic_file.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;

using testing::CommandRun;

CommandRun run(const std::string& arguments) { return testing::run_camstick(arguments); }

TEST(Cli, EverySubcommandHasHelp) {
  const CommandRun top = run("--help");
  EXPECT_EQ(top.exit_code, 0);
  for (const char* sub : {"simulate", "reproduce"}) {
    EXPECT_THAT(top.output, HasSubstr(sub));
    const CommandRun help = run(std::string(sub) + " --help");
    EXPECT_EQ(help.exit_code, 0) << sub;
    EXPECT_THAT(help.output, HasSubstr("Usage")) << sub;
  }
}

TEST(Cli, BadScenarioExitsTwoWithOneLineNamingFileLineAndKey) {
  testing::TempDir dir;
  const auto scenario = dir.path() / "bad.yaml";
  io::write_file_atomically(scenario, testing::replaced(testing::scenario_text("paper_square.yaml"),
                                                        "camera_hz: 7.7", "camera_hz: -7.7"));
  const CommandRun r = run("simulate " + scenario.string() + " --out " + (dir.path() / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, ::testing::MatchesRegex("camstick: error: .*bad\\.yaml:[0-9]+: key 'rates\\.camera_hz' is "
                                                "-7\\.7 \\(expected in \\[0\\.01, 1000\\]\\)\n"));
}

TEST(Cli, MissingFileAndUnknownOptionExitTwo) {
  const CommandRun missing = run("simulate /nonexistent.yaml --out /tmp/x");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("/nonexistent.yaml: cannot open"));
  EXPECT_EQ(run("simulate --bogus").exit_code, 2);
  EXPECT_EQ(run("reproduce --only E99 --out /tmp/camstick_cli_test_unused").exit_code, 2);
  EXPECT_EQ(run("reproduce --skip E99 --out /tmp/camstick_cli_test_unused").exit_code, 2);
}

// A command line CLI11 refuses gets the one-line form of every other bad input.
TEST(Cli, BadCommandLineIsOneLine) {
  for (const char* arguments : {"simulate --bogus", "reproduce --only E1 --skip E2 --out /tmp/camstick_cli_test_unused",
                                ""}) {
    const CommandRun r = run(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments;
    EXPECT_THAT(r.output, ::testing::MatchesRegex("camstick: error: [^\n]+ \\(see --help\\)\n")) << arguments;
  }
}

TEST(Cli, SimulateWritesTheDatasetDirectory) {
  testing::TempDir dir;
  const auto scenario = dir.path() / "short.yaml";
  io::write_file_atomically(scenario, testing::replaced(testing::scenario_text("paper_handeye.yaml"),
                                                        "durations_s: [140]", "durations_s: [2]"));
  const CommandRun r = run("simulate " + scenario.string() + " --out " + (dir.path() / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Five datasets of 2 s: 501 samples per controller each.
  EXPECT_THAT(r.output, HasSubstr("dataset 5 ->"));
  EXPECT_THAT(r.output, HasSubstr("501 + 501 controller samples"));
  for (const char* file : {"dataset.yaml", "tracking/controller_1.tum", "tracking/controller_2.tum",
                           "vision/target_in_camera.tum", "images/images.csv", "truth/camera.tum",
                           "truth/handeye.yaml", "truth/target.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out/dataset_3" / file)) << file;
  }
}

}  // namespace
}  // namespace camstick
