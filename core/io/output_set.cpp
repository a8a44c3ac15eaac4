#include "core/io/output_set.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/errors.h"
#include "core/io/file_hash.h"
#include "core/io/relative_path.h"
#include "core/system/interrupt.h"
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
/// power cut cannot clean up after itself; the next run does). One without a manifest is a
/// set that was being written; one with a manifest may be the earlier set a killed run had
/// swapped out, so only the files its manifest accounts for go.
void remove_abandoned_staging(const fs::path& directory, const OutputRules& rules) {
  const fs::path parent = directory.parent_path().empty() ? fs::path(".") : directory.parent_path();
  const std::string prefix = "." + directory.filename().string() + ".tmp.";
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(parent, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (!end || *end != '\0' || process_alive(pid)) continue;
    if (is_output_set(entry.path())) {
      remove_accounted(entry.path(), accounted_files(entry.path(), rules));
    } else {
      fs::remove_all(entry.path(), error);
    }
  }
}

}  // namespace

bool is_output_set(const fs::path& directory) { return read_earlier_set(directory).has_value(); }

OutputSet::OutputSet(fs::path directory, std::string command, OutputRules rules)
    : command_(std::move(command)), kind_(output_set_kind(command_)), rules_(std::move(rules)) {
  directory_ = check_output_directory(directory, kind_, rules_);
  const fs::path parent = directory_.parent_path();
  std::error_code error;
  fs::create_directories(parent, error);
  if (error) throw std::runtime_error(fmt::format("{}: cannot create: {}", parent.string(), error.message()));
  remove_abandoned_staging(directory_, rules_);
  // Hashed before the staging directory exists: it may lie inside an input dataset (fused/).
  for (const fs::path& input : rules_.inputs) add_input(input);
  staging_ = parent / ("." + directory_.filename().string() + ".tmp." + std::to_string(static_cast<long>(::getpid())));
  fs::remove_all(staging_, error);
  fs::create_directory(staging_, error);
  if (error) throw std::runtime_error(fmt::format("{}: cannot create: {}", staging_.string(), error.message()));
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

void OutputSet::carry_earlier_files() {
  if (rules_.existing != Existing::update || !fs::exists(directory_)) return;
  // What the earlier set owns, as the check before the work saw it; nested sets and, for
  // reproduce, files of other programs are carried whatever keep_existing() says.
  const std::optional<EarlierSet> earlier = read_earlier_set(directory_);
  const std::set<std::string> own_or_nested = accounted_files(directory_, rules_);
  std::vector<std::string> nested_prefixes;
  for (const auto& entry : fs::recursive_directory_iterator(directory_)) {
    if (entry.is_directory() && !entry.is_symlink() && is_output_set(entry.path())) {
      nested_prefixes.push_back(entry.path().lexically_relative(directory_).generic_string() + "/");
    }
  }
  for (const auto& entry : fs::recursive_directory_iterator(directory_)) {
    if (entry.is_directory() && !entry.is_symlink()) continue;
    const std::string relative = entry.path().lexically_relative(directory_).generic_string();
    if (relative == kManifestFile || fs::exists(fs::symlink_status(staging_ / relative))) continue;
    const bool nested = std::any_of(nested_prefixes.begin(), nested_prefixes.end(),
                                    [&](const std::string& p) { return relative.rfind(p, 0) == 0; });
    const bool owned = !nested && own_or_nested.count(relative) &&
                       !(earlier && earlier->kept.count(relative));
    if (!owned && !nested && !own_or_nested.count(relative) && !rules_.carry_foreign_files) {
      continue;  // appeared while the command ran: left where it is (swap_into_place)
    }
    if (owned && keep_ && !keep_(relative)) continue;
    const fs::path target = path(relative);
    std::error_code error;
    if (entry.is_symlink()) {
      fs::copy_symlink(entry.path(), target);
    } else {
      fs::create_hard_link(entry.path(), target, error);
      if (error) fs::copy_file(entry.path(), target, fs::copy_options::overwrite_existing);
    }
    if (!owned) carried_unowned_.insert(relative);
  }
}

void OutputSet::swap_into_place() {
  const bool had_earlier = fs::exists(directory_);
  // Computed before the swap: a file that appears in DIR after this is never deleted.
  std::set<std::string> removable = had_earlier ? accounted_files(directory_, rules_) : std::set<std::string>{};
  // What the new set carries is hard-linked into it: the earlier name may go.
  removable.insert(carried_unowned_.begin(), carried_unowned_.end());
  if (!rules_.commit_after_stop) system::throw_if_interrupted();  // the last moment the earlier set stays
  const fs::path parent = directory_.parent_path();
  fs::path earlier;  // where the earlier set is after the swap
  if (!had_earlier) {
    fs::rename(staging_, directory_);
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, directory_.c_str(), RENAME_EXCHANGE) == 0) {
    earlier = staging_;
  } else {
    // No RENAME_EXCHANGE on this file system: two renames, with a short window in which
    // DIR is absent (never half-written).
    earlier = parent / ("." + directory_.filename().string() + ".old." + std::to_string(::getpid()));
    fs::rename(directory_, earlier);
    fs::rename(staging_, directory_);
  }
  committed_ = true;
  fsync_path(parent, true);
  if (earlier.empty()) return;
  const std::vector<std::string> left = remove_accounted(earlier, removable);
  if (left.empty()) return;
  // Files that were not there when the command checked DIR: never deleted, moved aside.
  const fs::path aside = parent / (directory_.filename().string() + ".left-by-camstick." + std::to_string(::getpid()));
  std::error_code error;
  fs::rename(earlier, aside, error);
  std::fprintf(stderr, "camstick: warning: %s: %zu file(s) appeared while the command ran (first: %s); kept in %s\n",
               directory_.c_str(), left.size(), left.front().c_str(), (error ? earlier : aside).c_str());
}

void OutputSet::commit() {
  if (committed_) throw std::logic_error("OutputSet::commit called twice");
  if (!rules_.commit_after_stop) system::throw_if_interrupted();
  carry_earlier_files();
  nlohmann::json manifest;
  manifest["written_by"] = "camstick";
  manifest["set"] = kind_;
  manifest["command"] = command_;
  manifest["commit"] = git_commit();
  manifest["version"] = version();
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& [p, hash] : inputs_) inputs.push_back({{"path", p}, {"sha256", hash}});
  manifest["inputs"] = inputs;
  for (const auto& [key, value] : notes_) manifest["notes"][key] = value;
  nlohmann::json outputs = nlohmann::json::array();
  nlohmann::json kept = nlohmann::json::array();
  for (const std::string& relative : files_under(staging_)) {
    if (relative == kManifestFile) continue;
    if (carried_unowned_.count(relative)) {
      kept.push_back(relative);
      continue;
    }
    outputs.push_back({{"path", relative},
                       {"bytes", static_cast<std::uintmax_t>(fs::file_size(staging_ / relative))},
                       {"sha256", sha256_file_hex(staging_ / relative)}});
  }
  manifest["outputs"] = outputs;
  if (!kept.empty()) manifest["kept"] = kept;
  write(kManifestFile, manifest.dump(2) + "\n");

  for (const auto& entry : fs::recursive_directory_iterator(staging_)) {
    if (entry.is_regular_file()) fsync_path(entry.path(), false);
    else if (entry.is_directory()) fsync_path(entry.path(), true);
  }
  fsync_path(staging_, true);
  swap_into_place();
}

}  // namespace camstick::io
