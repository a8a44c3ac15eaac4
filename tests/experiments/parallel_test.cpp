#include "experiments/parallel.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "core/io/atomic_file.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick::experiments {
namespace {

TEST(ParallelFor, EveryTaskOnceInItsSlotForAnyJobCount) {
  for (int jobs : {1, 2, 5}) {
    std::vector<int> slots(1000, 0);
    parallel_for(slots.size(), jobs, [&](std::size_t i) { slots[i] += static_cast<int>(i); });
    std::vector<int> expected(1000);
    std::iota(expected.begin(), expected.end(), 0);
    EXPECT_EQ(slots, expected) << jobs << " jobs";
  }
}

TEST(ParallelFor, RethrowsTheLowestFailingIndex) {
  for (int jobs : {1, 2, 4}) {
    try {
      parallel_for(100, jobs, [](std::size_t i) {
        if (i == 37 || i == 38 || i == 90) throw std::runtime_error("task " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 37") << jobs << " jobs";
    }
  }
}

TEST(ParallelFor, NestedPoolsComputeOnTheOutermostJobCount) {
  // Each leaf task counts the threads computing at once (a sleep makes overlaps likely;
  // the assertion is on the count, not on time): jobs, not jobs^2.
  for (int jobs : {1, 2, 3}) {
    std::atomic<int> computing{0}, most{0};
    std::vector<int> sums(6, 0);
    parallel_for(sums.size(), jobs, [&](std::size_t i) {
      std::vector<int> inner(5, 0);
      parallel_for(inner.size(), jobs, [&](std::size_t k) {
        const int now = ++computing;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        --computing;
        inner[k] = static_cast<int>(k);
      });
      sums[i] = std::accumulate(inner.begin(), inner.end(), 0);
    });
    EXPECT_EQ(sums, std::vector<int>(6, 10)) << jobs << " jobs";
    EXPECT_LE(most.load(), jobs) << jobs << " jobs";
  }
}

TEST(ParallelFor, AThreadWaitingForAnothersValueLendsItsSlotToThatThreadsInnerPool) {
  // Two jobs: task 1 waits for a value; task 0 makes it, once task 1 waits, with an inner
  // pool whose first task needs the second to run beside it. Both slots are taken unless
  // the waiter gives its slot back: without that the inner pool's second task never
  // starts (its first one notes this after 20 s, and the pools then deadlock).
  std::promise<void> waiter_waits, second_started;
  std::shared_future<void> waiting_now = waiter_waits.get_future().share();
  std::shared_future<void> started = second_started.get_future().share();
  std::promise<int> made;
  std::shared_future<int> value = made.get_future().share();
  std::atomic<bool> ran_beside{true};
  parallel_for(2, 2, [&](std::size_t i) {
    if (i == 0) {
      waiting_now.wait();
      parallel_for(2, 2, [&](std::size_t k) {
        if (k == 1) {
          second_started.set_value();
        } else if (started.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
          ran_beside = false;
        }
      });
      made.set_value(42);
    } else {
      const WaitingForOthers waiting;
      waiter_waits.set_value();
      EXPECT_EQ(value.get(), 42);
    }
  });
  EXPECT_TRUE(ran_beside.load());
}

// The experiments run on the pool and so do their datasets and cases (sharing the run's
// cached datasets and hand-eye tables): the report must not depend on the job count.
TEST(ParallelReproduce, SameReportForOneAndTwoJobs) {
  const testing::TempDir dir;
  std::string reports[2];
  for (int jobs : {1, 2}) {
    const std::string out = (dir.path() / ("jobs" + std::to_string(jobs))).string();
    const auto r = testing::run_camstick(
        "reproduce --only E1,E2,E3,E4,E5,E6,E9,U1 --max-duration 6 --max-datasets 2 --no-figures "
        "--quiet --jobs " +
        std::to_string(jobs) + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    reports[jobs - 1] = io::read_file(out + "/paper_sim.json") + io::read_file(out + "/paper_sim.md");
  }
  // The command line (with its --jobs and --out) is part of the report: compare without it.
  const auto strip = [](std::string text) {
    for (const char* key : {"--jobs 1", "--jobs 2", "jobs1", "jobs2"}) {
      for (size_t at; (at = text.find(key)) != std::string::npos;) text.erase(at, std::string(key).size());
    }
    return text;
  };
  EXPECT_EQ(strip(reports[0]), strip(reports[1]));
  EXPECT_THAT(reports[0], ::testing::HasSubstr("\"E6\""));
}

}  // namespace
}  // namespace camstick::experiments
