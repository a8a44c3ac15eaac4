#pragma once
// The ROS test binary's shared pieces: one roscore for the whole binary, started on a free
// port the first time a test needs it and stopped (by its id) at the end; this process's
// ROS client on it.
#include <map>
#include <string>

namespace camstick::testing {

/// The master URI of the binary's roscore (started on first use).
const std::string& shared_master_uri();
/// ROS_MASTER_URI, ROS_HOSTNAME, ROS_HOME for children on that master.
std::map<std::string, std::string> shared_master_environment();

}  // namespace camstick::testing
