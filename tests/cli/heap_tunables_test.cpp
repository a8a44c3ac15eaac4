// The malloc tunables of camstick's heap (cli/heap_tunables.h) and its launcher
// (cli/launcher/main.cpp): the tunables are added once, a user's own setting wins, the
// executed image gives its children the user's environment back, and a launcher without
// its program fails with one line naming it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cli/heap_tunables.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick::cli {
namespace {

using ::testing::HasSubstr;

constexpr const char* kMarker = "CAMSTICK_HEAP_TUNABLES_EXEC_PID";
// What the tunables add, in their order.
const std::string kAdded =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=1099511627776:glibc.malloc.arena_max=1";

std::optional<std::string> env(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

/// Sets GLIBC_TUNABLES for one test and puts the test process's own value back after it.
class HeapTunables : public ::testing::Test {
 protected:
  void SetUp() override { saved_ = env("GLIBC_TUNABLES"); }
  void TearDown() override {
    if (saved_) {
      setenv("GLIBC_TUNABLES", saved_->c_str(), 1);
    } else {
      unsetenv("GLIBC_TUNABLES");
    }
    unsetenv(kMarker);
    unsetenv("CAMSTICK_USER_GLIBC_TUNABLES");
  }
  static void set_user_tunables(const char* value) {
    if (value) {
      setenv("GLIBC_TUNABLES", value, 1);
    } else {
      unsetenv("GLIBC_TUNABLES");
    }
  }

 private:
  std::optional<std::string> saved_;
};

TEST_F(HeapTunables, TheTunablesAreAddedAndTheUsersEnvironmentComesBack) {
  set_user_tunables(nullptr);
  ASSERT_TRUE(add_heap_tunables());
  EXPECT_EQ(env("GLIBC_TUNABLES"), kAdded);
  EXPECT_EQ(env(kMarker), std::to_string(getpid()));
  restore_user_tunables();
  EXPECT_EQ(env("GLIBC_TUNABLES"), std::nullopt);
  EXPECT_EQ(env(kMarker), std::nullopt);
}

TEST_F(HeapTunables, AUsersOtherTunablesAreKeptBesideThem) {
  set_user_tunables("glibc.malloc.tcache_count=0");
  ASSERT_TRUE(add_heap_tunables());
  EXPECT_EQ(env("GLIBC_TUNABLES"), "glibc.malloc.tcache_count=0:" + kAdded);
  restore_user_tunables();
  EXPECT_EQ(env("GLIBC_TUNABLES"), "glibc.malloc.tcache_count=0");
}

TEST_F(HeapTunables, AUsersOwnSettingOfOneWinsAndTheOthersAreAdded) {
  // A name that merely contains another (mmap_max in a longer name) is not that tunable.
  set_user_tunables("glibc.malloc.hugetlb=0:glibc.malloc.arena_max=4:x.glibc.malloc.mmap_max=7");
  ASSERT_TRUE(add_heap_tunables());
  EXPECT_EQ(env("GLIBC_TUNABLES"),
            "glibc.malloc.hugetlb=0:glibc.malloc.arena_max=4:x.glibc.malloc.mmap_max=7:"
            "glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=1099511627776");
}

TEST_F(HeapTunables, AnEnvironmentAliasIsTheUsersSettingToo) {
  set_user_tunables(nullptr);
  setenv("MALLOC_ARENA_MAX", "4", 1);
  ASSERT_TRUE(add_heap_tunables());
  unsetenv("MALLOC_ARENA_MAX");
  EXPECT_EQ(env("GLIBC_TUNABLES"),
            "glibc.malloc.hugetlb=1:glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=1099511627776");
}

TEST_F(HeapTunables, AUserWhoSetsAllOfThemIsLeftAlone) {
  const char* own =
      "glibc.malloc.arena_max=8:glibc.malloc.trim_threshold=0:glibc.malloc.mmap_max=1:glibc.malloc.hugetlb=0";
  set_user_tunables(own);
  EXPECT_FALSE(add_heap_tunables());
  EXPECT_EQ(env("GLIBC_TUNABLES"), own);
  EXPECT_EQ(env(kMarker), std::nullopt);
}

TEST_F(HeapTunables, TheExecutedImageRestoresTheUsersTunablesWithoutExecutingAgain) {
  // What the launcher leaves for the program: the mark is this pid (an exec keeps it). In a
  // child: a broken mark check would execute the test binary again, and the call renames
  // the process.
  const auto child = [] {
    // Should it execute this test binary again, the new image runs only a test that fails.
    setenv("GTEST_FILTER", "HeapTunablesExecGuard.DISABLED_FailsWhenRun", 1);
    setenv("GTEST_ALSO_RUN_DISABLED_TESTS", "1", 1);
    set_user_tunables("glibc.malloc.tcache_count=0");
    if (!add_heap_tunables()) std::_Exit(3);
    std::string name = "build/cli/camstick";
    char* argv[] = {name.data(), nullptr};
    reexec_with_heap_tunables(argv);  // returns only when it does not execute again
    const bool restored = env("GLIBC_TUNABLES") == "glibc.malloc.tcache_count=0" && !env(kMarker);
    char comm[17] = {};
    prctl(PR_GET_NAME, comm);
    std::_Exit(restored && std::string(comm) == "camstick" ? 0 : 4);
  };
  EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

// Run only by the child above if reexec_with_heap_tunables executed the test binary again.
TEST(HeapTunablesExecGuard, DISABLED_FailsWhenRun) { FAIL() << "reexec_with_heap_tunables executed the program again"; }

TEST(Launcher, WithoutItsProgramItFailsWithOneLineNamingIt) {
  const testing::TempDir dir;
  const std::filesystem::path launcher = dir.path() / "camstick";
  std::filesystem::copy_file(CAMSTICK_BINARY, launcher);
  std::filesystem::permissions(launcher, std::filesystem::perms::owner_all);
  system::SpawnOptions options;
  const std::filesystem::path log = dir.path() / "out.log";
  options.stdout_file = log;
  options.stderr_to_stdout = true;
  const system::SpawnResult result = system::run_process(launcher.string(), {"--version"}, options);
  EXPECT_EQ(result.exit_code, 1);
  std::ifstream in(log);
  std::string line, extra;
  std::getline(in, line);
  EXPECT_THAT(line, HasSubstr((dir.path() / "camstick-main").string()));
  EXPECT_FALSE(std::getline(in, extra)) << "more than one line: " << extra;
}

TEST(Launcher, ExecutesTheProgramBesideItWithTheTunablesAndTheUsersSettingKept) {
  // /usr/bin/env stands in for the program: it prints the environment it was started with.
  const testing::TempDir dir;
  const std::filesystem::path launcher = dir.path() / "camstick";
  std::filesystem::copy_file(CAMSTICK_BINARY, launcher);
  std::filesystem::copy_file("/usr/bin/env", dir.path() / "camstick-main");
  std::filesystem::permissions(launcher, std::filesystem::perms::owner_all);
  std::filesystem::permissions(dir.path() / "camstick-main", std::filesystem::perms::owner_all);
  system::SpawnOptions options;
  const std::filesystem::path log = dir.path() / "env.log";
  options.stdout_file = log;
  options.environment = {"GLIBC_TUNABLES=glibc.malloc.arena_max=2"};  // the user's: kept
  const int pid = system::start_process(launcher, {}, options);
  ASSERT_EQ(system::wait_process(pid, options).exit_code, 0);
  std::ifstream in(log);
  std::set<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.insert(line);
  EXPECT_TRUE(
      lines.count("GLIBC_TUNABLES=glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1:glibc.malloc.mmap_max=0:"
                  "glibc.malloc.trim_threshold=1099511627776"));
  EXPECT_TRUE(lines.count("CAMSTICK_USER_GLIBC_TUNABLES=glibc.malloc.arena_max=2"));
  // The mark is the launcher's pid, which the exec keeps: env's own pid, i.e. the child's.
  EXPECT_TRUE(lines.count("CAMSTICK_HEAP_TUNABLES_EXEC_PID=" + std::to_string(pid)));
}

TEST(Launcher, RunsTheProgramBesideIt) {
  // The launcher answers with the program's own output and exit codes (0, and 2 for bad input).
  const testing::CommandRun version = testing::run_camstick(std::vector<std::string>{"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_THAT(version.output, HasSubstr("0.1.0"));
  EXPECT_EQ(testing::run_camstick(std::vector<std::string>{"no-such-command"}).exit_code, 2);
}

}  // namespace
}  // namespace camstick::cli
