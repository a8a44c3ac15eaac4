#include "drivers/live/output_writer.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>

#include "core/io/output_set.h"

namespace camstick::drivers {

OutputWriter::OutputWriter(std::filesystem::path directory, std::string command, std::string tum_header,
                           std::string csv_header, bool with_images, double period_s)
    : directory_(std::move(directory)),
      command_(std::move(command)),
      tum_(std::move(tum_header)),
      csv_(std::move(csv_header)),
      with_images_(with_images),
      period_s_(period_s) {
  write_all();  // a directory that may not be replaced is refused now, not in 10 s
  thread_ = std::thread([this] { run(); });
}

OutputWriter::~OutputWriter() {
  if (thread_.joinable()) {
    try {
      stop();
    } catch (...) {
      // A destructor must not throw; stop() was the place to see the error.
    }
  }
}

void OutputWriter::hand_over(std::string tum_rows, std::string csv_rows, std::string summary_yaml) {
  std::lock_guard<std::mutex> lock(mutex_);
  new_tum_ += tum_rows;
  new_csv_ += csv_rows;
  new_summary_ = std::move(summary_yaml);
}

void OutputWriter::run() {
  // The callbacks come first: this thread runs at the lowest priority (nice 19, which
  // needs no privilege; Linux applies nice per thread), and a rewrite, which grows with
  // the run, waits at least kPausePerWrite times as long as the last one took, so that it
  // never takes more than about 5 % of a core.
  constexpr double kPausePerWrite = 20.0;
  ::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 19);
  double wait_s = period_s_;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait_for(lock, std::chrono::duration<double>(wait_s), [this] { return stopping_; });
    tum_ += std::exchange(new_tum_, {});
    csv_ += std::exchange(new_csv_, {});
    if (!new_summary_.empty()) summary_ = std::exchange(new_summary_, {});
    const bool last = stopping_;
    lock.unlock();
    try {
      const auto start = std::chrono::steady_clock::now();
      write_all();
      const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      wait_s = std::max(period_s_, kPausePerWrite * took_s);
    } catch (const std::exception& e) {
      lock.lock();
      error_ = e.what();
      return;
    }
    lock.lock();
    if (last) return;
  }
}

void OutputWriter::write_all() {
  // Written at shutdown too: SIGINT asks the node to stop and keep what it fused.
  io::OutputRules rules;
  rules.commit_after_stop = true;
  io::OutputSet set(directory_, command_, rules);
  set.write("camera.tum", tum_);
  if (with_images_) set.write("groundtruth_per_image.csv", csv_);
  if (!summary_.empty()) set.write("node.yaml", summary_);
  set.commit();
}

void OutputWriter::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (!error_.empty()) throw std::runtime_error("writing the node outputs: " + error_);
}

}  // namespace camstick::drivers
