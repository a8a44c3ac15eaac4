#include "sim/scenario_overrides.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/yaml_map.h"

namespace camstick::sim {

using config::apply_overrides;
using config::overridden_source_name;
using config::overridden_text;
using config::Override;

namespace {

Scenario load_overridden_scenario(const std::string& path, const std::vector<Override>& overrides) {
  const std::string name = overridden_source_name(path, overrides);
  // The overrides are applied to the parsed file, whose keys keep their lines for the
  // messages; the overridden text is what dataset.yaml records.
  const std::string text = io::read_file(path);
  YAML::Node root = io::load_yaml_text(text, path);
  if (!root.IsMap()) {
    throw InputError(fmt::format("{}: the document is not a mapping (expected 'key: value' lines)", path));
  }
  apply_overrides(root, overrides, path);
  // (The calibration and fusion sections are read with the rest: a typo in an override of
  // them fails at once.)
  Scenario s = parse_scenario_node(root, name, overridden_text(text, overrides, path));
  s.file = path;
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  if (overrides.empty()) return load_scenario(path);
  try {
    return load_overridden_scenario(path, overrides);
  } catch (const InputError& e) {
    throw config::located_at_override(e, overridden_source_name(path, overrides), overrides);
  }
}

}  // namespace camstick::sim
