#pragma once
/// Atomic file writes: the content goes to a temporary file beside the target, is
/// flushed and fsynced, and is renamed over the target (the directory fsynced after), so
/// an interrupted run or a power cut never leaves a half file that looks whole. Parent
/// directories are created.
#include <filesystem>
#include <string>

namespace camstick::io {

/// Writes `content` to `path` atomically; throws std::runtime_error naming the path on
/// any I/O failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// The same for a file that another library writes by name (librosbag): path() is a
/// temporary beside the target; commit() fsyncs it and renames it over the target; an
/// AtomicFileTarget destroyed without commit() (an exception, Ctrl-C) removes it.
class AtomicFileTarget {
 public:
  explicit AtomicFileTarget(std::filesystem::path target);
  ~AtomicFileTarget();
  AtomicFileTarget(const AtomicFileTarget&) = delete;
  AtomicFileTarget& operator=(const AtomicFileTarget&) = delete;

  const std::filesystem::path& path() const { return temporary_; }
  void commit();

 private:
  std::filesystem::path target_, temporary_;
  bool committed_ = false;
};

/// Reads a whole file; throws InputError "PATH: cannot open (missing file?)" when absent and
/// "PATH: is a directory (expected a file)" for a directory.
std::string read_file(const std::filesystem::path& path);

}  // namespace camstick::io
