#include "core/io/yaml_map.h"
#include "core/units.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <string_view>
#include <vector>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"

namespace camstick::io {

namespace {
int line_of(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 1; }
}  // namespace

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string prefix)
    : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (!node_.IsMap()) {
    throw InputError(fmt::format("{}:{}: {} is not a mapping (expected 'key: value' lines)", file_,
                                 line_of(node_), prefix_.empty() ? "the document" : "key '" + prefix_ + "'"));
  }
  // yaml-cpp keeps duplicate keys in the mapping but finds only the first, and takes any
  // node as a key: both are checked here, once, for every mapping read.
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      throw InputError(fmt::format("{}:{}: a key of {} is a {} (expected a plain name as key)", file_,
                                   line_of(entry.first), prefix_.empty() ? "the document" : "'" + prefix_ + "'",
                                   entry.first.IsSequence() ? "list" : entry.first.IsMap() ? "mapping" : "null"));
    }
    if (!seen.insert(entry.first.Scalar()).second) {
      throw InputError(fmt::format("{}:{}: duplicate key '{}' (expected each key once)", file_,
                                   line_of(entry.first), full_key(entry.first.Scalar())));
    }
  }
}

namespace {

/// The line (1-based) where a second YAML document starts, 0 when there is none: a
/// document marker ("---" or "..." in column 0, as the YAML spec places them) after
/// content, or content after an end marker. Found in the text because yaml-cpp's Load
/// drops every document after the first without a word, and its LoadAll never returns on
/// some malformed inputs (a lone ",").
int second_document_line(const std::string& text) {
  bool content = false, ended = false, started = false;
  int number = 0;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number;
    begin = end + 1;
    const auto marker = [&](std::string_view m) {
      return line.substr(0, 3) == m && (line.size() == 3 || line[3] == ' ' || line[3] == '\t');
    };
    const std::size_t first = line.find_first_not_of(" \t");
    const bool blank = first == std::string_view::npos || line[first] == '#';
    if (marker("---")) {
      if (content || started || ended) return number;
      started = true;
      const std::size_t rest = line.find_first_not_of(" \t", 3);
      content = rest != std::string_view::npos && line[rest] != '#';
    } else if (marker("...")) {
      ended = true;
    } else if (!blank && !(line[0] == '%' && !content)) {
      if (ended) return number;
      content = true;
    }
    if (end == text.size()) break;
  }
  return 0;
}

}  // namespace

YAML::Node load_yaml_text(const std::string& text, const std::string& source_name) {
  if (const int line = second_document_line(text); line > 0) {
    throw InputError(fmt::format("{}:{}: a second YAML document (expected one document)", source_name, line));
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: malformed YAML: {} (expected valid YAML)", source_name,
                                 e.mark.line + 1, e.msg));
  }
}

YamlMap YamlMap::parse(const std::string& text, const std::string& source_name) {
  return YamlMap(load_yaml_text(text, source_name), source_name);
}

YamlMap YamlMap::load_file(const std::string& path) {
  // A YAML file camstick reads (scenario, sweep, calibration, camera, node config) is a few
  // kB: a huge one is not one of them, and yaml-cpp would take gigabytes to say so.
  constexpr std::uintmax_t kLargest = 16u << 20;
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (!error && bytes > kLargest) {
    throw InputError(fmt::format("{}: {:.1f} MB is too large for a YAML input (expected at most {} MB)", path,
                                 static_cast<double>(bytes) / (1 << 20), kLargest >> 20));
  }
  return parse(read_file(path), path);
}

std::string YamlMap::full_key(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

std::string YamlMap::where(const std::string& key) const {
  const YAML::Node child = node_[key];
  const YAML::Mark mark = child ? child.Mark() : node_.Mark();
  const int line = mark.line >= 0 ? mark.line + 1 : 1;
  return fmt::format("{}:{}: key '{}'", file_, line, full_key(key));
}

void YamlMap::fail(const std::string& key, const std::string& found,
                   const std::string& expected) const {
  throw InputError(fmt::format("{} is {} (expected {})", where(key), found, expected));
}

bool YamlMap::has(const std::string& key) const {
  known_keys_.insert(key);
  return static_cast<bool>(node_[key]);
}

YAML::Node YamlMap::require(const std::string& key) {
  read_keys_.insert(key);
  known_keys_.insert(key);
  const YAML::Node child = node_[key];
  if (!child) {
    throw InputError(fmt::format("{}:{}: missing key '{}' (expected in this mapping)", file_,
                                 node_.Mark().line + 1, full_key(key)));
  }
  return child;
}

namespace {
bool scalar_to_double(const YAML::Node& node, double& value) {
  if (!node.IsScalar()) return false;
  const std::string text = node.Scalar();
  if (text == ".nan" || text == ".NaN" || text == ".NAN" || text == "nan" || text == "NaN") {
    value = std::nan("");
    return true;
  }
  try {
    value = node.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}
}  // namespace

double YamlMap::number(const std::string& key, double min, double max) {
  const YAML::Node child = require(key);
  double value = 0.0;
  if (!scalar_to_double(child, value)) {
    fail(key, child.IsScalar() ? "'" + child.Scalar() + "'" : "not a scalar", "a number");
  }
  if (!std::isfinite(value)) fail(key, child.Scalar(), "a finite number");
  if (value < min || value > max) {
    fail(key, fmt::format("{:g}", value), fmt::format("in [{:g}, {:g}]", min, max));
  }
  return value;
}

double YamlMap::number_or(const std::string& key, double fallback, double min, double max) {
  if (!has(key)) {
    read_keys_.insert(key);
    known_keys_.insert(key);
    return fallback;
  }
  return number(key, min, max);
}

long YamlMap::integer(const std::string& key, long min, long max) {
  const YAML::Node child = require(key);
  long value = 0;
  try {
    value = child.as<long>();
  } catch (const YAML::Exception&) {
    fail(key, child.IsScalar() ? "'" + child.Scalar() + "'" : "not a scalar", "an integer");
  }
  if (value < min || value > max) {
    fail(key, std::to_string(value), fmt::format("an integer in [{}, {}]", min, max));
  }
  return value;
}

long YamlMap::integer_or(const std::string& key, long fallback, long min, long max) {
  if (!has(key)) {
    read_keys_.insert(key);
    known_keys_.insert(key);
    return fallback;
  }
  return integer(key, min, max);
}

bool YamlMap::boolean(const std::string& key) {
  const YAML::Node child = require(key);
  try {
    return child.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, child.IsScalar() ? "'" + child.Scalar() + "'" : "not a scalar", "true or false");
  }
}

bool YamlMap::boolean_or(const std::string& key, bool fallback) {
  if (!has(key)) {
    read_keys_.insert(key);
    known_keys_.insert(key);
    return fallback;
  }
  return boolean(key);
}

std::string YamlMap::string(const std::string& key) {
  const YAML::Node child = require(key);
  if (!child.IsScalar()) fail(key, "not a scalar", "a string");
  return child.Scalar();
}

std::string YamlMap::string_or(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    read_keys_.insert(key);
    known_keys_.insert(key);
    return fallback;
  }
  return string(key);
}

std::string YamlMap::choice(const std::string& key, const std::set<std::string>& allowed) {
  const std::string value = string(key);
  if (!allowed.count(value)) {
    fail(key, "'" + value + "'", fmt::format("one of: {}", fmt::join(allowed, ", ")));
  }
  return value;
}

std::vector<double> YamlMap::numbers(const std::string& key, int size, double min, double max) {
  const YAML::Node child = require(key);
  if (!child.IsSequence()) fail(key, "not a sequence", "a list of numbers like [1, 2, 3]");
  if (size >= 0 && static_cast<int>(child.size()) != size) {
    fail(key, fmt::format("a list of {} numbers", child.size()),
         fmt::format("exactly {} numbers", size));
  }
  if (size < 0 && child.size() == 0) fail(key, "an empty list", "at least one number");
  std::vector<double> values;
  for (size_t i = 0; i < child.size(); ++i) {
    double value = 0.0;
    if (!scalar_to_double(child[i], value) || !std::isfinite(value)) {
      fail(key, fmt::format("'{}' at index {}", child[i].IsScalar() ? child[i].Scalar() : "?", i),
           "finite numbers");
    }
    if (value < min || value > max) {
      fail(key, fmt::format("{:g} at index {}", value, i), fmt::format("in [{:g}, {:g}]", min, max));
    }
    values.push_back(value);
  }
  return values;
}

Eigen::Vector3d YamlMap::vector3(const std::string& key) {
  const auto v = numbers(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Pose YamlMap::pose(const std::string& key) {
  YamlMap sub = map(key);
  const Eigen::Vector3d t = sub.vector3("t");
  Eigen::Matrix3d R;
  if (sub.has("rpy_deg") && sub.has("q_xyzw")) {
    sub.fail("q_xyzw", "given together with rpy_deg", "one rotation: rpy_deg or q_xyzw");
  }
  if (sub.has("q_xyzw")) {
    const auto q = sub.numbers("q_xyzw", 4);
    const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
    if (std::abs(quat.norm() - 1.0) > 1e-6) {
      sub.fail("q_xyzw", fmt::format("of norm {:.9g}", quat.norm()), "a unit quaternion");
    }
    R = quat.normalized().toRotationMatrix();
  } else if (sub.has("rpy_deg")) {
    const auto rpy = sub.numbers("rpy_deg", 3);
    const double d = units::kRadPerDeg;
    R = (Eigen::AngleAxisd(rpy[2] * d, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy[1] * d, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy[0] * d, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  } else {
    throw InputError(fmt::format("{} has no rotation (expected rpy_deg: [r, p, y] or q_xyzw: "
                                 "[qx, qy, qz, qw])",
                                 where(key)));
  }
  sub.finish();
  return se3::from_rt(R, t);
}

YamlMap YamlMap::map(const std::string& key) {
  const YAML::Node child = require(key);
  if (!child.IsMap()) fail(key, "not a mapping", "a mapping of 'key: value'");
  return YamlMap(child, file_, full_key(key));
}

YAML::Node YamlMap::raw(const std::string& key) { return require(key); }

std::vector<YamlMap> YamlMap::maps(const std::string& key) {
  const YAML::Node child = require(key);
  if (!child.IsSequence()) fail(key, "not a sequence", "a list of mappings");
  std::vector<YamlMap> out;
  for (size_t i = 0; i < child.size(); ++i) {
    out.emplace_back(child[i], file_, fmt::format("{}[{}]", full_key(key), i));
  }
  return out;
}

void YamlMap::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!read_keys_.count(key)) {
      std::vector<std::string> known(known_keys_.begin(), known_keys_.end());
      throw InputError(fmt::format("{}:{}: unknown key '{}' (expected one of: {})", file_,
                                   entry.first.Mark().line + 1, full_key(key),
                                   fmt::join(known, ", ")));
    }
  }
}

void emit_pose(YAML::Emitter& out, const Pose& T) {
  Eigen::Quaterniond q(T.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const Eigen::Vector3d& t = T.translation();
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "t" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.x() << t.y() << t.z()
      << YAML::EndSeq;
  out << YAML::Key << "q_xyzw" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.x() << q.y()
      << q.z() << q.w() << YAML::EndSeq;
  out << YAML::EndMap;
}

}  // namespace camstick::io
