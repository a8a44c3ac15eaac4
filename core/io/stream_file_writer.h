#pragma once
/// A dataset's stream files written line by line, for a producer that cannot hold a whole
/// recording (the ROS 2 import): tracking/*.tum (tum.h), tracking/imu_<d>.csv
/// (imu_csv.h) and images/images.csv (dataset_io.h), each in exactly the text the
/// whole-file writers produce, through the same line functions. Lines go through a
/// buffer of `kBufferBytes`; memory does not grow with the file.
///
/// These files are not atomic on their own: write them into an output set's staging
/// directory (core/io/output_set.h), which appears whole at commit() or not at all.
/// Every sample must come after the previous one (t_s strictly increasing, as the readers
/// require): an earlier or equal stamp is std::logic_error (the caller orders and counts).
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/io/dataset.h"

namespace camstick::io {

/// One text file appended to through a buffer; std::runtime_error naming the file when it
/// cannot be created or written.
class LineFileWriter {
 public:
  static constexpr std::size_t kBufferBytes = 1 << 20;
  /// Creates (truncates) `path`, its parent directories too, and writes `head`.
  LineFileWriter(std::filesystem::path path, const std::string& head);
  ~LineFileWriter();
  LineFileWriter(const LineFileWriter&) = delete;
  LineFileWriter& operator=(const LineFileWriter&) = delete;

  /// The buffer to append one line to; flushed when it holds kBufferBytes.
  std::string& buffer() { return buffer_; }
  void line_added();
  /// Flushes and closes the file (std::runtime_error on a write error).
  void close();
  const std::filesystem::path& path() const { return path_; }
  long lines() const { return lines_; }

 private:
  void flush();
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  long lines_ = 0;
};

/// tracking/controller_<k>.tum (or any TUM file) pose by pose.
class TumStreamWriter {
 public:
  TumStreamWriter(const std::filesystem::path& path, const std::string& header_comment)
      : file_(path, format_tum_header(header_comment)) {}
  void add(const StampedPose& sample);
  void close() { file_.close(); }
  long poses() const { return file_.lines(); }

 private:
  LineFileWriter file_;
  double last_t_s_ = 0.0;
};

/// tracking/imu_<d>.csv sample by sample.
class ImuCsvStreamWriter {
 public:
  ImuCsvStreamWriter(const std::filesystem::path& path, const std::string& origin);
  void add(const ImuSample& sample);
  void close() { file_.close(); }
  long samples() const { return file_.lines(); }

 private:
  LineFileWriter file_;
  double last_t_s_ = 0.0;
};

/// images/images.csv image by image.
class ImagesCsvStreamWriter {
 public:
  explicit ImagesCsvStreamWriter(const std::filesystem::path& path);
  void add(const ImageStamp& image);
  void close() { file_.close(); }
  long images() const { return file_.lines(); }

 private:
  LineFileWriter file_;
  double last_t_s_ = 0.0;
};

}  // namespace camstick::io
