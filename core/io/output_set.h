#pragma once
/// An output set: every file that one command writes appears at once or not at all.
///
/// The files are written into a temporary sibling directory (`.NAME.tmp.PID` beside
/// `DIR`); commit() writes `manifest.json` (command, commit, inputs and outputs with
/// their SHA-256), fsyncs every file and directory, and swaps the temporary directory
/// with `DIR` in one rename (renameat2 RENAME_EXCHANGE; rename when `DIR` is new), then
/// deletes the earlier set. A reader therefore sees the complete earlier set or the
/// complete new one. An OutputSet destroyed without commit() (an exception, a full disk,
/// Ctrl-C through system::Interrupted) removes its temporary directory. An existing `DIR`
/// is replaced only when it is empty or is the earlier set of the same command, and an
/// output that is, holds or lies in an input is refused, all before any work
/// (core/io/output_ownership.h): camstick never deletes a file it did not write. After the
/// swap it deletes only the files the earlier set accounts for; a file that appeared in
/// `DIR` while the command ran is left, and said. docs/output_sets.md describes the layout
/// and the manifest.
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/io/output_ownership.h"

namespace camstick::io {

class OutputSet {
 public:
  using Existing = ExistingDirectory;

  /// Prepares the set that will become `directory`; `command` is the command line that
  /// makes it, and its kind (output_set_kind: "camstick fuse") is the set's. Names each of
  /// `rules.inputs` in the manifest. Throws InputError when `directory` may not become the
  /// set (check_output_directory), before anything is written.
  OutputSet(std::filesystem::path directory, std::string command, OutputRules rules = {});
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Where the set will appear after commit().
  const std::filesystem::path& directory() const { return directory_; }
  /// Where its files are written now (exists from construction until commit()).
  const std::filesystem::path& staging() const { return staging_; }
  /// staging() / relative, with its parent directories created.
  std::filesystem::path path(const std::string& relative) const;
  /// Writes one file of the set (std::runtime_error naming the file on a write error).
  void write(const std::string& relative, const std::string& content);

  /// Names an input of the run in the manifest with its SHA-256 (once, however often it is
  /// named), by its path relative to the working directory when it lies below it (as the
  /// command line names it) and by its absolute path otherwise, normalised lexically (a
  /// ".." after a symbolic link is taken as written); a directory names each
  /// file under it except images (.png, .jpg), and of a nested output set (fused/,
  /// vision/, images/ after a render) only its manifest.json, which pins its files.
  void add_input(const std::filesystem::path& input);
  /// A free-form fact for the manifest ("filter": "eskf").
  void note(const std::string& key, const std::string& value);

  /// Existing::update only: called at commit() for every file of the earlier set that the
  /// new set did not write; true keeps it (hard-linked into the new set). The files of
  /// nested sets and the files an update carries without owning them are kept whatever
  /// it says.
  void keep_existing(std::function<bool(const std::string& relative)> keep);

  /// Writes manifest.json, fsyncs and renames the set into place. Throws
  /// system::Interrupted, leaving the earlier set whole, when a stop was requested before
  /// the rename (unless OutputRules::commit_after_stop).
  void commit();

  /// The set's kind, as its manifest names it ("camstick fuse").
  const std::string& kind() const { return kind_; }

 private:
  std::filesystem::path directory_, staging_;
  std::string command_, kind_;
  OutputRules rules_;
  std::set<std::string> carried_unowned_;  // relative paths kept without being the set's own
  void carry_earlier_files();
  void swap_into_place();
  std::vector<std::pair<std::string, std::string>> inputs_;  // path, sha256
  void add_input_file(const std::filesystem::path& file);
  std::map<std::string, std::string> notes_;
  std::function<bool(const std::string&)> keep_;
  bool committed_ = false;
};

/// True when `directory` holds a manifest.json written by an OutputSet.
bool is_output_set(const std::filesystem::path& directory);

/// Name of the file every set carries.
inline constexpr const char* kManifestFile = "manifest.json";

}  // namespace camstick::io
