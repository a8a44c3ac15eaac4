#pragma once
/// Strict reading of one YAML mapping: every key read is checked for presence, type and
/// range, and finish() rejects any key that was never read. Every error is an
/// InputError "FILE:LINE: key 'a.b.c' ... (expected ...)", so a typo in a scenario or a
/// calibration file is caught where it is, never silently ignored. A mapping with a
/// duplicate key (yaml-cpp would silently keep the first) or a non-scalar key
/// (`[a, b]: 3`) is refused when it is wrapped. This is the one way camstick reads YAML:
/// no yaml-cpp exception reaches a caller.
#include <yaml-cpp/yaml.h>

#include <limits>
#include <set>
#include <string>
#include <vector>

#include "core/geometry/types.h"

namespace camstick::io {

/// The YAML document in `text`; InputError "SOURCE:LINE: malformed YAML: ..." when it is
/// not valid YAML (yaml-cpp's exception never escapes).
YAML::Node load_yaml_text(const std::string& text, const std::string& source_name);

class YamlMap {
 public:
  /// `node` must be a mapping; `file` names the source, `prefix` is the dotted path of
  /// this mapping ("" at the top).
  YamlMap(const YAML::Node& node, std::string file, std::string prefix = "");

  /// Loads and parses a YAML file as the top-level mapping (InputError when missing or
  /// not valid YAML, with the parser's line).
  static YamlMap load_file(const std::string& path);
  /// Parses YAML text; `source_name` is used in messages.
  static YamlMap parse(const std::string& text, const std::string& source_name);

  /// Whether `key` is present (the key is then listed among the expected ones).
  bool has(const std::string& key) const;
  double number(const std::string& key, double min = -std::numeric_limits<double>::infinity(),
                double max = std::numeric_limits<double>::infinity());
  double number_or(const std::string& key, double fallback,
                   double min = -std::numeric_limits<double>::infinity(),
                   double max = std::numeric_limits<double>::infinity());
  long integer(const std::string& key, long min = std::numeric_limits<long>::min(),
               long max = std::numeric_limits<long>::max());
  long integer_or(const std::string& key, long fallback, long min = std::numeric_limits<long>::min(),
                  long max = std::numeric_limits<long>::max());
  bool boolean(const std::string& key);
  bool boolean_or(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  /// A string that must be one of `allowed`.
  std::string choice(const std::string& key, const std::set<std::string>& allowed);
  /// A sequence of numbers; `size` < 0 accepts any length >= 1.
  std::vector<double> numbers(const std::string& key, int size = -1,
                              double min = -std::numeric_limits<double>::infinity(),
                              double max = std::numeric_limits<double>::infinity());
  Eigen::Vector3d vector3(const std::string& key);
  /// A pose written as {t: [x, y, z] (m), and either rpy_deg: [roll, pitch, yaw] (deg,
  /// R = Rz(yaw) Ry(pitch) Rx(roll)) or q_xyzw: [qx, qy, qz, qw]}.
  Pose pose(const std::string& key);
  /// A nested mapping, read with the same strictness.
  YamlMap map(const std::string& key);
  /// The raw node of `key` (marked as read), for a section another module parses.
  YAML::Node raw(const std::string& key);
  /// A sequence of mappings.
  std::vector<YamlMap> maps(const std::string& key);

  /// Throws InputError for the first key that was never read.
  void finish() const;

  /// "FILE:LINE: key 'prefix.key'" for messages about `key` (the mapping's line when absent).
  std::string where(const std::string& key) const;
  /// [[noreturn]] Throws InputError "where(key) is VALUE (expected WHAT)".
  [[noreturn]] void fail(const std::string& key, const std::string& found,
                         const std::string& expected) const;
  const std::string& file() const { return file_; }
  const std::string& prefix() const { return prefix_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node require(const std::string& key);
  std::string full_key(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> read_keys_;
  /// Every key asked about (read, defaulted or tested with has()): the "expected one of"
  /// list of finish().
  mutable std::set<std::string> known_keys_;
};

/// Writes a pose as a YAML flow map {t: [...], q_xyzw: [...]} (metres).
void emit_pose(YAML::Emitter& out, const Pose& T);

}  // namespace camstick::io
