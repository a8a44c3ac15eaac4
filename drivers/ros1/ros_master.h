#pragma once
/// A roscore of our own on a free port of the loopback, for the HIL and the tests. Plain C++.
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>

namespace camstick::drivers {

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
