#include "core/io/output_set.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/errors.h"
#include "core/io/file_hash.h"
#include "core/io/relative_path.h"
#include "core/version.h"

namespace camstick::io {
namespace fs = std::filesystem;
namespace {

void fsync_path(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot open for fsync: " + std::strerror(errno));
  const int r = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  if (r != 0) throw std::runtime_error(path.string() + ": fsync failed: " + std::strerror(saved));
}

/// Every regular file under `root`, as paths relative to it, sorted.
std::vector<std::string> files_under(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) out.push_back(entry.path().lexically_relative(root).generic_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

/// Removes `.NAME.tmp.PID` siblings whose process is gone (a run killed by SIGKILL or a
/// power cut cannot clean up after itself; the next run does).
void remove_abandoned_staging(const fs::path& directory) {
  const fs::path parent = directory.parent_path().empty() ? fs::path(".") : directory.parent_path();
  const std::string prefix = "." + directory.filename().string() + ".tmp.";
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(parent, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (end && *end == '\0' && !process_alive(pid)) fs::remove_all(entry.path(), error);
  }
}

}  // namespace

bool is_output_set(const fs::path& directory) {
  std::ifstream in(directory / kManifestFile);
  if (!in) return false;
  try {
    const nlohmann::json manifest = nlohmann::json::parse(in);
    return manifest.is_object() && manifest.value("written_by", "") == "camstick";
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

std::vector<std::string> output_set_files(const fs::path& directory) {
  std::vector<std::string> out;
  std::ifstream in(directory / kManifestFile);
  if (!in) return out;
  try {
    const nlohmann::json manifest = nlohmann::json::parse(in);
    for (const auto& file : manifest.at("outputs")) out.push_back(file.at("path").get<std::string>());
  } catch (const nlohmann::json::exception&) {
    out.clear();
  }
  return out;
}

OutputSet::OutputSet(fs::path directory, std::string command, Existing existing)
    : directory_(std::move(directory)), command_(std::move(command)), existing_(existing) {
  if (directory_.empty()) throw InputError("output directory: empty path");
  // "out/", "." and "a/.." name a directory by its real name, so the sibling is a sibling.
  directory_ = fs::weakly_canonical(fs::absolute(directory_));
  if (directory_.filename().empty()) directory_ = directory_.parent_path();
  if (directory_ == directory_.root_path()) throw InputError("output directory: / cannot be an output set");
  std::error_code error;
  if (fs::exists(directory_, error)) {
    if (!fs::is_directory(directory_)) {
      throw InputError(directory_.string() + ": exists and is not a directory (expected an output directory)");
    }
    const bool empty = fs::is_empty(directory_, error);
    if (fs::exists(directory_ / ".git")) {
      throw InputError(directory_.string() + ": is a git work tree; refusing to make it an output set (choose a subdirectory)");
    }
    if (existing_ == Existing::replace && !empty && !is_output_set(directory_)) {
      throw InputError(directory_.string() +
                       ": exists, is not empty and is not a camstick output set (no manifest.json); refusing to "
                       "replace it (choose another --out or remove it)");
    }
  }
  const fs::path parent = directory_.parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  remove_abandoned_staging(directory_);
  staging_ = (parent.empty() ? fs::path(".") : parent) /
             ("." + directory_.filename().string() + ".tmp." + std::to_string(static_cast<long>(::getpid())));
  fs::remove_all(staging_, error);
  fs::create_directory(staging_);
}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code error;
  fs::remove_all(staging_, error);
}

fs::path OutputSet::path(const std::string& relative) const {
  const fs::path p = staging_ / relative;
  fs::create_directories(p.parent_path());
  return p;
}

void OutputSet::write(const std::string& relative, const std::string& content) {
  const fs::path p = path(relative);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(p.string() + ": cannot open for writing");
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  if (!out) throw std::runtime_error(p.string() + ": write failed (disk full?)");
}

void OutputSet::add_input(const fs::path& input) {
  if (fs::is_directory(input)) {
    // A dataset: its metadata, streams and tables; not the images (large, and named with
    // their stamps by images/images.csv, which is hashed); of a nested set (fused/,
    // vision/, rendered images/) its manifest, which holds the hash of each of its files.
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(input); it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && it.depth() >= 0 && is_output_set(it->path())) {
        it.disable_recursion_pending();
        files.push_back(it->path() / kManifestFile);
        continue;
      }
      const std::string extension = it->path().extension().string();
      if (it->is_regular_file() && extension != ".png" && extension != ".jpg") files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) add_input_file(file);
    return;
  }
  add_input_file(input);
}

void OutputSet::add_input_file(const fs::path& file) {
  // A file named twice (a scenario several experiments read) is listed, and hashed, once.
  // As a command line names it, so that a manifest does not name the machine it was made on.
  const std::string name = relative_if_below(file, fs::current_path());
  for (const auto& [path, hash] : inputs_) {
    if (path == name) return;
  }
  inputs_.emplace_back(name, sha256_file_hex(file));
}

void OutputSet::note(const std::string& key, const std::string& value) { notes_[key] = value; }

void OutputSet::keep_existing(std::function<bool(const std::string&)> keep) { keep_ = std::move(keep); }

void OutputSet::commit() {
  if (committed_) throw std::logic_error("OutputSet::commit called twice");
  const bool had_earlier = fs::exists(directory_);
  // Carry over what an update keeps, as hard links (no copy, same inode, same bytes).
  if (existing_ == Existing::update && had_earlier) {
    for (const std::string& relative : files_under(directory_)) {
      if (relative == kManifestFile || fs::exists(staging_ / relative)) continue;
      if (keep_ && !keep_(relative)) continue;
      const fs::path target = path(relative);
      std::error_code error;
      fs::create_hard_link(directory_ / relative, target, error);
      if (error) fs::copy_file(directory_ / relative, target, fs::copy_options::overwrite_existing);
    }
  }
  nlohmann::json manifest;
  manifest["written_by"] = "camstick";
  manifest["command"] = command_;
  manifest["commit"] = git_commit();
  manifest["version"] = version();
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& [p, hash] : inputs_) inputs.push_back({{"path", p}, {"sha256", hash}});
  manifest["inputs"] = inputs;
  for (const auto& [key, value] : notes_) manifest["notes"][key] = value;
  nlohmann::json outputs = nlohmann::json::array();
  for (const std::string& relative : files_under(staging_)) {
    if (relative == kManifestFile) continue;
    outputs.push_back({{"path", relative},
                       {"bytes", static_cast<std::uintmax_t>(fs::file_size(staging_ / relative))},
                       {"sha256", sha256_file_hex(staging_ / relative)}});
  }
  manifest["outputs"] = outputs;
  write(kManifestFile, manifest.dump(2) + "\n");

  for (const auto& entry : fs::recursive_directory_iterator(staging_)) {
    if (entry.is_regular_file()) fsync_path(entry.path(), false);
    else if (entry.is_directory()) fsync_path(entry.path(), true);
  }
  fsync_path(staging_, true);

  const fs::path parent = directory_.parent_path().empty() ? fs::path(".") : directory_.parent_path();
  if (!had_earlier) {
    fs::rename(staging_, directory_);
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, directory_.c_str(), RENAME_EXCHANGE) != 0) {
    // No RENAME_EXCHANGE on this file system: two renames, with a short window in which
    // DIR is absent (never half-written).
    const fs::path old = parent / ("." + directory_.filename().string() + ".old." + std::to_string(::getpid()));
    fs::rename(directory_, old);
    fs::rename(staging_, directory_);
    std::error_code error;
    fs::remove_all(old, error);
  } else {
    std::error_code error;
    fs::remove_all(staging_, error);  // now the earlier set
  }
  committed_ = true;
  fsync_path(parent, true);
}

}  // namespace camstick::io
