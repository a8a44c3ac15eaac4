#include "drivers/ros1/process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace camstick::drivers {

pid_t spawn_process(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                    const std::filesystem::path& stdout_file, const std::filesystem::path& stderr_file) {
  std::map<std::string, std::string> merged;
  for (char** e = environ; *e; ++e) {
    const std::string entry(*e);
    const size_t eq = entry.find('=');
    if (eq != std::string::npos) merged[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  for (const auto& [k, v] : env) merged[k] = v;
  std::vector<std::string> env_strings;
  for (const auto& [k, v] : merged) env_strings.push_back(k + "=" + v);
  std::vector<char*> envp, args;
  for (std::string& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_copy = argv;
  for (std::string& s : argv_copy) args.push_back(s.data());
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stdout_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (!stderr_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(error));
  return pid;
}

int wait_process(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (r < 0 && errno != EINTR) return -2;
    if (std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int stop_process(pid_t pid, double grace_s) {
  ::kill(-pid, SIGINT);
  int status = wait_process(pid, grace_s);
  if (status == -1) {
    ::kill(-pid, SIGKILL);
    status = wait_process(pid, 5.0);
  }
  return status;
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

RosMasterProcess::RosMasterProcess(double timeout_s) {
  std::random_device random;
  home_ = std::filesystem::temp_directory_path() / ("camstick_ros_" + std::to_string(::getpid()) + "_" + std::to_string(random()));
  std::filesystem::create_directories(home_);
  const int port = free_tcp_port();
  uri_ = "http://localhost:" + std::to_string(port);
  pid_ = spawn_process({"roscore", "-p", std::to_string(port)}, environment(), home_ / "roscore.log",
                       home_ / "roscore.log.err");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!port_accepts(port)) {
    if (wait_process(pid_, 0.0) != -1 || std::chrono::steady_clock::now() >= deadline) {
      std::ifstream log(home_ / "roscore.log.err");
      std::stringstream text;
      text << log.rdbuf();
      stop();
      throw std::runtime_error("roscore did not answer on " + uri_ + ": " + text.str().substr(0, 400));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

RosMasterProcess::~RosMasterProcess() {
  stop();
  std::error_code ignored;
  std::filesystem::remove_all(home_, ignored);
}

std::map<std::string, std::string> RosMasterProcess::environment() const {
  return {{"ROS_MASTER_URI", uri_}, {"ROS_HOSTNAME", "localhost"}, {"ROS_HOME", home_.string()},
          {"ROS_LOG_DIR", (home_ / "log").string()}};
}

void RosMasterProcess::stop() {
  if (pid_ > 0) stop_process(pid_);
  pid_ = -1;
}

}  // namespace camstick::drivers
