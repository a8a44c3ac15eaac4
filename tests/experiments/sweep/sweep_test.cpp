#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <set>
#include <thread>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "experiments/sweep/sweep_definition.h"
#include "experiments/sweep/sweep_metrics.h"
#include "experiments/sweep/sweep_pipeline.h"
#include "experiments/sweep/sweep_points.h"
#include "experiments/sweep/sweep_report.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

extern char** environ;

namespace {
/// camstick under `launcher` (e.g. mpirun and its options; empty: camstick alone), without
/// a shell, output captured as run_camstick does.
camstick::testing::CommandRun run_camstick_under(const std::vector<std::string>& launcher,
                                                 const std::vector<std::string>& arguments) {
  if (launcher.empty()) return camstick::testing::run_camstick(arguments);
  std::vector<std::string> rest(launcher.begin() + 1, launcher.end());
  rest.push_back(CAMSTICK_BINARY);
  rest.insert(rest.end(), arguments.begin(), arguments.end());
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() / ("camstick_mpi_" + std::to_string(::getpid()) + ".log");
  camstick::system::SpawnOptions options;
  options.stdout_file = log;
  options.stderr_to_stdout = true;
  const auto result = camstick::system::run_process(launcher.front(), rest, options);
  camstick::testing::CommandRun r;
  r.exit_code = result.exit_code;
  r.output = camstick::io::read_file(log);
  std::filesystem::remove(log);
  return r;
}
}  // namespace

namespace camstick::experiments::sweep {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/";

/// A quick sweep over the square scenario: 3 s runs, fusion with the true hand-eye.
std::string quick_sweep(const std::string& axes, const std::string& metrics = "[fusion_mm, target_pose_mm]",
                        int seeds = 2, const std::string& extra = "",
                        const std::string& scenario = "paper_square.yaml") {
  return "name: quick\nscenario: " + kScenarios + scenario + "\n" +
         "set: {datasets.count: 1, datasets.durations_s: [3]}\n"
         "seed: 5\nseeds: " +
         std::to_string(seeds) +
         "\npipeline: {vision: oracle, fuse: true, filter: eskf}\n"
         "axes:\n" +
         axes + "metrics: " + metrics + "\n" + extra;
}

std::string write(const testing::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir.path() / name).string();
  io::write_file_atomically(path, text);
  return path;
}

std::string read_error(const std::string& text) {
  const testing::TempDir dir;
  try {
    read_sweep(write(dir, "s.yaml", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepPoints, GridIsTheProductWithTheLastAxisFastest) {
  const testing::TempDir dir;
  const SweepDefinition s =
      read_sweep(write(dir, "s.yaml",
                       quick_sweep("  - {key: rates.tracking_hz, values: [100, 250]}\n"
                                   "  - {key: pipeline.filter, values: [eskf, average, paper-ukf]}\n")));
  const auto points = make_points(s);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[1].values, (std::vector<std::string>{"100", "average"}));
  EXPECT_EQ(points[3].values, (std::vector<std::string>{"250", "eskf"}));
  EXPECT_EQ(points[4].pipeline.filter, "average");
  EXPECT_EQ(point_scenario(s, points[4], 1).rates.tracking_hz, 250.0);
}

TEST(SweepPoints, RangesScaleAndFactorsReachTheScenario) {
  const testing::TempDir dir;
  const SweepDefinition s = read_sweep(write(
      dir, "s.yaml",
      quick_sweep(
          "  - {name: noise, scale: [tracker_noise.translation_sigma_m], log_range: {from: 0.5, to: 2, count: 3}}\n"
          "  - {name: separation_m, keys: [stick.T_S_H1.t.1, stick.T_S_H2.t.1], factors: [0.5, -0.5], "
          "range: {from: 0.4, to: 0.6, count: 2}}\n")));
  const auto points = make_points(s);
  ASSERT_EQ(points.size(), 6u);
  const sim::Scenario last = point_scenario(s, points[5], 1);
  EXPECT_DOUBLE_EQ(last.stick.T_S_H1.translation().y(), 0.3);
  EXPECT_DOUBLE_EQ(last.stick.T_S_H2.translation().y(), -0.3);
  EXPECT_DOUBLE_EQ(last.tracker_noise.params["translation_sigma_m"].as<double>(), 0.002);
  EXPECT_DOUBLE_EQ(point_scenario(s, points[2], 1).tracker_noise.params["translation_sigma_m"].as<double>(), 0.001);
}

TEST(SweepPoints, LatinHypercubeHitsEveryStratumOnceAndRandomIsSeeded) {
  const testing::TempDir dir;
  const std::string axes =
      "  - {key: rates.tracking_hz, range: {from: 100, to: 300, count: 2}}\n"
      "  - {key: rates.camera_hz, range: {from: 5, to: 10, count: 2}}\n";
  const SweepDefinition lhs =
      read_sweep(write(dir, "l.yaml", quick_sweep(axes, "[fusion_mm]", 1, "sampling: {latin_hypercube: 20}\n")));
  const auto points = make_points(lhs);
  ASSERT_EQ(points.size(), 20u);
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis == 0 ? 100 : 5, hi = axis == 0 ? 300 : 10;
    std::set<int> strata;
    for (const SweepPoint& p : points)
      strata.insert(static_cast<int>((std::stod(p.values[axis]) - lo) / (hi - lo) * 20));
    EXPECT_EQ(strata.size(), 20u) << "axis " << axis;
  }
  const SweepDefinition random =
      read_sweep(write(dir, "r.yaml", quick_sweep(axes, "[fusion_mm]", 1, "sampling: {random: 5}\n")));
  EXPECT_EQ(make_points(random)[3].values, make_points(random)[3].values);
  EXPECT_NE(make_points(random)[3].values, make_points(random)[4].values);
}

// One controller alone fuses (nothing can confirm a start, and nothing is asked to): a
// finite error, larger than with both (one controller's noise through the lever arm
// against the average of two), never a made-up zero from no valid pose.
TEST(SweepPipeline, OneControllerFusesAndCostsAccuracy) {
  const testing::TempDir dir;
  const SweepDefinition s = read_sweep(
      write(dir, "c.yaml", quick_sweep("  - {key: pipeline.controllers, values: [1, 2]}\n", "[fusion_mm]", 1)));
  const auto points = make_points(s);
  ASSERT_EQ(points.size(), 2u);
  const double one = find_metric("fusion_mm")->value(run_point(s, points[0], 1));
  const double two = find_metric("fusion_mm")->value(run_point(s, points[1], 1));
  EXPECT_TRUE(std::isfinite(one));
  EXPECT_GT(one, two);
  EXPECT_GT(two, 0.0);
}

TEST(SweepReport, StudentIntervalMatchesTheTable) {
  // Values 1, 2, 3: mean 2, s = 1, t(0.975, 2) = 4.303: half width 4.303 / sqrt(3).
  const Interval i = interval95({1.0, 2.0, 3.0, std::nan("")});
  EXPECT_EQ(i.n, 3);
  EXPECT_EQ(i.missing, 1);
  EXPECT_DOUBLE_EQ(i.mean, 2.0);
  EXPECT_NEAR(i.high - i.mean, 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(student_t95(120), 1.980, 2e-3);
}

TEST(SweepDefinition, BadInputNamesTheKey) {
  EXPECT_THAT(read_error(quick_sweep("  - {key: rates.no_such_rate, values: [1, 2]}\n")),
              HasSubstr("rates.no_such_rate"));
  EXPECT_THAT(read_error(quick_sweep("  - {key: rates.tracking_hz, values: []}\n")), HasSubstr("an empty list"));
  EXPECT_THAT(read_error(quick_sweep("  - {key: rates.tracking_hz, values: [-3]}\n")), HasSubstr("rates.tracking_hz"));
  EXPECT_THAT(read_error(quick_sweep("  - {key: rates.tracking_hz, values: [100]}\n", "[fusion_mmm]")),
              HasSubstr("unknown metric 'fusion_mmm'"));
  EXPECT_THAT(read_error(quick_sweep("  - {key: rates.tracking_hz, values: [100]}\n", "[handeye_joint_mm]")),
              HasSubstr("needs pipeline.calibrate: true"));
  EXPECT_THAT(read_error(quick_sweep("  - {key: pipeline.filter, values: [kalman]}\n")), HasSubstr("pipeline.filter"));
  EXPECT_THAT(
      read_error(quick_sweep("  - {key: rates.tracking_hz, values: [100]}\n", "[fusion_mm]", 2, "extra_key: 1\n")),
      HasSubstr("extra_key"));
}

TEST(SweepRunner, TheOracleTargetErrorIsTheScenariosNoise) {
  // With per-axis translation noise sigma, E|t| = 2 sqrt(2/pi) sigma (a Maxwell norm), with
  // standard deviation 0.673 sigma per image; over the ~23 images x 2 seeds of the run the
  // mean lies within 4 standard errors (0.673 sigma 4 / sqrt(46) = 0.40 sigma) of it.
  const testing::TempDir dir;
  const std::string path = write(dir, "s.yaml",
                                 quick_sweep("  - {key: vision.translation_sigma_m, values: [0.001, 0.004]}\n",
                                             "[target_pose_mm, target_pose_rate]", 2, "", "paper_handeye.yaml"));
  const auto run =
      testing::run_camstick("sweep " + path + " --out " + (dir.path() / "out").string() + " --no-plots --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string csv = io::read_file(dir.path() / "out" / "results.csv");
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "point,seed_index,seed,vision.translation_sigma_m,target_pose_mm,target_pose_rate");
  std::map<std::string, std::vector<double>> by_sigma;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 6u);
    if (std::stod(cells[5]) > 0) by_sigma[cells[3]].push_back(std::stod(cells[4]));
  }
  for (const auto& [sigma_text, values] : by_sigma) {
    const double sigma_mm = std::stod(sigma_text) * 1000.0;
    double mean = 0;
    for (double v : values) mean += v / static_cast<double>(values.size());
    EXPECT_NEAR(mean, 2.0 * std::sqrt(2.0 / M_PI) * sigma_mm, 0.40 * sigma_mm) << sigma_text;
  }
}

struct Outputs {
  std::string csv, json, md;
  bool operator==(const Outputs&) const = default;
};

Outputs outputs(const std::filesystem::path& dir) {
  return {io::read_file(dir / "results.csv"), io::read_file(dir / "results.json"), io::read_file(dir / "summary.md")};
}

const std::string kDeterminismAxes =
    "  - {key: rates.tracking_hz, values: [100, 250]}\n"
    "  - {key: pipeline.filter, values: [eskf, average]}\n";

TEST(SweepRunner, SameBytesForOneTwoJobsAndTwoMpiRanks) {
  const testing::TempDir dir;
  const std::string path = write(dir, "s.yaml", quick_sweep(kDeterminismAxes));
  const auto run = [&](const std::vector<std::string>& launcher, const std::string& name, const std::string& jobs) {
    const auto r = run_camstick_under(
        launcher, {"sweep", path, "--no-plots", "--quiet", "--out", (dir.path() / name).string(), "--jobs", jobs});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return outputs(dir.path() / name);
  };
  const Outputs one = run({}, "one", "1");
  EXPECT_EQ(one, run({}, "two", "2"));
  EXPECT_EQ(one, run({"/usr/bin/mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2"}, "mpi", "1"));
  EXPECT_THAT(one.md, HasSubstr("| 250 | average |"));
  EXPECT_THAT(one.md, HasSubstr("fusion_mm [mm] over pipeline.filter"));
}

TEST(SweepRunner, ResumeAfterLostPointsAndAfterCtrlCGivesTheSameBytes) {
  const testing::TempDir dir;
  const std::string path = write(dir, "s.yaml", quick_sweep(kDeterminismAxes));
  const std::string out = (dir.path() / "out").string();
  const auto first = testing::run_camstick("sweep " + path + " --no-plots --quiet --jobs 2 --out " + out);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const Outputs whole = outputs(out);
  // Points lost (as after a kill): resume recomputes exactly those.
  std::filesystem::remove(dir.path() / "out" / "points" / "point_000001.json");
  std::filesystem::remove(dir.path() / "out" / "points" / "point_000002.json");
  std::filesystem::remove(dir.path() / "out" / "results.csv");
  const auto resumed = testing::run_camstick("sweep " + path + " --no-plots --quiet --resume --out " + out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("(2 computed, 2 resumed)"));
  EXPECT_EQ(outputs(out), whole);

  // Ctrl-C after the first point: exit 130, no outputs; --resume then finishes the run.
  const std::string out2 = (dir.path() / "out2").string();
  std::vector<std::string> args = {CAMSTICK_BINARY, "sweep", path,    "--no-plots", "--quiet",
                                   "--jobs",        "1",     "--out", out2};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!std::filesystem::exists(std::filesystem::path(out2) / "points" / "point_000000.json") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 130) {
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(out2) / "results.csv"));
  } else {
    EXPECT_EQ(WEXITSTATUS(status), 0);  // the machine finished all four points first
  }
  const auto after = testing::run_camstick("sweep " + path + " --no-plots --quiet --resume --out " + out2);
  ASSERT_EQ(after.exit_code, 0) << after.output;
  EXPECT_EQ(outputs(out2), whole);
}

TEST(SweepCommand, BadInputExitsTwoWithOneLine) {
  const testing::TempDir dir;
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {quick_sweep("  - {key: rates.trackng_hz, values: [1]}\n"), "rates.trackng_hz"},
           {quick_sweep("  - {key: rates.tracking_hz, values: []}\n"), "empty list"},
           {quick_sweep("  - {key: rates.tracking_hz, values: [100]}\n", "[no_such_metric]"), "no_such_metric"}}) {
    const auto r =
        testing::run_camstick("sweep " + write(dir, "bad.yaml", text) + " --out " + (dir.path() / "o").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(expected));
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

}  // namespace
}  // namespace camstick::experiments::sweep
