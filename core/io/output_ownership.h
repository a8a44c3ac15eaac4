#pragma once
/// Which files an output may replace: camstick replaces only what it wrote itself, as the
/// same kind of output set, and never an input (docs/output_sets.md, "Never lose data").
///
/// Every check here runs before the command does any work, so a refused `--out` costs the
/// user nothing and changes nothing on disk. The rules:
/// - an output (directory or file) that is, contains or lies inside an input is refused; the
///   one exception is a dataset's own sub-directory set (`DATASET/fused` of `fuse`,
///   `DATASET/vision` of `detect`, `DATASET/images` of `render`, `DATASET/evaluation` of
///   `evaluate`);
/// - an existing directory is replaced only when it is empty or is the earlier set of the
///   same kind (the command, e.g. "camstick fuse", that its manifest.json names), and holds
///   nothing that set does not account for: every file is one of its outputs, or lies in a
///   nested camstick set the update carries (a replace deletes only a dataset's own fused/,
///   vision/, images/ and evaluation/ sets with it, results derived from what it replaces),
///   or is one it kept (docs/output_sets.md); the first
///   other file is named in the error;
/// - an existing single file is replaced only when `is_own` recognises it as written by the
///   same command.
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace camstick::io {

/// How an output set treats the directory it will replace.
enum class ExistingDirectory {
  replace,  ///< the new set replaces the earlier set whole (its stale files disappear)
  /// the new set carries the earlier set's files it does not write, as far as
  /// OutputSet::keep_existing() allows (reproduce --only, detect, render, sweep).
  update,
};

/// What a command declares about an output directory before any work.
struct OutputRules {
  ExistingDirectory existing = ExistingDirectory::replace;
  /// Files and directories the command reads: the output may not be, hold or lie in one.
  std::vector<std::filesystem::path> inputs;
  /// A dataset's own sub-directory ("fused", "vision", "images", "evaluation"): the output may be
  /// `INPUT / dataset_subdirectory` of an input directory, and nowhere else inside one. Its
  /// files may also be the dataset set's own (vision/ of a simulation, before detect).
  std::string dataset_subdirectory;
  /// update only, for a directory that already is a set of the same kind: files in it that
  /// no camstick set accounts for are carried into the new set untouched (and listed as
  /// kept) instead of refused. reproduce's results/ is shared by design with sweep, hil,
  /// regress, the benchmarks and tools/reliability.py.
  bool carry_foreign_files = false;
  /// A set that a stop asks for (the live node writes its outputs at shutdown, after
  /// SIGINT): commit() does not refuse it for the stop flag, as it refuses every other.
  bool commit_after_stop = false;
  /// Files that belong to this command although no manifest names them yet (the point
  /// files a sweep writes one by one while it runs, before its set is committed).
  std::function<bool(const std::string& relative)> also_own;
};

/// What an earlier set's manifest.json says about its directory.
struct EarlierSet {
  std::string kind;                ///< e.g. "camstick fuse"
  std::set<std::string> outputs;   ///< relative paths the set wrote
  std::set<std::string> kept;      ///< relative paths it carried without owning them
};

/// The manifest of `directory` when it is a camstick output set, else nothing.
std::optional<EarlierSet> read_earlier_set(const std::filesystem::path& directory);

/// The kind of a set made by `command_line`: "camstick SUBCOMMAND" for camstick's own
/// commands ("camstick fuse ds --calib c" -> "camstick fuse"), else the program's file name
/// (leading VAR=value assignments skipped: "X=1 build/bench/camstick_bench" -> "camstick_bench").
std::string output_set_kind(const std::string& command_line);

/// Throws InputError unless a set of `kind` may become `directory` under `rules` (see the
/// file comment); `option` names the command-line option in the message ("--out").
/// Returns the canonical absolute directory.
std::filesystem::path check_output_directory(const std::filesystem::path& directory, const std::string& kind,
                                             const OutputRules& rules, const std::string& option = "--out");

/// The relative paths (sorted) under `directory` that the earlier set accounts for and
/// that a replace may therefore delete: its outputs, and every file of a nested camstick
/// set whose own files are all accounted for. Used after the swap, so that a file that
/// appeared while the command ran is never deleted with the earlier set.
std::set<std::string> accounted_files(const std::filesystem::path& directory, const OutputRules& rules);

/// Removes from `directory` the files in `files` (relative paths) and then every directory
/// left empty, and `directory` itself when empty; never follows a symbolic link and never
/// descends into another file system. Returns the relative paths it left (sorted).
std::vector<std::string> remove_accounted(const std::filesystem::path& directory, const std::set<std::string>& files);

/// Throws InputError unless `file` may be written by a single-file output: it is not a
/// directory, its directory exists or can be made and is writable, it is not an input and
/// lies in none, and, when it exists, `is_own(file)` says this command wrote it (`kind`
/// names the command in the message).
void check_output_file(const std::filesystem::path& file, const std::string& option, const std::string& kind,
                       const std::vector<std::filesystem::path>& inputs,
                       const std::function<bool(const std::filesystem::path&)>& is_own);

/// The first line of every single text file camstick writes: "# written by KIND" and the
/// commit, which check_output_file's `is_own` recognises with has_written_by_line().
std::string written_by_line(const std::string& kind);
/// The same without the comment mark, for writers that add their own (a TUM header).
std::string written_by_text(const std::string& kind);
/// True when the first line of `file` is a written_by_line(kind) (any commit).
bool has_written_by_line(const std::filesystem::path& file, const std::string& kind);

}  // namespace camstick::io
