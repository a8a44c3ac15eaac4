#pragma once
/// How outputs name a file without naming the machine they were made on: relative to a
/// base directory (the source tree, the working directory) when the file lies below it.
#include <filesystem>
#include <string>

namespace camstick::io {

/// `file` made absolute (against the working directory) and normalised lexically (a ".."
/// after a symbolic link is taken as written); relative to `base` when it lies below it.
std::string relative_if_below(const std::filesystem::path& file, const std::filesystem::path& base);

}  // namespace camstick::io
