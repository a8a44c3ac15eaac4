#pragma once
/// The worker pool that sweeps, the regression suite and the experiments share: runs
/// task(i) for i in [0, count) on `jobs` threads and returns once all have finished.
/// Each task writes only its own slot of a caller-owned result vector, so the results
/// come out in index order whatever the job count or the scheduling (same bytes as a
/// serial run, as long as each task is a function of its index alone). The first
/// exception by index is rethrown after every started task has ended; tasks not yet
/// started are skipped once one has thrown or once Ctrl-C set the stop flag
/// (core/system/interrupt.h): then parallel_for throws system::Interrupted.
#include <cstddef>
#include <functional>

namespace camstick::experiments {

namespace detail {
class ComputeSlots;  ///< parallel.cpp
}

/// Threads a pool uses when asked for `jobs` (<= 0: the machine's core count, at least 1).
int pool_jobs(int jobs);

/// Runs task(0) .. task(count - 1) on pool_jobs(jobs) threads (the calling thread is one
/// of them). Returns once every task ran. A parallel_for inside a task shares the
/// outermost one's `jobs` compute slots: however deep the nesting, at most that many
/// threads compute at once.
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& task);

/// Marks a scope in which the current thread waits for work of other pool threads (e.g.
/// a value another task is making): its compute slot, if it holds one, is free for them
/// meanwhile, and taken back at the end of the scope.
class WaitingForOthers {
 public:
  WaitingForOthers();
  ~WaitingForOthers();
  WaitingForOthers(const WaitingForOthers&) = delete;
  WaitingForOthers& operator=(const WaitingForOthers&) = delete;

 private:
  detail::ComputeSlots* slots_;  ///< the slots this thread gave back, or null outside a pool
};

}  // namespace camstick::experiments
