#pragma once
/// The HIL's hold on its own thread and on the node under test, whatever the middleware:
/// a thread pinned to one CPU for a scope, and a guard that stops the node when a run ends
/// early.
#include <fmt/format.h>
#include <sched.h>
#include <sys/types.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "drivers/live/process.h"

namespace camstick::drivers {

/// Pins the calling thread to `cpu` (-1: nothing) for its life; the affinity it had is
/// restored at the end (the caller may be a test process).
class PinnedThread {
 public:
  explicit PinnedThread(int cpu) {
    if (cpu < 0) return;
    if (sched_getaffinity(0, sizeof previous_cpus_, &previous_cpus_) != 0) {
      throw std::runtime_error(fmt::format("hil: reading the CPU affinity failed: {}", std::strerror(errno)));
    }
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    if (sched_setaffinity(0, sizeof one, &one) != 0) {
      throw std::runtime_error(fmt::format("hil: pinning to CPU {} failed: {}", cpu, std::strerror(errno)));
    }
    pinned_ = true;
  }
  ~PinnedThread() {
    if (pinned_) sched_setaffinity(0, sizeof previous_cpus_, &previous_cpus_);
  }
  PinnedThread(const PinnedThread&) = delete;
  PinnedThread& operator=(const PinnedThread&) = delete;

 private:
  cpu_set_t previous_cpus_;
  bool pinned_ = false;
};

/// Stops the node under test when the run ends early.
struct NodeGuard {
  pid_t pid;
  bool running = true;
  ~NodeGuard() {
    if (running) stop_process(pid, 5.0);
  }
};

}  // namespace camstick::drivers
