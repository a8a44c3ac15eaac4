// Output sets: the complete earlier set or the complete new one, never a mix; no
// temporary left behind; the manifest names command, commit, inputs and outputs by hash.
#include "core/io/output_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/file_hash.h"
#include "core/version.h"
#include "tests/support/temp_dir.h"

namespace camstick::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> siblings(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputSet, CommitMakesTheSetWithAManifestOfHashes) {
  const testing::TempDir dir;
  write_file_atomically(dir.path() / "input.txt", "input bytes");
  {
    OutputSet set(dir.path() / "out", "camstick test");
    set.add_input(dir.path() / "input.txt");
    set.add_input(dir.path() / "input.txt");  // named twice, listed once
    set.note("filter", "eskf");
    set.write("a.txt", "A");
    set.write("sub/b.txt", "B");
    EXPECT_FALSE(fs::exists(dir.path() / "out"));  // nothing visible before commit
    set.commit();
  }
  EXPECT_EQ(read_file(dir.path() / "out/a.txt"), "A");
  EXPECT_EQ(read_file(dir.path() / "out/sub/b.txt"), "B");
  const auto manifest = nlohmann::json::parse(read_file(dir.path() / "out/manifest.json"));
  EXPECT_EQ(manifest["command"], "camstick test");
  EXPECT_EQ(manifest["commit"], git_commit());
  ASSERT_EQ(manifest["inputs"].size(), 1u);
  EXPECT_EQ(manifest["inputs"][0]["sha256"], sha256_hex("input bytes"));
  EXPECT_EQ(manifest["notes"]["filter"], "eskf");
  ASSERT_EQ(manifest["outputs"].size(), 2u);
  EXPECT_EQ(manifest["outputs"][0]["path"], "a.txt");
  EXPECT_EQ(manifest["outputs"][0]["sha256"], sha256_hex("A"));
  EXPECT_EQ(siblings(dir.path()), (std::vector<std::string>{"input.txt", "out"}));
  EXPECT_TRUE(is_output_set(dir.path() / "out"));
}

TEST(OutputSet, InputsAreNamedRelativeToTheWorkingDirectoryWhenBelowIt) {
  const testing::TempDir work, elsewhere;
  write_file_atomically(work.path() / "scenarios/a.yaml", "a");
  write_file_atomically(elsewhere.path() / "b.yaml", "b");
  // The working directory is the process's: put back whatever happens below.
  struct WorkingDirectory {
    fs::path before = fs::current_path();
    ~WorkingDirectory() { fs::current_path(before); }
  } restore;
  fs::current_path(work.path());
  {
    OutputSet set(work.path() / "out", "camstick test");
    set.add_input(work.path() / "scenarios/../scenarios/a.yaml");  // absolute, as reproduce names it
    set.add_input("scenarios/a.yaml");                              // the same file: listed once
    set.add_input(elsewhere.path() / "." / "b.yaml");
    set.commit();
  }
  const auto manifest = nlohmann::json::parse(read_file(work.path() / "out/manifest.json"));
  ASSERT_EQ(manifest["inputs"].size(), 2u);
  EXPECT_EQ(manifest["inputs"][0]["path"], "scenarios/a.yaml");
  EXPECT_EQ(manifest["inputs"][1]["path"], (fs::absolute(elsewhere.path()) / "b.yaml").lexically_normal().string());
  EXPECT_EQ(manifest["inputs"][1]["sha256"], sha256_hex("b"));
}

TEST(OutputSet, AnUnfinishedSetLeavesTheEarlierOneWholeAndNoTemporary) {
  const testing::TempDir dir;
  {
    OutputSet first(dir.path() / "out", "camstick test first");
    first.write("a.txt", "old A");
    first.write("b.txt", "old B");
    first.commit();
  }
  try {
    OutputSet second(dir.path() / "out", "camstick test second");
    second.write("a.txt", "new A");
    throw std::runtime_error("interrupted half way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_file(dir.path() / "out/a.txt"), "old A");
  EXPECT_EQ(read_file(dir.path() / "out/b.txt"), "old B");
  EXPECT_EQ(siblings(dir.path()), (std::vector<std::string>{"out"}));
}

TEST(OutputSet, ANewSetReplacesTheEarlierOneWhole) {
  const testing::TempDir dir;
  {
    OutputSet first(dir.path() / "out", "camstick test first");
    first.write("stale.png", "old");
    first.write("fused/camera.tum", "old");
    first.commit();
  }
  {
    OutputSet second(dir.path() / "out", "camstick test second");
    second.write("dataset.yaml", "new");
    second.commit();
  }
  EXPECT_EQ(siblings(dir.path() / "out"), (std::vector<std::string>{"dataset.yaml", "manifest.json"}));
  EXPECT_EQ(siblings(dir.path()), (std::vector<std::string>{"out"}));
}

TEST(OutputSet, RefusesToReplaceADirectoryThatIsNotASet) {
  const testing::TempDir dir;
  write_file_atomically(dir.path() / "home/precious.txt", "keep me");
  EXPECT_THROW(OutputSet(dir.path() / "home", "x"), InputError);
  EXPECT_EQ(read_file(dir.path() / "home/precious.txt"), "keep me");
  fs::create_directories(dir.path() / "empty");
  EXPECT_NO_THROW(OutputSet(dir.path() / "empty", "x"));
}

TEST(OutputSet, UpdateKeepsOtherFilesAndDropsWhatTheFilterRefuses) {
  const testing::TempDir dir;
  OutputRules update;
  update.existing = ExistingDirectory::update;
  {
    OutputSet earlier(dir.path() / "results", "camstick reproduce --out results", update);
    earlier.write("e4_old.png", "stale figure");
    earlier.write("e1.png", "figure of another section");
    earlier.write("paper_sim.md", "old report");
    earlier.commit();
  }
  {
    OutputSet set(dir.path() / "results", "camstick reproduce --out results --only E4", update);
    set.write("paper_sim.md", "new report");
    set.keep_existing([](const std::string& relative) { return relative.rfind("e4_", 0) != 0; });
    set.commit();
  }
  EXPECT_EQ(read_file(dir.path() / "results/e1.png"), "figure of another section");
  EXPECT_EQ(read_file(dir.path() / "results/paper_sim.md"), "new report");
  EXPECT_FALSE(fs::exists(dir.path() / "results/e4_old.png"));
  EXPECT_EQ(siblings(dir.path()), (std::vector<std::string>{"results"}));
}

// reproduce's results/ is shared with other programs: their files are carried, byte for
// byte and as the same inode, listed as kept, and never dropped by the section filter.
TEST(OutputSet, AnUpdateThatCarriesForeignFilesKeepsThemAsTheyAre) {
  const testing::TempDir dir;
  OutputRules rules;
  rules.existing = ExistingDirectory::update;
  rules.carry_foreign_files = true;
  {
    OutputSet earlier(dir.path() / "results", "camstick reproduce --out results", rules);
    earlier.write("paper_sim.md", "old report");
    earlier.commit();
  }
  write_file_atomically(dir.path() / "results/baseline.json", "regress's baseline");
  write_file_atomically(dir.path() / "results/e4_notes.txt", "a user's notes");
  {
    OutputSet sweep(dir.path() / "results/sweeps/fusion", "camstick sweep fusion.yaml");
    sweep.write("summary.md", "a sweep");
    sweep.commit();
  }
  const auto links = [](const fs::path& p) { return fs::hard_link_count(p); };
  {
    OutputSet set(dir.path() / "results", "camstick reproduce --out results", rules);
    set.write("paper_sim.md", "new report");
    set.keep_existing([](const std::string& relative) { return relative.rfind("e4_", 0) != 0; });
    set.commit();
  }
  EXPECT_EQ(read_file(dir.path() / "results/baseline.json"), "regress's baseline");
  EXPECT_EQ(read_file(dir.path() / "results/e4_notes.txt"), "a user's notes");
  EXPECT_EQ(read_file(dir.path() / "results/sweeps/fusion/summary.md"), "a sweep");
  EXPECT_EQ(links(dir.path() / "results/baseline.json"), 1u) << "the earlier name is gone, the file is not";
  const auto manifest = nlohmann::json::parse(read_file(dir.path() / "results/manifest.json"));
  EXPECT_EQ(manifest["set"], "camstick reproduce");
  EXPECT_EQ(manifest["kept"], (nlohmann::json{"baseline.json", "e4_notes.txt", "sweeps/fusion/manifest.json",
                                              "sweeps/fusion/summary.md"}));
  ASSERT_EQ(manifest["outputs"].size(), 1u);
  EXPECT_EQ(manifest["outputs"][0]["path"], "paper_sim.md");
  EXPECT_EQ(siblings(dir.path()), (std::vector<std::string>{"results"}));
}

TEST(OutputSet, AbandonedTemporaryOfADeadProcessIsRemoved) {
  const testing::TempDir dir;
  // pid 2^22 + 1 is above Linux's pid_max default (4194304): no such process.
  write_file_atomically(dir.path() / ".out.tmp.4194305/half.txt", "half");
  OutputSet set(dir.path() / "out", "x");
  set.commit();
  EXPECT_EQ(siblings(dir.path()), (std::vector<std::string>{"out"}));
}

}  // namespace
}  // namespace camstick::io
