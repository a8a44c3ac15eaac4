#include "core/config/options_resolver.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <functional>

#include "core/errors.h"
#include "core/fusion/fusion_yaml.h"
#include "core/handeye/options.h"
#include "core/io/yaml_map.h"

namespace camstick::config {
namespace {

/// The section `name` as the precedence gives it, its label, and the name of the file it
/// was read from (in messages).
struct Section {
  YAML::Node node;
  std::string label, file;
};

Section find_section(const std::string& name, const OptionsRequest& request, const Dataset& dataset) {
  if (!request.file.empty()) {
    const YAML::Node root = io::YamlMap::load_file(request.file).node();
    if (!root.IsMap() || !root[name]) {
      throw InputError(fmt::format("{}: no '{}' mapping (expected the {} options)", request.file, name, name));
    }
    return {root[name], request.file, request.file};
  }
  const auto& scenario = dataset.metadata.scenario;
  if (scenario && scenario->section(name)) {
    return {scenario->section(name), (dataset.directory / "dataset.yaml").string() + " (embedded scenario)",
            scenario->source};
  }
  return {YAML::Node(), "built-in defaults", "built-in defaults"};
}

template <class Options>
ResolvedOptions<Options> resolve(const std::string& name, const OptionsRequest& request, const Dataset& dataset,
                                 const std::function<Options(const YAML::Node&, const std::string&)>& read) {
  const Section section = find_section(name, request, dataset);
  ResolvedOptions<Options> out;
  out.source = overridden_source_name(section.label, request.overrides);
  if (request.overrides.empty()) {
    out.options = read(section.node, section.file);
    return out;
  }
  // The overrides change the section before the strict reader sees it; an error about an
  // overridden key names the --set argument.
  const std::string file = overridden_source_name(section.file, request.overrides);
  try {
    out.options = read(overridden_section(section.node, name, request.overrides, file), file);
  } catch (const InputError& e) {
    throw located_at_override(e, file, request.overrides);
  }
  return out;
}

}  // namespace

ResolvedOptions<fusion::FusionOptions> resolve_fusion_options(const OptionsRequest& request, const Dataset& dataset) {
  return resolve<fusion::FusionOptions>(
      "fusion", request, dataset,
      [](const YAML::Node& node, const std::string& file) { return fusion::read_fusion_options(node, file); });
}

ResolvedOptions<handeye::CalibrationOptions> resolve_calibration_options(const OptionsRequest& request,
                                                                         const Dataset& dataset) {
  return resolve<handeye::CalibrationOptions>(
      "calibration", request, dataset,
      [](const YAML::Node& node, const std::string& file) { return handeye::read_calibration_options(node, file); });
}

}  // namespace camstick::config
