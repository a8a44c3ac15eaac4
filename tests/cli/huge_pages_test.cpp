// The huge-page tunable of camstick's heap (cli/huge_pages.h) and its launcher
// (cli/launcher/main.cpp): the tunable is added once, a user's own setting wins, the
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

#include "cli/huge_pages.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick::cli {
namespace {

using ::testing::HasSubstr;

constexpr const char* kMarker = "CAMSTICK_HUGE_PAGES_EXEC_PID";

std::optional<std::string> env(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

/// Sets GLIBC_TUNABLES for one test and puts the test process's own value back after it.
class HugePages : public ::testing::Test {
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

TEST_F(HugePages, TheTunableIsAddedAndTheUsersEnvironmentComesBack) {
  set_user_tunables(nullptr);
  ASSERT_TRUE(add_huge_pages_tunable());
  EXPECT_EQ(env("GLIBC_TUNABLES"), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(env(kMarker), std::to_string(getpid()));
  restore_user_tunables();
  EXPECT_EQ(env("GLIBC_TUNABLES"), std::nullopt);
  EXPECT_EQ(env(kMarker), std::nullopt);
}

TEST_F(HugePages, AUsersOtherTunablesAreKeptBesideIt) {
  set_user_tunables("glibc.malloc.arena_max=2");
  ASSERT_TRUE(add_huge_pages_tunable());
  EXPECT_EQ(env("GLIBC_TUNABLES"), "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
  restore_user_tunables();
  EXPECT_EQ(env("GLIBC_TUNABLES"), "glibc.malloc.arena_max=2");
}

TEST_F(HugePages, AUsersOwnHugetlbSettingWins) {
  set_user_tunables("glibc.malloc.hugetlb=0");
  EXPECT_FALSE(add_huge_pages_tunable());
  EXPECT_EQ(env("GLIBC_TUNABLES"), "glibc.malloc.hugetlb=0");
  EXPECT_EQ(env(kMarker), std::nullopt);
}

TEST_F(HugePages, TheExecutedImageRestoresTheUsersTunablesWithoutExecutingAgain) {
  // What the launcher leaves for the program: the mark is this pid (an exec keeps it). In a
  // child: a broken mark check would execute the test binary again, and the call renames
  // the process.
  const auto child = [] {
    // Should it execute this test binary again, the new image runs only a test that fails.
    setenv("GTEST_FILTER", "HugePagesExecGuard.DISABLED_FailsWhenRun", 1);
    setenv("GTEST_ALSO_RUN_DISABLED_TESTS", "1", 1);
    set_user_tunables("glibc.malloc.arena_max=2");
    if (!add_huge_pages_tunable()) std::_Exit(3);
    std::string name = "build/cli/camstick";
    char* argv[] = {name.data(), nullptr};
    reexec_with_huge_pages(argv);  // returns only when it does not execute again
    const bool restored = env("GLIBC_TUNABLES") == "glibc.malloc.arena_max=2" && !env(kMarker);
    char comm[17] = {};
    prctl(PR_GET_NAME, comm);
    std::_Exit(restored && std::string(comm) == "camstick" ? 0 : 4);
  };
  EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

// Run only by the child above if reexec_with_huge_pages executed the test binary again.
TEST(HugePagesExecGuard, DISABLED_FailsWhenRun) { FAIL() << "reexec_with_huge_pages executed the program again"; }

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

TEST(Launcher, ExecutesTheProgramBesideItWithTheTunableAndTheUsersSettingKept) {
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
  options.environment = {"GLIBC_TUNABLES=glibc.malloc.arena_max=2"};
  const int pid = system::start_process(launcher, {}, options);
  ASSERT_EQ(system::wait_process(pid, options).exit_code, 0);
  std::ifstream in(log);
  std::set<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.insert(line);
  EXPECT_TRUE(lines.count("GLIBC_TUNABLES=glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1"));
  EXPECT_TRUE(lines.count("CAMSTICK_USER_GLIBC_TUNABLES=glibc.malloc.arena_max=2"));
  // The mark is the launcher's pid, which the exec keeps: env's own pid, i.e. the child's.
  EXPECT_TRUE(lines.count("CAMSTICK_HUGE_PAGES_EXEC_PID=" + std::to_string(pid)));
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
