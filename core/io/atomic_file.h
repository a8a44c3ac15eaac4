#pragma once
/// Atomic file writes: the content goes to a temporary file beside the target, is
/// flushed, and is renamed over the target, so an interrupted run never leaves a half
/// file that looks whole. Parent directories are created.
#include <filesystem>
#include <string>

namespace camstick::io {

/// Writes `content` to `path` atomically; throws std::runtime_error naming the path on
/// any I/O failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// Reads a whole file; throws InputError "PATH: cannot open (missing file?)" when absent.
std::string read_file(const std::filesystem::path& path);

}  // namespace camstick::io
