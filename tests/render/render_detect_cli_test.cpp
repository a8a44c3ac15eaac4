// camstick render and camstick detect as a user runs them on a simulated dataset: the
// rendered images give T_C_B close to the truth, with covariances and counts; and the
// bad inputs the issue names fail with one clear line and exit code 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/run_camstick.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>

#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/tum.h"
#include "core/io/yaml_map.h"
#include "core/vision/target_yaml.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;

using testing::CommandRun;

CommandRun run(const std::string& arguments) { return testing::run_camstick(arguments); }

/// paper_handeye_rendered.yaml, one 3 s dataset, at half the camera's resolution (the
/// paper's lens on a 800 x 600 sensor) so that the test stays fast.
std::string short_scenario() {
  using testing::replaced;
  std::string s = testing::scenario_text("paper_handeye_rendered.yaml");
  s = replaced(s, "count: 5", "count: 1");
  s = replaced(s, "durations_s: [140]", "durations_s: [3]");
  s = replaced(s, "width_px: 1600", "width_px: 800");
  s = replaced(s, "height_px: 1200", "height_px: 600");
  s = replaced(s, "fx_px: 655.6", "fx_px: 327.8");
  s = replaced(s, "fy_px: 655.6", "fy_px: 327.8");
  s = replaced(s, "cx_px: 799.5", "cx_px: 399.5");
  s = replaced(s, "cy_px: 599.5", "cy_px: 299.5");
  return s;
}

std::filesystem::path simulate(const testing::TempDir& dir, const std::string& scenario_text) {
  const auto scenario = dir.path() / "scenario.yaml";
  io::write_file_atomically(scenario, scenario_text);
  const CommandRun r = run("simulate " + scenario.string() + " --out " + (dir.path() / "d").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir.path() / "d";
}

TEST(RenderDetectCli, RenderedDatasetGivesTargetPosesNearTheTruth) {
  const testing::TempDir dir;
  const auto dataset = simulate(dir, short_scenario());
  const CommandRun rendered = run("render " + dataset.string() + " --quiet");
  ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
  const CommandRun detected = run("detect " + dataset.string());
  ASSERT_EQ(detected.exit_code, 0) << detected.output;

  const Dataset d = io::load_dataset(dataset);
  ASSERT_TRUE(d.truth);
  ASSERT_EQ(d.target_in_camera.size(), d.images.size()) << "every image of this motion shows the target";
  // At the paper's resolution V1 finds the pose to 0.03-0.06 mm / 0.02 deg at 0.4-0.8 m
  // (corners to ~0.04 px); half the resolution doubles the pixel, so 0.5 mm and 0.1 deg
  // on the mean leave a margin of four.
  double sum_m = 0.0, sum_rad = 0.0;
  for (size_t i = 0; i < d.images.size(); ++i) {
    const Pose T_C_B_true = d.truth->camera_at_images[i].pose.inverse() * d.truth->T_W_B;
    const PoseError e = pose_error(T_C_B_true, d.target_in_camera[i].pose);
    sum_m += e.translation_m;
    sum_rad += e.rotation_rad;
  }
  EXPECT_LT(sum_m / d.images.size(), 5e-4);
  EXPECT_LT(sum_rad / d.images.size(), 0.1 * M_PI / 180.0);

  const std::string covariances = io::read_file(dataset / "vision/target_in_camera_covariance.csv");
  EXPECT_EQ(std::count(covariances.begin(), covariances.end(), '\n'), static_cast<long>(d.images.size()) + 1);
  EXPECT_THAT(io::read_file(dataset / "vision/detection.yaml"),
              HasSubstr("detected: " + std::to_string(d.images.size())));

  // The refinement writes a target file that reads back (its accuracy is the business of
  // core/vision's tests: 3 s of this motion hardly changes the view, too little to
  // improve on an exact drawing).
  const CommandRun refined_run = run("detect " + dataset.string() + " --refine-target");
  ASSERT_EQ(refined_run.exit_code, 0) << refined_run.output;
  EXPECT_THAT(refined_run.output, HasSubstr("target refined over 23 images"));
  const vision::TargetModel refined =
      vision::read_target(io::YamlMap::load_file((dataset / "vision/target_refined.yaml").string()));
  EXPECT_EQ(refined.markers.size(), 3u);
}

TEST(RenderDetectCli, ImagesAreIdenticalWhateverTheRasteriserThreadCount) {
  // llvmpipe splits a frame into tiles over LP_NUM_THREADS threads; the sensor noise is a
  // hash of pixel and seed, so the PNGs must not depend on the split.
  const testing::TempDir dir;
  const auto one = simulate(dir, short_scenario());
  const auto two = dir.path() / "copy";
  std::filesystem::copy(one, two, std::filesystem::copy_options::recursive);
  for (const auto& [threads, dataset] : {std::pair{1, one}, std::pair{2, two}}) {
    const CommandRun rendered = testing::run_camstick({"render", dataset.string(), "--quiet", "--limit", "3"},
                                                      {"LP_NUM_THREADS=" + std::to_string(threads)});
    ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
  }
  for (const char* file : {"000000.png", "000001.png", "000002.png"}) {
    EXPECT_EQ(io::read_file(one / "images" / file), io::read_file(two / "images" / file)) << file;
  }
}

TEST(RenderDetectCli, TargetNeverInViewIsAnInputError) {
  // The square of paper_square.yaml, its camera looking sideways, with the target 3 m
  // under the tank's floor: no image can show it.
  const testing::TempDir dir;
  std::string s = testing::scenario_text("paper_square.yaml");
  s = testing::replaced(s, "count: 5", "count: 1");
  s = testing::replaced(s, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [3]");
  s = testing::replaced(s, "T_W_B: {t: [-1.1, -0.5, 0.0]", "T_W_B: {t: [-1.1, -0.5, -3.0]");
  const auto dataset = simulate(dir, s);
  const CommandRun r = run("render " + dataset.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(scenario 'paper_square'): the target (T_W_B) is in view in none of the 23 images"));
}

TEST(RenderDetectCli, UnknownDictionaryIsAnInputErrorNamingTheKey) {
  // The embedded target section is validated when the dataset is written (issue 12), so
  // `simulate` already refuses it, naming the scenario's line and key.
  const testing::TempDir dir;
  const auto scenario = dir.path() / "scenario.yaml";
  io::write_file_atomically(scenario,
                            testing::replaced(short_scenario(), "dictionary: DICT_4X4_50", "dictionary: DICT_4X4_51"));
  const CommandRun r = run("simulate " + scenario.string() + " --out " + (dir.path() / "d").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("key 'target.dictionary'"));
  EXPECT_THAT(r.output, HasSubstr("unknown ArUco dictionary 'DICT_4X4_51' (expected one of DICT_4X4_50"));
}

TEST(RenderDetectCli, IntrinsicsThatDoNotFitTheImageSizeAreInputErrors) {
  const testing::TempDir dir;
  // Images of one size, intrinsics of another: detect names the image and both sizes.
  const auto dataset = simulate(dir, short_scenario());
  ASSERT_EQ(run("render " + dataset.string() + " --quiet --limit 2").exit_code, 0);
  const auto yaml = dataset / "dataset.yaml";
  io::write_file_atomically(yaml, testing::replaced(io::read_file(yaml), "width_px: 800", "width_px: 1024"));
  const CommandRun r = run("detect " + dataset.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("000000.png: image is 800 x 600 px but the camera intrinsics are for 1024 x 600 px"));
  // A principal point outside the image is refused when the scenario is read.
  const auto scenario = dir.path() / "outside.yaml";
  io::write_file_atomically(scenario, testing::replaced(short_scenario(), "cx_px: 399.5", "cx_px: 1399.5"));
  const CommandRun bad = run("simulate " + scenario.string() + " --out " + (dir.path() / "e").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("cx_px is 1399.5 (expected inside the image width [0, 800])"));
}

}  // namespace
}  // namespace camstick
