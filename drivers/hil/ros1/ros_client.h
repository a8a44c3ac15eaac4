#pragma once
/// The ROS 1 side of a HIL process: its own ROS client, and a listener of the node's
/// diagnostics. Plain C++ interface.
#include <functional>
#include <string>
#include <vector>

#include "drivers/hil/hil.h"

namespace camstick::drivers {

/// This process's own ROS client (player, recorder, tests), started once per process on
/// `master_uri` (std::runtime_error for a second, different URI).
void start_ros_client(const std::string& master_uri);

/// The node's diagnostics as they arrive, for the HIL and the tests.
class DiagnosticsListener {
 public:
  explicit DiagnosticsListener(const std::string& topic = "/diagnostics");
  ~DiagnosticsListener();
  DiagnosticsListener(const DiagnosticsListener&) = delete;
  DiagnosticsListener& operator=(const DiagnosticsListener&) = delete;
  /// Waits up to timeout_s for a record that `match` accepts; returns it, or nullptr.
  bool wait_for(const std::function<bool(const DiagnosticRecord&)>& match, double timeout_s, DiagnosticRecord* found);
  std::vector<DiagnosticRecord> records() const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace camstick::drivers
