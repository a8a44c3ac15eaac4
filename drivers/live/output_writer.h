#pragma once
/// Rewrites the node's output files in a thread of its own, so that formatting and
/// writing never delay the callbacks: the caller hands over the text produced since the
/// last hand-over (append-only rows) and a summary; the writer appends them to its copy
/// and rewrites the directory as one output set (core/io/output_set.h: all files or
/// none) at construction, at most every period_s (longer when a rewrite takes more than
/// 5 % of it: the set grows with the run), and once more at stop(), from a thread at the
/// lowest priority. Files:
/// camera.tum, groundtruth_per_image.csv (when images are expected), node.yaml.
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

namespace camstick::drivers {

class OutputWriter {
 public:
  /// `command` goes into each set's manifest. Throws InputError at once when `directory`
  /// may not be replaced (a non-empty directory that is not an output set).
  OutputWriter(std::filesystem::path directory, std::string command, std::string tum_header, std::string csv_header,
               bool with_images, double period_s);
  ~OutputWriter();
  OutputWriter(const OutputWriter&) = delete;
  OutputWriter& operator=(const OutputWriter&) = delete;

  void hand_over(std::string tum_rows, std::string csv_rows, std::string summary_yaml);
  /// Writes what was handed over and joins the thread; rethrows a write failure.
  void stop();

 private:
  void run();
  void write_all();

  std::filesystem::path directory_;
  std::string command_;
  std::string tum_, csv_, summary_;
  bool with_images_;
  double period_s_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string new_tum_, new_csv_, new_summary_;
  bool stopping_ = false;
  std::string error_;
  std::thread thread_;
};

}  // namespace camstick::drivers
