#include "core/config/overrides.h"

#include <fmt/format.h>

#include <cctype>
#include <set>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/yaml_map.h"

namespace camstick::config {
namespace {

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

bool is_index(const std::string& part) {
  if (part.empty() || part.size() > 6) return false;
  for (const char c : part) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

YAML::Node parse_value(const std::string& key, const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(
        fmt::format("--set {}={}: the value is not valid YAML: {} (expected a scalar or a flow "
                    "sequence such as [1, 2])",
                    key, text, e.msg));
  }
}

}  // namespace

Override parse_override(const std::string& argument) {
  const size_t equals = argument.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == argument.size()) {
    throw InputError(fmt::format("--set {}: expected key.path=value (e.g. --set rates.tracking_hz=120)", argument));
  }
  Override o{argument.substr(0, equals), argument.substr(equals + 1)};
  for (const std::string& part : split_path(o.key)) {
    if (part.empty())
      throw InputError(fmt::format("--set {}: empty part in key '{}' (expected a.b.c)", argument, o.key));
  }
  parse_value(o.key, o.value);  // reject malformed YAML now, before any work
  return o;
}

std::vector<Override> parse_overrides(const std::vector<std::string>& arguments) {
  std::vector<Override> out;
  std::set<std::string> keys;
  for (const std::string& argument : arguments) {
    Override o = parse_override(argument);
    if (!keys.insert(o.key).second) {
      throw InputError(fmt::format("--set {}: key '{}' is set twice (expected each key once)", argument, o.key));
    }
    out.push_back(std::move(o));
  }
  return out;
}

void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, const std::string& source_name) {
  for (const Override& o : overrides) {
    const std::vector<std::string> parts = split_path(o.key);
    // yaml-cpp nodes are handles: `node = child` would overwrite the content, so the walk
    // rebinds with reset(), and edits through it change the document in place.
    YAML::Node node;
    node.reset(root);
    std::string walked;
    for (size_t i = 0; i < parts.size(); ++i) {
      const std::string& part = parts[i];
      const bool last = i + 1 == parts.size();
      if (node.IsSequence()) {
        if (!is_index(part) || std::stoul(part) >= node.size()) {
          throw InputError(
              fmt::format("{}: --set {}: key '{}' is a sequence of {} elements (expected an index "
                          "0..{} after it, found '{}')",
                          source_name, o.key, walked, node.size(), node.size() - 1, part));
        }
        const size_t index = std::stoul(part);
        if (last) {
          node[index] = parse_value(o.key, o.value);
        } else {
          const YAML::Node child = node[index];
          node.reset(child);
        }
      } else if (node.IsMap() || node.IsNull()) {
        if (last) {
          node[part] = parse_value(o.key, o.value);
        } else {
          if (!node[part]) node[part] = YAML::Node(YAML::NodeType::Map);
          const YAML::Node child = node[part];
          node.reset(child);
        }
      } else {
        throw InputError(fmt::format("{}: --set {}: key '{}' is a value, not a mapping (expected no key below it)",
                                     source_name, o.key, walked));
      }
      walked += (walked.empty() ? "" : ".") + part;
    }
  }
}

std::string overridden_source_name(const std::string& file, const std::vector<Override>& overrides) {
  std::string name = file;
  for (const Override& o : overrides) name += fmt::format(" --set {}={}", o.key, o.value);
  return name;
}

std::string overridden_text(const std::string& text, const std::vector<Override>& overrides,
                            const std::string& source_name) {
  if (overrides.empty()) return text;
  YAML::Node root = io::load_yaml_text(text, source_name);
  if (!root.IsMap())
    throw InputError(fmt::format("{}: the document is not a mapping (expected 'key: value' lines)", source_name));
  apply_overrides(root, overrides, source_name);
  YAML::Emitter out;
  out << root;
  return fmt::format("# {}\n{}\n", overridden_source_name(source_name, overrides), out.c_str());
}

InputError located_at_override(const InputError& error, const std::string& source_name,
                               const std::vector<Override>& overrides) {
  const std::string message = error.what();
  const std::string prefix = source_name + ":";
  if (message.rfind(prefix, 0) != 0) return error;
  // After "SOURCE:" comes "LINE: " (digits) when the reader located it in the text.
  size_t rest = prefix.size();
  while (rest < message.size() && std::isdigit(static_cast<unsigned char>(message[rest]))) ++rest;
  if (rest == prefix.size() || message.compare(rest, 2, ": ") != 0) return error;
  for (const Override& o : overrides) {
    const bool about_it = message.find("key '" + o.key + "'", rest) != std::string::npos ||
                          message.find("key '" + o.key + ".", rest) != std::string::npos;
    if (about_it) {
      // The file alone, then the one --set argument the error is about.
      const std::string file = source_name.substr(0, source_name.find(" --set "));
      return InputError(fmt::format("{}: --set {}={}{}", file, o.key, o.value, message.substr(rest)));
    }
  }
  return error;
}

YAML::Node overridden_section(const YAML::Node& section, const std::string& section_name,
                              const std::vector<Override>& overrides, const std::string& source_name) {
  if (overrides.empty()) return section;
  for (const Override& o : overrides) {
    if (o.key.rfind(section_name + ".", 0) != 0) {
      throw InputError(
          fmt::format("--set {}={}: this command reads only the '{}' section (expected a key "
                      "'{}.something')",
                      o.key, o.value, section_name, section_name));
    }
  }
  YAML::Node root(YAML::NodeType::Map);
  root[section_name] = section && !section.IsNull() ? YAML::Clone(section) : YAML::Node(YAML::NodeType::Map);
  apply_overrides(root, overrides, source_name);
  return root[section_name];
}

}  // namespace camstick::config
