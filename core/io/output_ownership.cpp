#include "core/io/output_ownership.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "core/version.h"

namespace camstick::io {
namespace fs = std::filesystem;
namespace {

constexpr const char* kManifest = "manifest.json";

/// The path made absolute with its existing prefix resolved (symbolic links, "..", "."),
/// without a trailing separator: the name two spellings of one directory share.
fs::path resolved(const fs::path& path) {
  fs::path p = fs::weakly_canonical(fs::absolute(path));
  if (p.filename().empty() && p != p.root_path()) p = p.parent_path();
  return p;
}

/// True when `inner` is `outer` or lies below it, by name or by identity (a bind mount).
bool is_within(const fs::path& inner, const fs::path& outer) {
  std::error_code error;
  for (fs::path p = inner;; p = p.parent_path()) {
    if (p == outer) return true;
    if (fs::exists(p, error) && fs::exists(outer, error) && fs::equivalent(p, outer, error)) return true;
    if (p == p.root_path() || p.empty()) return false;
  }
}

/// The nearest ancestor of `path` (itself included) that exists.
fs::path existing_ancestor(const fs::path& path) {
  std::error_code error;
  fs::path p = path;
  while (!fs::exists(fs::symlink_status(p, error)) && p != p.root_path()) p = p.parent_path();
  return p;
}

dev_t device_of(const fs::path& path) {
  struct stat s {};
  return ::lstat(path.c_str(), &s) == 0 ? s.st_dev : 0;
}

/// Every entry below `root`, by relative path, sorted; symbolic links are not followed.
std::vector<fs::directory_entry> entries_below(const fs::path& root) {
  std::vector<fs::directory_entry> entries;
  for (const auto& entry : fs::recursive_directory_iterator(root)) entries.push_back(entry);
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.path().generic_string() < b.path().generic_string(); });
  return entries;
}

std::string relative_to(const fs::path& path, const fs::path& root) {
  return path.lexically_relative(root).generic_string();
}

bool has_prefix(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

/// The files a dataset's own set lists under `sub/` (vision/ of a simulation before detect).
std::set<std::string> parent_dataset_files(const fs::path& directory, const OutputRules& rules) {
  std::set<std::string> files;
  if (rules.dataset_subdirectory.empty() || directory.filename() != rules.dataset_subdirectory) return files;
  const auto parent = read_earlier_set(directory.parent_path());
  if (!parent) return files;
  const std::string prefix = rules.dataset_subdirectory + "/";
  for (const std::string& p : parent->outputs) {
    if (has_prefix(p, prefix)) files.insert(p.substr(prefix.size()));
  }
  return files;
}

struct Walk {
  std::set<std::string> accounted;  ///< files a replace may delete, relative to the walked root
  std::string first_foreign;        ///< the first file nothing accounts for
  std::string other_device;         ///< the first directory on another file system
};

/// A dataset's own sub-directory sets: derived from the dataset, they go when it is replaced.
bool is_dataset_subset(const std::string& relative) {
  return relative == "fused" || relative == "vision" || relative == "images" || relative == "evaluation";
}

/// Walks `root` against the files its earlier set (and `rules`) account for. A nested
/// camstick set is carried whole by an update; a replace deletes it only when it is one of
/// the dataset's own sub-directory sets and whole (any other nested set, a live node's
/// recording say, must be listed by the earlier set itself).
Walk walk(const fs::path& root, const std::optional<EarlierSet>& earlier, const std::set<std::string>& extra,
          const std::function<bool(const std::string&)>& also_own, ExistingDirectory existing) {
  Walk w;
  const dev_t device = device_of(root);
  std::vector<std::string> skipped_prefixes;
  for (const auto& entry : entries_below(root)) {
    const std::string rel = relative_to(entry.path(), root);
    if (std::any_of(skipped_prefixes.begin(), skipped_prefixes.end(),
                    [&](const auto& p) { return has_prefix(rel, p); })) {
      continue;
    }
    if (entry.is_directory() && !entry.is_symlink()) {
      if (device_of(entry.path()) != device) {
        if (w.other_device.empty()) w.other_device = rel;
        skipped_prefixes.push_back(rel + "/");
        continue;
      }
      const auto nested = read_earlier_set(entry.path());
      if (!nested) continue;
      if (existing == ExistingDirectory::update) {
        skipped_prefixes.push_back(rel + "/");
        for (const auto& inner : entries_below(entry.path())) {
          if (!inner.is_directory() || inner.is_symlink())
            w.accounted.insert(rel + "/" + relative_to(inner.path(), entry.path()));
        }
      } else if (is_dataset_subset(rel)) {
        skipped_prefixes.push_back(rel + "/");
        const Walk inner = walk(entry.path(), nested, {}, {}, existing);
        for (const std::string& f : inner.accounted) w.accounted.insert(rel + "/" + f);
        if (w.first_foreign.empty() && !inner.first_foreign.empty()) w.first_foreign = rel + "/" + inner.first_foreign;
        if (w.other_device.empty() && !inner.other_device.empty()) w.other_device = rel + "/" + inner.other_device;
      }
      continue;
    }
    const bool own = (earlier && (rel == kManifest || earlier->outputs.count(rel) || earlier->kept.count(rel))) ||
                     extra.count(rel) || (also_own && also_own(rel));
    if (own) {
      w.accounted.insert(rel);
    } else if (w.first_foreign.empty()) {
      w.first_foreign = rel;
    }
  }
  return w;
}

}  // namespace

std::optional<EarlierSet> read_earlier_set(const fs::path& directory) {
  std::ifstream in(directory / kManifest);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json manifest = nlohmann::json::parse(in);
    if (!manifest.is_object() || manifest.value("written_by", "") != "camstick") return std::nullopt;
    EarlierSet set;
    // Sets written before the kind was recorded carry it in their command line.
    set.kind = manifest.contains("set") ? manifest.at("set").get<std::string>()
                                        : output_set_kind(manifest.value("command", std::string()));
    if (manifest.contains("outputs")) {
      for (const auto& file : manifest.at("outputs")) set.outputs.insert(file.at("path").get<std::string>());
    }
    if (manifest.contains("kept")) {
      for (const auto& file : manifest.at("kept")) set.kept.insert(file.get<std::string>());
    }
    return set;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::string output_set_kind(const std::string& command_line) {
  std::istringstream words(command_line);
  std::string word;
  while (words >> word && word.find('=') != std::string::npos && word.find('/') == std::string::npos) {
  }
  const std::string program = fs::path(word).filename().string();
  if (program == "camstick" || program == "camstick-main") {
    std::string subcommand;
    if (words >> subcommand) return "camstick " + subcommand;
  }
  return program;
}

fs::path check_output_directory(const fs::path& directory, const std::string& kind, const OutputRules& rules,
                                const std::string& option) {
  if (directory.empty()) throw InputError(option + ": empty path (expected an output directory)");
  const fs::path dir = resolved(directory);
  const std::string named = fmt::format("{} {}", option, directory.string());
  if (dir == dir.root_path()) throw InputError(named + ": / cannot be an output directory");
  std::error_code error;
  const fs::path ancestor = existing_ancestor(dir);
  if (!fs::is_directory(ancestor, error)) {
    throw InputError(ancestor == dir ? named + ": exists and is not a directory (expected an output directory)"
                                     : fmt::format("{}: {} is a file, not a directory", named, ancestor.string()));
  }
  const fs::path writable = ancestor == dir ? dir.parent_path() : ancestor;
  if (::access(writable.c_str(), W_OK | X_OK) != 0) {
    throw InputError(fmt::format("{}: cannot write in {} (permission denied)", named, writable.string()));
  }
  for (const fs::path& input : rules.inputs) {
    if (!fs::exists(input, error)) continue;
    const fs::path in = resolved(input);
    if (is_within(dir, in) && is_within(in, dir)) {
      throw InputError(
          fmt::format("{}: is the input {}; camstick never writes over what it reads (choose another "
                      "directory)",
                      named, input.string()));
    }
    if (is_within(in, dir)) {
      throw InputError(
          fmt::format("{}: holds the input {}; replacing it would delete the input (choose another "
                      "directory)",
                      named, input.string()));
    }
    if (is_within(dir, in)) {
      const bool own_subdirectory =
          !rules.dataset_subdirectory.empty() && fs::is_directory(in) && dir == in / rules.dataset_subdirectory;
      if (!own_subdirectory) {
        throw InputError(fmt::format(
            "{}: lies inside the input {} (a dataset holds only its own fused/, vision/, images/ and evaluation/ "
            "sets); choose a directory outside it",
            named, input.string()));
      }
    }
  }
  if (!fs::exists(dir, error)) return dir;
  if (fs::exists(dir / ".git", error)) {
    throw InputError(named + ": is a git work tree; refusing to make it an output set (choose a subdirectory)");
  }
  if (fs::is_empty(dir, error)) return dir;
  const std::optional<EarlierSet> earlier = read_earlier_set(dir);
  if (earlier && earlier->kind != kind) {
    throw InputError(
        fmt::format("{}: is the output set of `{}` (its manifest.json), not of `{}`; refusing to replace "
                    "it (choose another directory)",
                    named, earlier->kind, kind));
  }
  const Walk w = walk(dir, earlier, parent_dataset_files(dir, rules), rules.also_own, rules.existing);
  if (!w.other_device.empty()) {
    throw InputError(fmt::format("{}: {} is another file system mounted inside; refusing to replace the directory",
                                 named, (dir / w.other_device).string()));
  }
  if (w.first_foreign.empty()) return dir;
  if (!earlier && parent_dataset_files(dir, rules).empty()) {
    throw InputError(
        fmt::format("{}: exists, is not empty and is not a camstick output set (no manifest.json; it "
                    "holds {}); refusing to replace it (choose another directory)",
                    named, w.first_foreign));
  }
  if (earlier && rules.existing == ExistingDirectory::update && rules.carry_foreign_files) return dir;
  throw InputError(
      fmt::format("{}: holds {}, which `{}` did not write (its manifest.json does not list it); refusing "
                  "to replace the directory (move that file, or choose another directory)",
                  named, w.first_foreign, kind));
}

std::set<std::string> accounted_files(const fs::path& directory, const OutputRules& rules) {
  if (!fs::is_directory(directory)) return {};
  return walk(directory, read_earlier_set(directory), parent_dataset_files(directory, rules), rules.also_own,
              rules.existing)
      .accounted;
}

std::vector<std::string> remove_accounted(const fs::path& directory, const std::set<std::string>& files) {
  const dev_t device = device_of(directory);
  std::error_code error;
  for (const std::string& relative : files) {
    const fs::path p = directory / relative;
    const fs::file_status s = fs::symlink_status(p, error);
    if (!fs::exists(s) || fs::is_directory(s) || device_of(p) != device) continue;
    fs::remove(p, error);
  }
  // Directories deepest first, each only when empty: what is left stays where it was.
  std::vector<fs::path> directories;
  for (const auto& entry : entries_below(directory)) {
    if (entry.is_directory() && !entry.is_symlink() && device_of(entry.path()) == device)
      directories.push_back(entry.path());
  }
  for (auto it = directories.rbegin(); it != directories.rend(); ++it) ::rmdir(it->c_str());
  std::vector<std::string> left;
  if (!fs::exists(directory, error)) return left;
  for (const auto& entry : entries_below(directory)) {
    if (!entry.is_directory() || entry.is_symlink()) left.push_back(relative_to(entry.path(), directory));
  }
  if (left.empty()) ::rmdir(directory.c_str());
  return left;
}

void check_output_file(const fs::path& file, const std::string& option, const std::string& kind,
                       const std::vector<fs::path>& inputs, const std::function<bool(const fs::path&)>& is_own) {
  if (file.empty()) throw InputError(option + ": empty path (expected a file to write)");
  const std::string named = fmt::format("{} {}", option, file.string());
  const fs::path path = resolved(file);
  std::error_code error;
  if (fs::is_directory(path, error))
    throw InputError(named + ": is a directory (expected the path of a file to write)");
  const fs::path ancestor = existing_ancestor(path.parent_path());
  if (!fs::is_directory(ancestor, error)) {
    throw InputError(fmt::format("{}: {} is a file, not a directory", named, ancestor.string()));
  }
  if (::access(ancestor.c_str(), W_OK | X_OK) != 0) {
    throw InputError(fmt::format("{}: cannot write in {} (permission denied)", named, ancestor.string()));
  }
  for (const fs::path& input : inputs) {
    if (!fs::exists(input, error)) continue;
    const fs::path in = resolved(input);
    if (is_within(path, in)) {
      throw InputError(
          fmt::format("{}: {} the input {}; camstick never writes over what it reads (choose another "
                      "path)",
                      named, path == in || fs::equivalent(path, in, error) ? "is" : "lies inside", input.string()));
    }
  }
  if (fs::exists(fs::symlink_status(path, error)) && !is_own(path)) {
    throw InputError(
        fmt::format("{}: exists and was not written by `{}`; refusing to replace it (choose another "
                    "path, or remove it)",
                    named, kind));
  }
}

std::string written_by_text(const std::string& kind) {
  return fmt::format("written by {} (commit {})", kind, git_commit());
}

std::string written_by_line(const std::string& kind) { return "# " + written_by_text(kind); }

bool has_written_by_line(const fs::path& file, const std::string& kind) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  if (!in || !std::getline(in, first)) return false;
  return has_prefix(first, "# written by " + kind + " (");
}

}  // namespace camstick::io
