#pragma once
/// Overrides, `--set key.path=value`: a change to one key of a YAML document (a scenario,
/// or one of its sections) made before the strict reader sees it, so an unknown key or a
/// bad value is rejected exactly as it would be in the file, naming the key. Below both the
/// simulator (sim/scenario_overrides.h loads a scenario through it) and the production
/// commands (calibrate and fuse override the section they read, options_resolver.h). A value is read as YAML
/// (a scalar, or a flow sequence or mapping such as `[0.1, 0.2]`). A key path is dotted;
/// a number selects an element of an existing sequence (`stick.T_S_C.t.2=-0.8`). A key
/// that does not exist yet is created, so an optional key can be set; the strict reader
/// then refuses it if the scenario does not know it.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/errors.h"

namespace camstick::config {

struct Override {
  std::string key;    ///< dotted path, e.g. "rates.tracking_hz"
  std::string value;  ///< YAML text of the new value, e.g. "120" or "[0.1, 0.2]"
};

/// Parses "key.path=value" (InputError naming the argument when the '=' or either side is
/// missing, or the value is not valid YAML).
Override parse_override(const std::string& argument);
/// Parses every argument; the same key twice is an InputError.
std::vector<Override> parse_overrides(const std::vector<std::string>& arguments);

/// Applies the overrides to the YAML document `root` (a mapping) in order; InputError
/// naming `source_name` and the key when a path runs through a scalar or past a sequence.
void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, const std::string& source_name);

/// The YAML text of `text` with the overrides applied, headed by a comment that names
/// the source and the overrides (so a dataset that embeds it says where it came from).
/// Returns `text` unchanged when there are no overrides.
std::string overridden_text(const std::string& text, const std::vector<Override>& overrides,
                            const std::string& source_name);

/// "FILE --set a=1 --set b=2": the source name that messages about overridden text carry.
std::string overridden_source_name(const std::string& file, const std::vector<Override>& overrides);

/// `error` (a strict reader's "SOURCE:LINE: ... key 'a.b' ...") located at the override
/// when it is about an overridden key (or a key below one): "FILE: --set a.b=VALUE: ...",
/// since an overridden value has no line in any file. Other errors come back unchanged.
InputError located_at_override(const InputError& error, const std::string& source_name,
                               const std::vector<Override>& overrides);

/// A copy of one section (e.g. the `calibration:` mapping, possibly null) with the
/// overrides applied, for commands that read only that section (calibrate, fuse): every
/// key must lie below `section_name` (InputError naming the key otherwise).
YAML::Node overridden_section(const YAML::Node& section, const std::string& section_name,
                              const std::vector<Override>& overrides, const std::string& source_name);

}  // namespace camstick::config
