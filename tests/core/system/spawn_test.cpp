// Spawning without a shell: every argument arrives byte for byte, nothing in it runs, and
// a stop request ends the wait (the child is terminated, camstick decides).
#include "core/system/spawn.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "core/system/interrupt.h"
#include "tests/support/temp_dir.h"

namespace camstick::system {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Spawn, ArgumentsArriveVerbatimAndNothingInThemRuns) {
  const testing::TempDir dir;
  const auto marker = dir.path() / "PWNED";
  const std::string hostile = "a'b\"c; touch " + marker.string() + "; $(touch " + marker.string() + ") `x` & | > *";
  SpawnOptions options;
  options.stdout_file = dir.path() / "out.txt";
  const SpawnResult r = run_process("/usr/bin/printf", {"%s\\n", hostile, "two words"}, options);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(read(dir.path() / "out.txt"), hostile + "\ntwo words\n");
  EXPECT_FALSE(std::filesystem::exists(marker));
}

TEST(Spawn, ReportsExitCodesAndSignalsAndRefusesRelativePrograms) {
  EXPECT_EQ(run_process("/bin/false", {}).exit_code, 1);
  const int pid = start_process("/bin/sleep", {"30"});
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_process(pid).term_signal, SIGKILL);
  EXPECT_THROW(run_process("python3", {}), std::runtime_error);
  EXPECT_THROW(run_process("/nonexistent/program", {}), std::runtime_error);
}

TEST(Spawn, StderrCanJoinStdoutInAFileAndTheEnvironmentCanBeExtended) {
  const testing::TempDir dir;
  SpawnOptions options;
  options.stdout_file = dir.path() / "log.txt";
  options.stderr_to_stdout = true;
  EXPECT_NE(run_process("/bin/ls", {"/nonexistent_camstick_path"}, options).exit_code, 0);
  EXPECT_NE(read(dir.path() / "log.txt").find("nonexistent_camstick_path"), std::string::npos);  // ls's stderr
  options.environment = {"CAMSTICK_SPAWN_TEST=seen"};
  run_process("/usr/bin/env", {}, options);
  EXPECT_NE(read(dir.path() / "log.txt").find("CAMSTICK_SPAWN_TEST=seen\n"), std::string::npos);
}

TEST(Spawn, StopRequestTerminatesTheChildAndThrowsInterrupted) {
  clear_stop_request();
  const int pid = start_process("/bin/sleep", {"30"});
  request_stop(SIGINT);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(wait_process(pid), Interrupted);
  // The child was reaped: it no longer exists.
  EXPECT_NE(::kill(pid, 0), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  clear_stop_request();
}

TEST(Interrupt, FlagIsSetByTheSignalAndThrowsAtTheNextCheck) {
  clear_stop_request();
  install_interrupt_handlers();
  EXPECT_NO_THROW(throw_if_interrupted());
  ::raise(SIGTERM);  // handled: the process continues
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(stop_signal(), SIGTERM);
  try {
    throw_if_interrupted();
    FAIL();
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal_number(), SIGTERM);
    EXPECT_STREQ(e.what(), "interrupted by SIGTERM");
  }
  clear_stop_request();
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace camstick::system
