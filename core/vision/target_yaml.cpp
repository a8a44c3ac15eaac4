#include "core/vision/target_yaml.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "core/errors.h"
#include "core/vision/aruco_dictionary.h"

namespace camstick::vision {
namespace {

Face read_face(io::YamlMap& m) {
  const std::string name = m.choice("face", {"xy", "yz", "zx"});
  if (name == "yz") return Face::yz;
  if (name == "zx") return Face::zx;
  return Face::xy;
}

}  // namespace

TargetModel read_target(io::YamlMap m) {
  TargetModel target;
  target.dictionary = m.string("dictionary");
  dictionary_id(target.dictionary, m.where("dictionary"));
  target.marker_size_m = m.number("marker_size_m", 1e-4, 10.0);
  target.plate_size_m = m.number("plate_size_m", 1e-4, 10.0);
  for (io::YamlMap marker : m.maps("markers")) {
    MarkerPlacement placement;
    placement.id = static_cast<int>(marker.integer("id", 0, 100000));
    if (marker.has("T_B_M")) {
      placement.T_B_M = marker.pose("T_B_M");
      if (marker.has("face")) placement.face = read_face(marker);
    } else {
      placement.face = read_face(marker);
      const auto center = marker.numbers("center_m", 2, -10.0, 10.0);
      placement.T_B_M = face_marker_pose(*placement.face, center[0], center[1]);
    }
    marker.finish();
    target.markers.push_back(placement);
  }
  m.finish();
  target.validate(fmt::format("{}: key '{}'", m.file(), m.prefix().empty() ? "target" : m.prefix()));
  return target;
}

TargetModel read_target_section(const YAML::Node& section, const std::string& file) {
  if (!section || section.IsNull()) {
    throw InputError(file + ": no 'target:' section (expected the marker dictionary, sizes and "
                            "placements to render or detect the target)");
  }
  return read_target(io::YamlMap(section, file, "target"));
}

std::string format_target_yaml(const TargetModel& target, const std::string& header_comment) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "dictionary" << YAML::Value << target.dictionary;
  out << YAML::Key << "marker_size_m" << YAML::Value << target.marker_size_m;
  out << YAML::Key << "plate_size_m" << YAML::Value << target.plate_size_m;
  out << YAML::Key << "markers" << YAML::Value << YAML::BeginSeq;
  for (const MarkerPlacement& marker : target.markers) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << marker.id;
    if (marker.face) out << YAML::Key << "face" << YAML::Value << face_name(*marker.face);
    out << YAML::Key << "T_B_M" << YAML::Value;
    io::emit_pose(out, marker.T_B_M);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  std::ostringstream text;
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) text << "# " << line << "\n";
  text << out.c_str() << "\n";
  return text.str();
}

}  // namespace camstick::vision
