#include "experiments/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/system/interrupt.h"

namespace camstick::experiments {

int pool_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace detail {

/// The compute slots of the outermost parallel_for. Pools nested in its tasks (an
/// experiment's datasets inside reproduce's experiments) run their tasks on the same
/// slots, so that all of them together keep `jobs` threads computing, not jobs^2, and a
/// pool's long task does not wait behind the pools that happened to start first. A thread
/// that waits (for its pool's other threads, or for a value another thread is making)
/// gives its slot back meanwhile.
class ComputeSlots {
 public:
  explicit ComputeSlots(int count) : free_(count) {}
  void acquire() {
    std::unique_lock<std::mutex> lock(mutex_);
    available_.wait(lock, [&] { return free_ > 0; });
    --free_;
  }
  void release() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      ++free_;
    }
    available_.notify_one();
  }

 private:
  std::mutex mutex_;
  std::condition_variable available_;
  int free_;
};

}  // namespace detail

namespace {

using detail::ComputeSlots;

/// The slots of the pool this thread computes in, while it holds one of them.
thread_local ComputeSlots* t_slots = nullptr;

/// Holds one of `slots` for this thread from construction to destruction.
class HeldSlot {
 public:
  explicit HeldSlot(ComputeSlots& slots) : slots_(slots), previous_(t_slots) {
    slots_.acquire();
    t_slots = &slots_;
  }
  ~HeldSlot() {
    t_slots = previous_;
    slots_.release();
  }
  HeldSlot(const HeldSlot&) = delete;
  HeldSlot& operator=(const HeldSlot&) = delete;

 private:
  ComputeSlots& slots_;
  ComputeSlots* previous_;
};

}  // namespace

WaitingForOthers::WaitingForOthers() : slots_(t_slots) {
  if (slots_) slots_->release();
}

WaitingForOthers::~WaitingForOthers() {
  if (slots_) slots_->acquire();
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& task) {
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(pool_jobs(jobs)), count);
  // The outermost pool makes the slots and this thread takes one; a nested pool's caller
  // already holds one of its pool's.
  std::optional<ComputeSlots> own_slots;
  std::optional<HeldSlot> caller_slot;
  if (!t_slots) {
    own_slots.emplace(pool_jobs(jobs));
    caller_slot.emplace(*own_slots);
  }
  ComputeSlots& slots = *t_slots;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::size_t failed_index = count;
  std::exception_ptr failure;
  const auto run = [&](std::size_t i) {
    try {
      task(i);
    } catch (...) {
      // Keep the exception of the lowest index, so the error is the same for any job count
      // whenever the failing tasks are the same.
      std::lock_guard<std::mutex> lock(mutex);
      if (i < failed_index) {
        failed_index = i;
        failure = std::current_exception();
      }
      failed.store(true);
    }
  };
  const auto more = [&] { return !failed.load() && !system::stop_requested(); };
  // The other threads take a slot for each task (so that slots pass between pools as
  // their tasks end); the calling thread computes on the slot it holds.
  const auto worker = [&] {
    while (more()) {
      const HeldSlot held(slots);
      if (!more()) return;  // the slot may have come after a failure or Ctrl-C
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      run(i);
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  while (more()) {
    const std::size_t i = next.fetch_add(1);
    if (i >= count) break;
    run(i);
  }
  if (!pool.empty()) {
    const WaitingForOthers waiting;
    for (std::thread& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  system::throw_if_interrupted();
}

}  // namespace camstick::experiments
