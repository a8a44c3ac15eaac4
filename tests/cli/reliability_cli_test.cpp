// The command line under hostile paths and Ctrl-C (issue 12): `reproduce --out` on a path
// full of shell syntax runs nothing but camstick; SIGINT at any point leaves the complete
// earlier output set or the complete new one, no temporary file, and exit 130.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/io/file_hash.h"
#include "core/io/output_set.h"
#include "core/system/spawn.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// The command of the complete set in `dir`, after checking that every listed file
/// exists with its hash and that nothing else is there (but the files it kept, listed as
/// such); "" (with a failure) otherwise.
std::string complete_set_command(const fs::path& dir) {
  const auto manifest = nlohmann::json::parse(io::read_file(dir / io::kManifestFile));
  std::set<std::string> listed = {io::kManifestFile};
  for (const auto& f : manifest["outputs"]) {
    const std::string path = f["path"];
    listed.insert(path);
    EXPECT_EQ(io::sha256_file_hex(dir / path), f["sha256"]) << path << " is not the file of its set";
  }
  // Files an update carried without owning them (another command's set) are listed too.
  if (manifest.contains("kept")) {
    for (const auto& f : manifest["kept"]) listed.insert(f.get<std::string>());
  }
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) {
      EXPECT_TRUE(listed.count(e.path().lexically_relative(dir).string())) << e.path();
    }
  }
  return manifest["command"];
}

/// Every temporary a run could leave: hidden siblings (.NAME.tmp.PID) and *.tmp.* files.
std::vector<std::string> temporaries(const fs::path& root) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) found.push_back(e.path().string());
  }
  return found;
}

struct Interrupted {
  int exit_code = -1, term_signal = 0;
  std::string output;
};

/// Waits until `pid` catches SIGINT (bit SIGINT-1 of SigCgt in /proc/PID/status): a signal
/// before main() installs the handler kills at once, before anything is written, and would
/// test nothing (start-up takes seconds on a loaded machine).
void wait_for_handler(int pid) {
  for (int i = 0; i < 6000; ++i) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    if (!status) return;
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("SigCgt:", 0) == 0 && (std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1)) & 1) return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

/// Starts camstick, sends SIGINT `delay` after its handler is installed, waits.
Interrupted interrupt_after(const std::vector<std::string>& arguments, std::chrono::milliseconds delay,
                            const fs::path& log) {
  system::SpawnOptions options;
  options.stdout_file = log;
  options.stderr_to_stdout = true;
  const int pid = system::start_process(CAMSTICK_BINARY, arguments, options);
  wait_for_handler(pid);
  std::this_thread::sleep_for(delay);
  ::kill(pid, SIGINT);
  const system::SpawnResult r = system::wait_process(pid, options);
  return {r.exit_code, r.term_signal, io::read_file(log)};
}

TEST(ReliabilityCli, ReproduceOutPathWithShellSyntaxRunsNothingElse) {
  const testing::TempDir dir;
  const fs::path marker = dir.path() / "PWNED";
  const fs::path out = dir.path() / ("it's; touch PWNED; $(touch " + marker.string() + ") 'x y");
  const testing::CommandRun r = testing::run_camstick(
      {"reproduce", "--out", out.string(), "--only", "E1", "--max-duration", "3", "--max-datasets", "1", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "paper_sim.md"));
  EXPECT_TRUE(fs::exists(out / "e1_tracking_dataset1.png")) << "the figure was drawn through the spawned interpreter";
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_FALSE(fs::exists(dir.path() / "it's; touch PWNED"));
  for (const auto& e : fs::recursive_directory_iterator(dir.path())) EXPECT_NE(e.path().filename(), "PWNED");
  EXPECT_THAT(complete_set_command(out), HasSubstr("reproduce --out"));
  EXPECT_TRUE(temporaries(dir.path()).empty());
}

TEST(ReliabilityCli, SigintDuringFuseLeavesTheOldOrTheNewSetAndNoTemporary) {
  const testing::TempDir dir;
  const std::string ds = (dir.path() / "ds").string();
  const std::string out = (dir.path() / "fused").string();
  const testing::CommandRun sim = testing::run_camstick(
      {"simulate", std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml", "--out", ds, "--dataset", "1"});
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const std::vector<std::string> old_run = {"fuse", ds, "--calib", ds + "/truth/handeye.yaml", "--out", out};
  ASSERT_EQ(testing::run_camstick(old_run).exit_code, 0);
  const std::string old_command = complete_set_command(out);
  std::vector<std::string> new_run = old_run;
  new_run.push_back("--smooth");
  int interrupted = 0;
  for (int delay_ms : {0, 100, 300, 600, 1000, 1500, 2500}) {
    const Interrupted r = interrupt_after(new_run, std::chrono::milliseconds(delay_ms), dir.path() / "log.txt");
    const bool finished = r.exit_code == 0;
    // Before main() installs the handler, SIGINT kills at once: nothing was written yet.
    const bool early = r.term_signal == SIGINT;
    EXPECT_TRUE(finished || early || r.exit_code == 130) << delay_ms << " ms: " << r.output;
    if (r.exit_code == 130) {
      ++interrupted;
      EXPECT_THAT(r.output, HasSubstr("camstick: interrupted by SIGINT; stopped, no partial output left\n"));
    }
    const std::string command = complete_set_command(out);
    EXPECT_TRUE(command == old_command || (finished && command.find("--smooth") != std::string::npos)) << command;
    EXPECT_THAT(temporaries(dir.path()), ::testing::IsEmpty()) << delay_ms << " ms";
    fs::remove(dir.path() / "log.txt");
    if (finished) {
      // Back to the old set for the next point.
      ASSERT_EQ(testing::run_camstick(old_run).exit_code, 0);
    }
  }
  EXPECT_GT(interrupted, 0) << "no SIGINT arrived while fuse was working: the test did not test";
}

TEST(ReliabilityCli, SigintDuringReproduceLeavesTheOldOrTheNewReportAndNoTemporary) {
  const testing::TempDir dir;
  const fs::path out = dir.path() / "results";
  {
    // Another command's set inside the results directory: carried, never touched.
    io::OutputSet other(out / "sweeps/other", "camstick sweep other.yaml");
    other.write("other.md", "another command's file");
    other.commit();
  }
  const std::vector<std::string> run = {"reproduce",      "--out", out.string(),     "--only", "E1",
                                        "--max-duration", "60",    "--max-datasets", "1",      "--quiet"};
  int interrupted = 0;
  for (int delay_ms : {300, 1000, 2500}) {
    const Interrupted r = interrupt_after(run, std::chrono::milliseconds(delay_ms), dir.path() / "log.txt");
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 130) << delay_ms << " ms: " << r.output;
    interrupted += r.exit_code == 130 ? 1 : 0;
    if (r.exit_code == 130) {
      EXPECT_THAT(r.output, HasSubstr("camstick: interrupted by SIGINT; stopped, no partial output left\n"));
      EXPECT_THAT(r.output, ::testing::Not(HasSubstr("Traceback")));  // the plot child did not see the signal
    }
    if (fs::exists(out / io::kManifestFile)) complete_set_command(out);
    else EXPECT_FALSE(fs::exists(out / "paper_sim.md"));  // never a report without its set
    EXPECT_EQ(io::read_file(out / "sweeps/other/other.md"), "another command's file");
    EXPECT_THAT(temporaries(dir.path()), ::testing::IsEmpty()) << delay_ms << " ms";
    fs::remove(dir.path() / "log.txt");
  }
  EXPECT_GT(interrupted, 0);
}

TEST(ReliabilityCli, ReproduceOnlyUpdatesItsSectionAndKeepsTheOthers) {
  const testing::TempDir dir;
  const fs::path out = dir.path() / "results";
  const std::vector<std::string> common = {"--out",          out.string(), "--max-duration", "30",
                                           "--max-datasets", "1",          "--quiet",        "--no-figures"};
  std::vector<std::string> first = {"reproduce", "--only", "E1,E3"};
  first.insert(first.end(), common.begin(), common.end());
  ASSERT_EQ(testing::run_camstick(first).exit_code, 0);
  const std::string before = io::read_file(out / "paper_sim.md");
  std::vector<std::string> second = {"reproduce", "--only", "E1"};
  second.insert(second.end(), common.begin(), common.end());
  const testing::CommandRun r = testing::run_camstick(second);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string after = io::read_file(out / "paper_sim.md");
  const auto e3 = [](const std::string& md) { return md.substr(md.find("\n## E3: ")); };
  ASSERT_NE(before.find("\n## E3: "), std::string::npos);
  ASSERT_NE(after.find("\n## E3: "), std::string::npos) << "E3's section was dropped";
  EXPECT_EQ(e3(after), e3(before));
  EXPECT_THAT(after, HasSubstr("\n## E1: "));
  EXPECT_THAT(after, HasSubstr("Sections kept from earlier runs (this run made only E1): E3"));
  const auto json = nlohmann::json::parse(io::read_file(out / "paper_sim.json"));
  EXPECT_TRUE(json.contains("E1"));
  EXPECT_TRUE(json.contains("E3"));
}

TEST(ReliabilityCli, SimulateIntoAReusedOutLeavesNothingStale) {
  const testing::TempDir dir;
  const std::string out = (dir.path() / "d").string();
  const std::string scenario = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml";
  ASSERT_EQ(testing::run_camstick({"simulate", scenario, "--out", out, "--dataset", "1"}).exit_code, 0);
  ASSERT_EQ(testing::run_camstick({"fuse", out, "--calib", out + "/truth/handeye.yaml"}).exit_code, 0);
  ASSERT_TRUE(fs::exists(fs::path(out) / "fused/camera.tum"));
  // The dataset's own fused/ set is derived from it: it goes with the dataset it was made of.
  ASSERT_EQ(testing::run_camstick({"simulate", scenario, "--out", out, "--dataset", "2"}).exit_code, 0);
  EXPECT_FALSE(fs::exists(fs::path(out) / "fused"));
  EXPECT_THAT(complete_set_command(out), HasSubstr("--dataset 2"));
  // A file someone put into the set is not simulate's to delete: refused, kept.
  io::write_file_atomically(fs::path(out) / "images/000000.png", "someone's image");
  const testing::CommandRun foreign = testing::run_camstick({"simulate", scenario, "--out", out, "--dataset", "1"});
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_THAT(foreign.output, HasSubstr("holds images/000000.png, which `camstick simulate` did not write"));
  EXPECT_EQ(io::read_file(fs::path(out) / "images/000000.png"), "someone's image");
  // A directory that is not camstick's is never replaced.
  io::write_file_atomically(dir.path() / "mine/notes.txt", "mine");
  const testing::CommandRun refused =
      testing::run_camstick({"simulate", scenario, "--out", (dir.path() / "mine").string()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.output, HasSubstr("is not a camstick output set"));
  EXPECT_EQ(io::read_file(dir.path() / "mine/notes.txt"), "mine");
}

// A single-dataset simulate once ignored SIGINT and committed: at any moment now, the
// earlier set stays whole (exit 130) or the new one is complete (exit 0, the run was done).
TEST(ReliabilityCli, SigintAtAnyMomentOfSimulateLeavesTheEarlierSet) {
  const testing::TempDir dir;
  const std::string out = (dir.path() / "d").string();
  const std::string scenario = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml";
  const std::vector<std::string> old_run = {"simulate", scenario, "--out", out, "--dataset", "1", "--seed", "1"};
  ASSERT_EQ(testing::run_camstick(old_run).exit_code, 0);
  const std::string old_command = complete_set_command(out);
  std::vector<std::string> new_run = old_run;
  new_run.back() = "2";
  int interrupted = 0;
  for (int delay_ms : {0, 30, 100, 200, 400, 700, 1000, 1500, 2500}) {
    const Interrupted r = interrupt_after(new_run, std::chrono::milliseconds(delay_ms), dir.path() / "log.txt");
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 130 || r.term_signal == SIGINT) << delay_ms << " ms: " << r.output;
    const std::string command = complete_set_command(out);
    if (r.exit_code == 130) {
      ++interrupted;
      EXPECT_EQ(command, old_command) << delay_ms << " ms";
    }
    EXPECT_TRUE(command == old_command || r.exit_code == 0) << delay_ms << " ms: " << command;
    EXPECT_THAT(temporaries(dir.path()), ::testing::IsEmpty()) << delay_ms << " ms";
    fs::remove(dir.path() / "log.txt");
    if (r.exit_code == 0) ASSERT_EQ(testing::run_camstick(old_run).exit_code, 0);
  }
  EXPECT_GT(interrupted, 0) << "no SIGINT arrived while simulate was working: the test did not test";
}

}  // namespace
}  // namespace camstick
