#pragma once
/// SHA-256 of files and strings (OpenSSL), as lowercase hex, for the manifests that name
/// every input and output of a run (core/io/output_set.h).
#include <filesystem>
#include <string>

namespace camstick::io {

/// SHA-256 of `bytes`, 64 hex digits.
std::string sha256_hex(const std::string& bytes);

/// SHA-256 of the file's content; throws InputError "PATH: cannot open" when unreadable.
std::string sha256_file_hex(const std::filesystem::path& path);

}  // namespace camstick::io
