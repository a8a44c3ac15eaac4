#include "drivers/ros2/message_idl.h"

#include <fmt/format.h>

#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "drivers/ros2/message_definitions.h"

namespace camstick::ros2 {
namespace {

const std::map<std::string, std::string> kPrimitiveIdl{{"bool", "boolean"},
                                                       {"byte", "octet"},
                                                       {"char", "octet"},
                                                       {"uint8", "octet"},
                                                       {"int8", "char"},
                                                       {"int16", "short"},
                                                       {"uint16", "unsigned short"},
                                                       {"int32", "long"},
                                                       {"uint32", "unsigned long"},
                                                       {"int64", "long long"},
                                                       {"uint64", "unsigned long long"},
                                                       {"float32", "float"},
                                                       {"float64", "double"},
                                                       {"string", "string"}};

/// "pkg/Type" of a field type in package `package`, or the IDL of a primitive.
std::string idl_type(const std::string& type, const std::string& package) {
  const std::string base = type.substr(0, type.find("<="));  // a bounded string is a string
  if (const auto p = kPrimitiveIdl.find(base); p != kPrimitiveIdl.end()) return p->second;
  const std::string full = type.find('/') == std::string::npos ? package + "/" + type : type;
  const std::size_t slash = full.find('/');
  return fmt::format("{}::msg::dds_::{}_", full.substr(0, slash), full.substr(slash + 1));
}

/// The struct of one type ("pkg/Type") in its modules.
std::string struct_idl(const std::string& name) {
  const std::size_t slash = name.find('/');
  const std::string package = name.substr(0, slash), type = name.substr(slash + 1);
  std::string fields;
  std::istringstream lines{std::string(message_text(name))};
  std::string line;
  while (std::getline(lines, line)) {
    if (const std::size_t comment = line.find('#'); comment != std::string::npos) line.erase(comment);
    std::istringstream words(line);
    std::string field_type, field_name;
    if (!(words >> field_type >> field_name)) continue;
    if (field_name.find('=') != std::string::npos || line.find('=') != std::string::npos) continue;  // a constant
    const std::size_t bracket = field_type.find('[');
    const std::string element = field_type.substr(0, bracket);
    const std::string idl = idl_type(element, package);
    if (bracket == std::string::npos) {
      fields += fmt::format("        {} {};\n", idl, field_name);
    } else {
      const std::string size = field_type.substr(bracket + 1, field_type.size() - bracket - 2);
      if (size.empty() || size.rfind("<=", 0) == 0)
        fields += fmt::format("        sequence<{}> {};\n", idl, field_name);
      else fields += fmt::format("        {} {}[{}];\n", idl, field_name, size);
    }
  }
  return fmt::format("module {} {{ module msg {{ module dds_ {{\n      struct {}_ {{\n{}      }};\n}}; }}; }};\n",
                     package, type, fields);
}

}  // namespace

std::string ros2_messages_idl() {
  std::string idl =
      "// The ROS 2 messages camstick knows, generated from their .msg texts (drivers/ros2/message_idl.h).\n";
  std::set<std::string> written;
  const std::function<void(const std::string&)> write = [&](const std::string& name) {
    if (written.count(name) != 0) return;
    const std::string package = name.substr(0, name.find('/'));
    for (const std::string& dependency : message_dependencies(message_text(name), package)) write(dependency);
    idl += struct_idl(name);
    written.insert(name);
  };
  for (const std::string& type : defined_message_types()) {
    // "pkg/msg/Type" -> "pkg/Type"
    const std::size_t first = type.find('/'), last = type.rfind('/');
    write(type.substr(0, first) + type.substr(last));
  }
  return idl;
}

}  // namespace camstick::ros2
