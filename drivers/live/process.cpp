#include "drivers/live/process.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sched.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "core/system/spawn.h"

namespace camstick::drivers {

pid_t spawn_process(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                    const std::filesystem::path& stdout_file, const std::filesystem::path& stderr_file) {
  if (argv.empty()) throw std::invalid_argument("spawn_process: no program");
  system::SpawnOptions options;
  if (!stdout_file.empty()) options.stdout_file = stdout_file;
  if (!stderr_file.empty()) options.stderr_file = stderr_file;
  options.own_process_group = true;  // stopped with its children (roscore: rosmaster, rosout)
  for (const auto& [name, value] : env) options.environment.push_back(name + "=" + value);
  return system::start_process(system::find_program(argv[0]), {argv.begin() + 1, argv.end()}, options);
}

namespace {

int status_of(const system::SpawnResult& r) { return r.term_signal != 0 ? 128 + r.term_signal : r.exit_code; }

}  // namespace

int wait_process(pid_t pid, double timeout_s) {
  const auto result = system::wait_process_for(pid, timeout_s);
  return result ? status_of(*result) : -1;
}

int stop_process(pid_t pid, double grace_s) { return status_of(system::stop_process_group(pid, SIGINT, grace_s)); }

std::vector<int> allowed_cpus() {
  cpu_set_t cpus;
  std::vector<int> out;
  if (sched_getaffinity(0, sizeof cpus, &cpus) != 0) return out;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &cpus)) out.push_back(c);
  }
  return out;
}

int free_tcp_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot find a free TCP port");
  }
  socklen_t length = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(fd);
  return ntohs(address.sin_port);
}

bool port_accepts(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return ok;
}

}  // namespace camstick::drivers
