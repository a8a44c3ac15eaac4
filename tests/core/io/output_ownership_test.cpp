// camstick replaces only what it wrote itself, as the same kind of output set, and never an
// input: every refusal comes before any work and leaves every earlier file byte for byte.
#include "core/io/output_ownership.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/output_set.h"
#include "core/system/interrupt.h"
#include "tests/support/temp_dir.h"

namespace camstick::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// Every file below `root` with its bytes: what a refusal must leave as it was.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) files[e.path().lexically_relative(root).string()] = read_file(e.path());
  }
  return files;
}

void write_set(const fs::path& dir, const std::string& command, const std::map<std::string, std::string>& files,
               OutputRules rules = {}) {
  OutputSet set(dir, command, std::move(rules));
  for (const auto& [name, content] : files) set.write(name, content);
  set.commit();
}

std::string refusal(const fs::path& dir, const std::string& command, const OutputRules& rules = {}) {
  try {
    OutputSet set(dir, command, rules);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputSetKind, IsTheSubcommandOrTheProgram) {
  EXPECT_EQ(output_set_kind("camstick fuse ds --calib c.yaml"), "camstick fuse");
  EXPECT_EQ(output_set_kind("camstick reproduce --out results --jobs 2"), "camstick reproduce");
  EXPECT_EQ(output_set_kind("CAMSTICK_ROS_BENCH_DURATION_S=600 build/bench/camstick_bench --benchmark_filter=RosLive"),
            "camstick_bench");
  EXPECT_EQ(output_set_kind("/usr/local/bin/camstick-main simulate s.yaml"), "camstick simulate");
  EXPECT_EQ(output_set_kind("camstick"), "camstick");
}

TEST(OutputOwnership, ASetOfAnotherCommandIsRefusedAndKept) {
  const testing::TempDir dir;
  write_set(dir.path() / "results", "camstick reproduce --out results",
            {{"paper_sim.md", "report"}, {"baseline.json", "{}"}});
  const auto before = snapshot(dir.path());
  for (const char* command : {"camstick simulate s.yaml", "camstick fuse ds --calib c", "camstick sweep s.yaml"}) {
    EXPECT_THAT(refusal(dir.path() / "results", command),
                HasSubstr("is the output set of `camstick reproduce` (its manifest.json), not of"))
        << command;
  }
  EXPECT_EQ(snapshot(dir.path()), before);
}

TEST(OutputOwnership, AForeignFileInTheEarlierSetIsNamedAndKept) {
  const testing::TempDir dir;
  OutputRules update;
  update.existing = ExistingDirectory::update;
  write_set(dir.path() / "P", "camstick sweep s.yaml", {{"summary.md", "sweep"}}, update);
  write_file_atomically(dir.path() / "P/thesis.tex", "\\chapter{Results}");
  const auto before = snapshot(dir.path());
  EXPECT_THAT(refusal(dir.path() / "P", "camstick sweep s.yaml", update),
              HasSubstr("holds thesis.tex, which `camstick sweep` did not write"));
  EXPECT_THAT(refusal(dir.path() / "P", "camstick sweep s.yaml"), HasSubstr("holds thesis.tex"));
  EXPECT_EQ(snapshot(dir.path()), before);
}

TEST(OutputOwnership, APlainDirectoryIsRefusedNamingAFile) {
  const testing::TempDir dir;
  write_file_atomically(dir.path() / "home/notes/precious.txt", "keep me");
  OutputRules update;
  update.existing = ExistingDirectory::update;
  update.carry_foreign_files = true;  // carrying is for a directory that already is the set
  EXPECT_THAT(refusal(dir.path() / "home", "camstick reproduce", update),
              HasSubstr("is not a camstick output set (no manifest.json; it holds notes/precious.txt)"));
  EXPECT_EQ(read_file(dir.path() / "home/notes/precious.txt"), "keep me");
}

// The rule's geometry: the output is the input, holds it, or lies in it; spelled with a
// trailing slash, "..", a relative path or a symbolic link.
TEST(OutputOwnership, AnOutputThatIsHoldsOrLiesInAnInputIsRefused) {
  const testing::TempDir dir;
  const fs::path ds = dir.path() / "ds";
  write_set(ds, "camstick simulate s.yaml", {{"dataset.yaml", "d"}, {"tracking/controller_1.tum", "t"}});
  fs::create_directory_symlink(ds, dir.path() / "link");
  OutputRules rules;
  rules.inputs = {ds};
  rules.dataset_subdirectory = "fused";
  const auto before = snapshot(dir.path());
  EXPECT_THAT(refusal(ds, "camstick fuse", rules), HasSubstr("is the input"));
  EXPECT_THAT(refusal(ds.string() + "/", "camstick fuse", rules), HasSubstr("is the input"));
  EXPECT_THAT(refusal(ds / "tracking" / "..", "camstick fuse", rules), HasSubstr("is the input"));
  EXPECT_THAT(refusal(dir.path() / "link", "camstick fuse", rules), HasSubstr("is the input"));
  EXPECT_THAT(refusal(dir.path(), "camstick fuse", rules), HasSubstr("holds the input"));
  EXPECT_THAT(refusal(ds / "tracking", "camstick fuse", rules), HasSubstr("lies inside the input"));
  EXPECT_THAT(refusal(ds / "other", "camstick fuse", rules), HasSubstr("lies inside the input"));
  EXPECT_THAT(refusal(dir.path() / "link" / "x", "camstick fuse", rules), HasSubstr("lies inside the input"));
  {
    struct WorkingDirectory {
      fs::path before = fs::current_path();
      ~WorkingDirectory() { fs::current_path(before); }
    } restore;
    fs::current_path(ds);
    OutputRules relative = rules;
    relative.inputs = {"."};
    EXPECT_THAT(refusal(".", "camstick fuse", relative), HasSubstr("is the input"));
    EXPECT_THAT(refusal("tracking", "camstick fuse", relative), HasSubstr("lies inside the input"));
  }
  EXPECT_EQ(snapshot(dir.path()), before);
  // The dataset's own sub-directory set, by either name of the dataset.
  EXPECT_EQ(refusal(ds / "fused", "camstick fuse", rules), "");
  EXPECT_EQ(refusal(dir.path() / "link" / "fused", "camstick fuse", rules), "");
}

TEST(OutputOwnership, ADatasetSubdirectoryHoldsTheDatasetsOwnFilesButNoOthers) {
  const testing::TempDir dir;
  const fs::path ds = dir.path() / "ds";
  write_set(ds, "camstick simulate s.yaml", {{"dataset.yaml", "d"}, {"vision/target_in_camera.tum", "oracle"}});
  OutputRules rules;
  rules.existing = ExistingDirectory::update;
  rules.dataset_subdirectory = "vision";
  rules.inputs = {ds / "dataset.yaml"};
  EXPECT_EQ(refusal(ds / "vision", "camstick detect ds", rules), "");
  write_file_atomically(ds / "vision/my_labels.csv", "hand labels");
  EXPECT_THAT(refusal(ds / "vision", "camstick detect ds", rules), HasSubstr("holds my_labels.csv"));
  EXPECT_EQ(read_file(ds / "vision/my_labels.csv"), "hand labels");
}

// A replace takes the dataset's own derived sets (fused/, ...) with it, and refuses any
// other set inside (a live node's recording is nobody's to delete).
TEST(OutputOwnership, AReplaceTakesTheDatasetsOwnSetsAndRefusesOthers) {
  const testing::TempDir dir;
  const fs::path ds = dir.path() / "ds";
  write_set(ds, "camstick simulate s.yaml", {{"dataset.yaml", "old"}});
  OutputRules fused;
  fused.dataset_subdirectory = "fused";
  write_set(ds / "fused", "camstick fuse ds", {{"camera.tum", "fused"}}, fused);
  write_set(ds, "camstick simulate s.yaml --seed 2", {{"dataset.yaml", "new"}});
  EXPECT_EQ(snapshot(ds), (std::map<std::string, std::string>{
                              {"dataset.yaml", "new"}, {"manifest.json", read_file(ds / "manifest.json")}}));
  write_set(ds / "live", "camstick node --config n.yaml", {{"camera.tum", "a live run"}});
  EXPECT_THAT(refusal(ds, "camstick simulate s.yaml"), HasSubstr("holds live/camera.tum"));
  EXPECT_EQ(read_file(ds / "live/camera.tum"), "a live run");
}

// Between the check and the swap a user may put a file into the directory: it is moved
// aside with the earlier set's remains, never deleted.
TEST(OutputOwnership, AFileThatAppearsWhileTheCommandRunsIsNeverDeleted) {
  const testing::TempDir dir;
  write_set(dir.path() / "out", "camstick fuse ds", {{"camera.tum", "old"}});
  {
    OutputSet set(dir.path() / "out", "camstick fuse ds");
    set.write("camera.tum", "new");
    write_file_atomically(dir.path() / "out/notes.txt", "written during the run");
    set.commit();
  }
  EXPECT_EQ(read_file(dir.path() / "out/camera.tum"), "new");
  bool found = false;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    if (e.path().filename().string().rfind("out.left-by-camstick.", 0) == 0) {
      EXPECT_EQ(snapshot(e.path()), (std::map<std::string, std::string>{{"notes.txt", "written during the run"}}));
      found = true;
    }
  }
  EXPECT_TRUE(found) << "notes.txt is nowhere";
}

TEST(OutputOwnership, AStopBeforeTheSwapLeavesTheEarlierSet) {
  const testing::TempDir dir;
  write_set(dir.path() / "out", "camstick simulate s.yaml", {{"dataset.yaml", "old"}});
  const auto before = snapshot(dir.path());
  {
    OutputSet set(dir.path() / "out", "camstick simulate s.yaml");
    set.write("dataset.yaml", "new");
    system::request_stop(SIGINT);
    EXPECT_THROW(set.commit(), system::Interrupted);
    system::clear_stop_request();
  }
  EXPECT_EQ(snapshot(dir.path()), before);
}

TEST(OutputOwnership, ASingleFileOutputIsCheckedBeforeTheWork) {
  const testing::TempDir dir;
  write_file_atomically(dir.path() / "ds/dataset.yaml", "d");
  write_file_atomically(dir.path() / "afile", "a file");
  write_file_atomically(dir.path() / "notes.yaml", "a user's notes");
  write_file_atomically(dir.path() / "calib.yaml", "an input file");
  write_file_atomically(dir.path() / "mine.yaml", written_by_line("camstick calibrate") + "\nT_H1_C: {}\n");
  const std::string kind = "camstick calibrate";
  const auto own = [&](const fs::path& f) { return has_written_by_line(f, kind); };
  const auto refusal_of = [&](const fs::path& file) {
    try {
      check_output_file(file, "--out", kind, {dir.path() / "ds", dir.path() / "calib.yaml"}, own);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(refusal_of(dir.path() / "ds"), HasSubstr("is a directory (expected the path of a file to write)"));
  EXPECT_THAT(refusal_of(dir.path() / "afile/sub.yaml"), HasSubstr("afile is a file, not a directory"));
  EXPECT_THAT(refusal_of(dir.path() / "afile/a/b.yaml"), HasSubstr("afile is a file, not a directory"));
  EXPECT_THAT(refusal_of(dir.path() / "calib.yaml"), HasSubstr("is the input"));
  EXPECT_THAT(refusal_of(dir.path() / "ds/dataset.yaml"), HasSubstr("lies inside the input"));
  EXPECT_THAT(refusal_of(dir.path() / "ds/handeye.yaml"), HasSubstr("lies inside the input"));
  EXPECT_THAT(refusal_of(dir.path() / "notes.yaml"), HasSubstr("exists and was not written by `camstick calibrate`"));
  EXPECT_EQ(refusal_of(dir.path() / "mine.yaml"), "");
  EXPECT_EQ(refusal_of(dir.path() / "new/dir/handeye.yaml"), "");
  EXPECT_EQ(read_file(dir.path() / "notes.yaml"), "a user's notes");
  EXPECT_FALSE(fs::exists(dir.path() / "new")) << "a check creates nothing";
}

TEST(OutputOwnership, RemovalTakesOnlyWhatItIsGiven) {
  const testing::TempDir dir;
  write_file_atomically(dir.path() / "old/a.txt", "a");
  write_file_atomically(dir.path() / "old/sub/b.txt", "b");
  write_file_atomically(dir.path() / "old/sub/c.txt", "c");
  fs::create_symlink(dir.path() / "old/sub/c.txt", dir.path() / "old/link");
  EXPECT_EQ(remove_accounted(dir.path() / "old", {"a.txt", "sub/b.txt", "link"}),
            (std::vector<std::string>{"sub/c.txt"}));
  EXPECT_EQ(read_file(dir.path() / "old/sub/c.txt"), "c");
  EXPECT_EQ(remove_accounted(dir.path() / "old", {"sub/c.txt"}), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(dir.path() / "old"));
}

}  // namespace
}  // namespace camstick::io
