// Never lose data (issue 27): every command that once replaced a user's files and exited 0
// now refuses with exit 2 before any work, and every earlier file is still there, byte for
// byte: an --out that is, holds or lies in an input (by any spelling: relative, through a
// symbolic link, with ".."), a directory of another command's set (a copy of results/), a
// set with a foreign file in it, a single-file output that is a directory or foreign.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "core/io/atomic_file.h"
#include "tests/support/run_camstick.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::CommandRun;
using testing::run_camstick;

/// Every file below `root` with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) files[e.path().lexically_relative(root).string()] = io::read_file(e.path());
  }
  return files;
}

/// paper_square.yaml with one 4 s dataset (about 1000 samples per controller, 30 images).
fs::path short_scenario(const testing::TempDir& dir) {
  std::string s = testing::scenario_text("paper_square.yaml");
  s = testing::replaced(s, "count: 5", "count: 1");
  s = testing::replaced(s, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [4]");
  const fs::path scenario = dir.path() / "scenario.yaml";
  io::write_file_atomically(scenario, s);
  return scenario;
}

fs::path simulate(const testing::TempDir& dir, const std::string& name = "ds") {
  const CommandRun r = run_camstick({"simulate", short_scenario(dir).string(), "--out", (dir.path() / name).string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir.path() / name;
}

/// Runs camstick, expects exit 2 with `message` and `root` unchanged byte for byte.
void expect_refused(const std::vector<std::string>& arguments, const std::string& message, const fs::path& root,
                    const std::optional<fs::path>& working_directory = std::nullopt) {
  const auto before = snapshot(root);
  const CommandRun r = run_camstick(arguments, {}, working_directory);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(message));
  EXPECT_EQ(snapshot(root), before) << "camstick changed files it was refused to replace";
}

TEST(DataLossCli, FuseNeverWritesOverItsDataset) {
  const testing::TempDir dir;
  const fs::path ds = simulate(dir);
  const std::string calib = (ds / "truth/handeye.yaml").string();
  fs::create_directory_symlink(ds, dir.path() / "link");
  expect_refused({"fuse", ds.string(), "--calib", calib, "--out", ds.string()}, "is the input", dir.path());
  expect_refused({"fuse", ".", "--calib", "truth/handeye.yaml", "--out", "."}, "is the input", dir.path(), ds);
  expect_refused({"fuse", ds.string(), "--calib", calib, "--out", (dir.path() / "link").string()}, "is the input",
                 dir.path());
  expect_refused({"fuse", ds.string(), "--calib", calib, "--out", (ds / "tracking").string()},
                 "lies inside the input", dir.path());
  expect_refused({"fuse", ds.string(), "--calib", calib, "--out", (ds / "tracking/../truth").string()},
                 "lies inside the input", dir.path());
  expect_refused({"fuse", ds.string(), "--calib", calib, "--out", dir.path().string()}, "holds the input", dir.path());
  // The dataset's own fused/ is what fuse writes by default.
  const CommandRun ok = run_camstick({"fuse", ds.string(), "--calib", calib});
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(ds / "fused/camera.tum"));
}

TEST(DataLossCli, ExportAndImportNeverWriteOverTheirInput) {
  const testing::TempDir dir;
  const fs::path ds = simulate(dir);
  expect_refused({"export", ds.string(), "--euroc", ds.string()}, "is the input", dir.path());
  expect_refused({"export", ds.string(), "--euroc", (ds / "euroc").string()}, "lies inside the input", dir.path());
  expect_refused({"export", ds.string(), "--tum", (ds / "dataset.yaml").string()}, "lies inside the input",
                 dir.path());
  const fs::path euroc = dir.path() / "euroc";
  ASSERT_EQ(run_camstick({"export", ds.string(), "--euroc", euroc.string()}).exit_code, 0);
  expect_refused({"import", euroc.string(), "--out", euroc.string()}, "is the input", dir.path());
  expect_refused({"import", euroc.string(), "--out", (euroc / "mav0/new").string()}, "lies inside the input",
                 dir.path());
}

// A copy of the repository's results/ (reproduce's set, with sweeps/, ros_live/ and the
// files of regress and tools/reliability.py in it) is nobody else's to replace.
TEST(DataLossCli, NoOtherCommandReplacesACopyOfResults) {
  const testing::TempDir dir;
  const fs::path ds = simulate(dir);
  const fs::path copy = dir.path() / "R";
  fs::copy(fs::path(CAMSTICK_SOURCE_DIR) / "results", copy, fs::copy_options::recursive);
  ASSERT_TRUE(fs::exists(copy / "paper_sim.md"));
  expect_refused({"simulate", short_scenario(dir).string(), "--out", copy.string()},
                 "is the output set of `camstick reproduce`", copy);
  expect_refused({"fuse", ds.string(), "--calib", (ds / "truth/handeye.yaml").string(), "--out", copy.string()},
                 "is the output set of `camstick reproduce`", copy);
  expect_refused({"export", ds.string(), "--euroc", copy.string()}, "is the output set of `camstick reproduce`", copy);
  expect_refused({"simulate", short_scenario(dir).string(), "--out", (copy / "sweeps/fusion").string()},
                 "is the output set of `camstick sweep`", copy);
}

TEST(DataLossCli, SweepRefusesAForeignFileBeforeAnyPoint) {
  const testing::TempDir dir;
  const std::string sweep = (dir.path() / "s.yaml").string();
  io::write_file_atomically(sweep, "name: quick\nscenario: " + std::string(CAMSTICK_SOURCE_DIR) +
                                       "/scenarios/paper_square.yaml\n"
                                       "set: {datasets.count: 1, datasets.durations_s: [2]}\n"
                                       "seed: 5\nseeds: 1\npipeline: {vision: oracle, fuse: true, filter: eskf}\n"
                                       "axes:\n  - {key: rates.tracking_hz, values: [100]}\nmetrics: [fusion_mm]\n");
  const fs::path out = dir.path() / "P";
  const CommandRun first = run_camstick({"sweep", sweep, "--no-plots", "--quiet", "--out", out.string()});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  io::write_file_atomically(out / "thesis.tex", "\\chapter{Results}");
  expect_refused({"sweep", sweep, "--no-plots", "--quiet", "--out", out.string()},
                 "holds thesis.tex, which `camstick sweep` did not write", out);
  // A plain directory: refused before the first point is written into it.
  io::write_file_atomically(dir.path() / "plain/thesis.tex", "\\chapter{Results}");
  expect_refused({"sweep", sweep, "--no-plots", "--quiet", "--out", (dir.path() / "plain").string()},
                 "is not a camstick output set", dir.path() / "plain");
  EXPECT_FALSE(fs::exists(dir.path() / "plain/points"));
  // The sweep's own earlier set is replaced as before.
  fs::remove(out / "thesis.tex");
  const CommandRun again = run_camstick({"sweep", sweep, "--no-plots", "--quiet", "--out", out.string()});
  EXPECT_EQ(again.exit_code, 0) << again.output;
}

// What once failed with exit 1 after the work, or with a raw std::filesystem message, is
// refused first with one line naming the option and the path.
TEST(DataLossCli, SingleFileOutputsAreCheckedBeforeTheWork) {
  const testing::TempDir dir;
  const fs::path ds = simulate(dir);
  fs::create_directories(dir.path() / "existing_dir");
  io::write_file_atomically(dir.path() / "afile", "a file");
  io::write_file_atomically(dir.path() / "notes.tum", "# a user's trajectory\n0 0 0 0 0 0 0 1\n");
  expect_refused({"calibrate", ds.string(), "--out", (dir.path() / "existing_dir").string()},
                 "--out " + (dir.path() / "existing_dir").string() + ": is a directory", dir.path());
  expect_refused({"export", ds.string(), "--tum", (dir.path() / "existing_dir").string()}, "is a directory",
                 dir.path());
  expect_refused({"export", ds.string(), "--tum", (dir.path() / "notes.tum").string()},
                 "exists and was not written by `camstick export`", dir.path());
  expect_refused({"fuse", ds.string(), "--calib", (ds / "truth/handeye.yaml").string(), "--out",
                  (dir.path() / "afile/sub").string()},
                 "afile is a file, not a directory", dir.path());
  expect_refused({"simulate", short_scenario(dir).string(), "--out", (dir.path() / "afile/sub").string()},
                 "afile is a file, not a directory", dir.path());
  // export's own TUM file is replaced.
  const std::string gt = (dir.path() / "gt.tum").string();
  ASSERT_EQ(run_camstick({"export", ds.string(), "--tum", gt}).exit_code, 0);
  EXPECT_THAT(io::read_file(gt), HasSubstr("# written by camstick export (commit "));
  EXPECT_EQ(run_camstick({"export", ds.string(), "--tum", gt}).exit_code, 0);
}

TEST(DataLossCli, AForeignFileInADatasetSubdirectoryIsKept) {
  const testing::TempDir dir;
  const fs::path ds = simulate(dir);
  io::write_file_atomically(ds / "fused/my_notes.txt", "notes");
  expect_refused({"fuse", ds.string(), "--calib", (ds / "truth/handeye.yaml").string()},
                 "is not a camstick output set (no manifest.json; it holds my_notes.txt)", dir.path());
  // And the dataset as a whole is no longer simulate's alone to replace.
  expect_refused({"simulate", short_scenario(dir).string(), "--out", ds.string()}, "holds fused/my_notes.txt",
                 dir.path());
}

}  // namespace
}  // namespace camstick
