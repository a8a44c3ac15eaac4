#pragma once
// What the ROS 2 node tests share: reading a file, waiting for a condition, waiting for the
// node to see a publisher.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "drivers/ros2/fastdds/fastdds_participant.h"

namespace camstick::drivers::testing {

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Polls `done` every 20 ms for up to timeout_s.
template <typename Predicate>
bool wait_until(Predicate done, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

/// Waits up to timeout_s until the node's diagnostics (read on `participant`) say that it is
/// matched with a publisher on each of `dds_topics` ("rt/tf"): Fast DDS may know the node's
/// readers well before the node knows the writers, and what is sent before is resent only
/// at a heartbeat. The node should publish diagnostics often (diagnostics_period_s: 0.1).
inline bool wait_for_node_publishers(ros2::fastdds::Participant& participant,
                                     const std::vector<std::string>& dds_topics, double timeout_s) {
  std::mutex mutex;
  bool matched = false;
  ros2::fastdds::Subscription<ros2::msg::DiagnosticArray> diagnostics(
      participant, "/diagnostics", {100, true, false}, [&](const ros2::msg::DiagnosticArray& m) {
        std::size_t with_publisher = 0;
        for (const ros2::msg::DiagnosticStatus& status : m.status) {
          for (const ros2::msg::KeyValue& kv : status.values) {
            for (const std::string& topic : dds_topics) {
              if (kv.key == "publishers_" + topic && kv.value != "0") ++with_publisher;
            }
          }
        }
        std::lock_guard<std::mutex> lock(mutex);
        matched = matched || with_publisher == dds_topics.size();
      });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (matched) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace camstick::drivers::testing
