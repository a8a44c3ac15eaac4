#include "drivers/ros1/output_writer.h"

#include <chrono>
#include <stdexcept>
#include <utility>

#include "core/io/atomic_file.h"

namespace camstick::drivers {

OutputWriter::OutputWriter(std::filesystem::path directory, std::string tum_header, std::string csv_header,
                           bool with_images, double period_s)
    : directory_(std::move(directory)),
      tum_(std::move(tum_header)),
      csv_(std::move(csv_header)),
      with_images_(with_images),
      period_s_(period_s) {
  std::filesystem::create_directories(directory_);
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
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait_for(lock, std::chrono::duration<double>(period_s_), [this] { return stopping_; });
    tum_ += std::exchange(new_tum_, {});
    csv_ += std::exchange(new_csv_, {});
    if (!new_summary_.empty()) summary_ = std::exchange(new_summary_, {});
    const bool last = stopping_;
    lock.unlock();
    try {
      write_all();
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
  io::write_file_atomically(directory_ / "camera.tum", tum_);
  if (with_images_) io::write_file_atomically(directory_ / "groundtruth_per_image.csv", csv_);
  if (!summary_.empty()) io::write_file_atomically(directory_ / "node.yaml", summary_);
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
