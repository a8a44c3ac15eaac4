#pragma once
/// Child processes of the drivers (a ROS master, the node under test of a HIL), through
/// core/system/spawn.h: an argument vector (never a shell string), each child in a process
/// group of its own so that it and its children (roscore starts rosmaster and rosout) are
/// stopped together by its id; the CPUs this process may run on; free TCP ports on the
/// loopback. Middleware-free: the ROS 1 and ROS 2 drivers share it.
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace camstick::drivers {

/// Spawns argv[0] (found in PATH, system::find_program) with the parent's environment changed by `env`
/// (NAME -> value); stdout and stderr go to the given files (empty: inherited).
pid_t spawn_process(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                    const std::filesystem::path& stdout_file = {}, const std::filesystem::path& stderr_file = {});
/// Waits up to timeout_s (s) for the child; its exit status (128 + signal when killed),
/// or -1 when it is still running.
int wait_process(pid_t pid, double timeout_s);
/// SIGINT to the child's process group, then SIGKILL after grace_s; returns the status.
int stop_process(pid_t pid, double grace_s = 5.0);

/// The CPUs this process (its calling thread) may run on: its affinity mask, in order.
std::vector<int> allowed_cpus();

/// A TCP port on localhost that was free a moment ago.
int free_tcp_port();
/// True when something accepts TCP connections on localhost:port.
bool port_accepts(int port);

}  // namespace camstick::drivers
