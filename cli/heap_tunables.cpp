#include "cli/heap_tunables.h"

#include <sys/auxv.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace camstick::cli {
namespace {

// Each "name=value"; see the header for why.
constexpr const char* kTunables[] = {"glibc.malloc.hugetlb=1", "glibc.malloc.mmap_max=0",
                                     "glibc.malloc.trim_threshold=1099511627776", "glibc.malloc.arena_max=1"};
// The pid of the process that executed the tuned image, and the user's GLIBC_TUNABLES.
constexpr const char* kMarker = "CAMSTICK_HEAP_TUNABLES_EXEC_PID";
constexpr const char* kUserTunables = "CAMSTICK_USER_GLIBC_TUNABLES";

/// Whether the colon-separated `tunables` set the tunable `name`.
bool names(const std::string& tunables, const std::string& name) {
  size_t start = 0;
  while (start <= tunables.size()) {
    size_t end = tunables.find(':', start);
    if (end == std::string::npos) end = tunables.size();
    const std::string entry = tunables.substr(start, end - start);
    if (entry.substr(0, entry.find('=')) == name) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

bool add_heap_tunables() {
  if (getauxval(AT_SECURE) != 0) return false;
  const char* previous = std::getenv("GLIBC_TUNABLES");
  const std::string before = previous ? previous : "";
  std::string tuned = before;
  for (const std::string tunable : kTunables) {
    if (names(before, tunable.substr(0, tunable.find('=')))) continue;
    tuned += (tuned.empty() ? "" : ":") + tunable;
  }
  if (tuned == before) return false;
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

void reexec_with_heap_tunables(char** argv) {
  // The process is named after the executed file (camstick-main, or "exe" after an exec of
  // /proc/self/exe); users and tools look for the name they typed.
  const std::string name = argv[0] ? argv[0] : "camstick";
  prctl(PR_SET_NAME, name.substr(name.find_last_of('/') + 1).c_str());
  if (const char* marker = std::getenv(kMarker); marker && std::to_string(getpid()) == marker) {
    restore_user_tunables();
    return;
  }
  if (!add_heap_tunables()) return;
  execv("/proc/self/exe", argv);
  // Not executed (e.g. no /proc): go on as before, with the environment as it was.
  restore_user_tunables();
}

}  // namespace camstick::cli
