// camstick's launcher: executes the program, camstick-main beside it, with camstick's
// malloc tunables (cli/heap_tunables.h). It exists because glibc reads its tunables only at start-up and
// the program loads about 200 shared libraries (OpenCV, Ceres, ROS, OSMesa, MPI), about
// 0.3 s on the development VM: a program that executed itself again to set the tunable
// paid that twice on every command. This launcher links only the C and C++ runtimes.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "cli/heap_tunables.h"

namespace {

constexpr const char* kProgram = "camstick-main";

/// The directory of this executable: from /proc/self/exe, else from argv[0] when it is a
/// path; empty when neither says (argv[0] found on PATH without /proc: the current
/// directory could hold another program, so it is not guessed).
std::string own_directory(const char* argv0) {
  std::string path(4096, '\0');
  const ssize_t n = readlink("/proc/self/exe", path.data(), path.size() - 1);
  if (n > 0) {
    path.resize(static_cast<size_t>(n));
  } else {
    path = argv0 ? argv0 : "";
  }
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

}  // namespace

int main(int, char** argv) {
  const std::string directory = own_directory(argv[0]);
  if (directory.empty()) {
    std::fprintf(stderr, "camstick: failure: cannot find this launcher's directory (no /proc/self/exe, and argv[0] is "
                         "not a path), so not %s beside it\n", kProgram);
    return 1;
  }
  const std::string program = directory + kProgram;
  const bool tuned = camstick::cli::add_heap_tunables();
  execv(program.c_str(), argv);
  const int error = errno;
  if (tuned) camstick::cli::restore_user_tunables();
  std::fprintf(stderr, "camstick: failure: cannot execute %s: %s (it is built beside this launcher)\n",
               program.c_str(), std::strerror(error));
  return 1;
}
