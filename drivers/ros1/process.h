#pragma once
/// Child processes for the ROS tooling (roscore, the node under test), through
/// core/system/spawn.h: an argument vector (never a shell string), each child in a process
/// group of its own so that it and its children (roscore starts rosmaster and rosout) are
/// stopped together by its id; and a roscore of our own on a free port. Plain C++.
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

/// A roscore of our own on a free port, ROS_HOME in a fresh temporary directory; the
/// destructor stops it (by its process group id).
class RosMasterProcess {
 public:
  /// Starts it and waits until it answers (InputError-free: std::runtime_error after
  /// timeout_s, with the end of its log).
  explicit RosMasterProcess(double timeout_s = 30.0);
  ~RosMasterProcess();
  RosMasterProcess(const RosMasterProcess&) = delete;
  RosMasterProcess& operator=(const RosMasterProcess&) = delete;

  const std::string& uri() const { return uri_; }
  /// ROS_MASTER_URI, ROS_HOSTNAME=localhost and ROS_HOME for the children that use it.
  std::map<std::string, std::string> environment() const;
  /// Stops it now (the destructor then does nothing).
  void stop();

 private:
  std::filesystem::path home_;
  std::string uri_;
  pid_t pid_ = -1;
};

}  // namespace camstick::drivers
