#include "cli/heap_tunables.h"

#include <sys/auxv.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace camstick::cli {
namespace {

// Each "name=value" and the environment variable glibc also reads it from; see the
// header for why.
struct Tunable {
  const char* setting;
  const char* alias;  ///< or null
};
constexpr Tunable kTunables[] = {{"glibc.malloc.hugetlb=1", nullptr},
                                 {"glibc.malloc.mmap_max=0", "MALLOC_MMAP_MAX_"},
                                 {"glibc.malloc.trim_threshold=1099511627776", "MALLOC_TRIM_THRESHOLD_"},
                                 {"glibc.malloc.arena_max=1", "MALLOC_ARENA_MAX"}};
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
  for (const Tunable& tunable : kTunables) {
    const std::string setting = tunable.setting;
    if (names(before, setting.substr(0, setting.find('='))) || (tunable.alias && std::getenv(tunable.alias))) continue;
    tuned += (tuned.empty() ? "" : ":") + setting;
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
