#include "drivers/ros1/ros_master.h"

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include "drivers/live/process.h"

namespace camstick::drivers {

RosMasterProcess::RosMasterProcess(double timeout_s) {
  std::random_device random;
  home_ = std::filesystem::temp_directory_path() /
          ("camstick_ros_" + std::to_string(::getpid()) + "_" + std::to_string(random()));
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
  return {{"ROS_MASTER_URI", uri_},
          {"ROS_HOSTNAME", "localhost"},
          {"ROS_HOME", home_.string()},
          {"ROS_LOG_DIR", (home_ / "log").string()}};
}

void RosMasterProcess::stop() {
  if (pid_ > 0) stop_process(pid_);
  pid_ = -1;
}

}  // namespace camstick::drivers
