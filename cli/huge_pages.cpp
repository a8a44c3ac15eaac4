#include "cli/huge_pages.h"

#include <sys/auxv.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace camstick::cli {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";
// The pid of the process that executed the tuned image, and the user's GLIBC_TUNABLES.
constexpr const char* kMarker = "CAMSTICK_HUGE_PAGES_EXEC_PID";
constexpr const char* kUserTunables = "CAMSTICK_USER_GLIBC_TUNABLES";

}  // namespace

bool add_huge_pages_tunable() {
  if (getauxval(AT_SECURE) != 0) return false;
  const char* previous = std::getenv("GLIBC_TUNABLES");
  const std::string before = previous ? previous : "";
  if (before.find(kTunable) != std::string::npos) return false;
  const std::string tuned = (before.empty() ? "" : before + ":") + kTunable + "=1";
  if (previous) setenv(kUserTunables, previous, 1);
  setenv(kMarker, std::to_string(getpid()).c_str(), 1);
  setenv("GLIBC_TUNABLES", tuned.c_str(), 1);
  return true;
}

void restore_user_tunables() {
  if (const char* user = std::getenv(kUserTunables)) {
    setenv("GLIBC_TUNABLES", user, 1);
  } else {
    unsetenv("GLIBC_TUNABLES");
  }
  unsetenv(kUserTunables);
  unsetenv(kMarker);
}

void reexec_with_huge_pages(char** argv) {
  // The process is named after the executed file (camstick-main, or "exe" after an exec of
  // /proc/self/exe); users and tools look for the name they typed.
  const std::string name = argv[0] ? argv[0] : "camstick";
  prctl(PR_SET_NAME, name.substr(name.find_last_of('/') + 1).c_str());
  if (const char* marker = std::getenv(kMarker); marker && std::to_string(getpid()) == marker) {
    restore_user_tunables();
    return;
  }
  if (!add_huge_pages_tunable()) return;
  execv("/proc/self/exe", argv);
  // Not executed (e.g. no /proc): go on as before, with the environment as it was.
  restore_user_tunables();
}

}  // namespace camstick::cli
