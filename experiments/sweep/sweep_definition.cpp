#include "experiments/sweep/sweep_definition.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "core/errors.h"
#include "core/fusion/filter_registry.h"
#include "core/io/atomic_file.h"
#include "core/io/yaml_map.h"
#include "experiments/sweep/sweep_metrics.h"
#include "experiments/sweep/sweep_points.h"

namespace camstick::experiments::sweep {
namespace {

bool is_number(const YAML::Node& node) {
  if (!node.IsScalar()) return false;
  try {
    const double v = node.as<double>();
    return std::isfinite(v);
  } catch (const YAML::Exception&) {
    return false;
  }
}

YAML::Node number_node(double v) { return YAML::Node(fmt::format("{}", v)); }

std::vector<YAML::Node> read_range(io::YamlMap& axis, const std::string& key, bool logarithmic, Axis& out) {
  io::YamlMap range = axis.map(key);
  const double from = range.number("from");
  const double to = range.number("to");
  const long count = range.integer("count", 1, 100000);
  range.finish();
  if (logarithmic && (from <= 0.0 || to <= 0.0)) {
    axis.fail(key, fmt::format("from {} to {}", from, to), "positive ends for a logarithmic range");
  }
  if (count == 1 && from != to) axis.fail(key, "count 1 with from != to", "count >= 2, or from == to");
  out.continuous = true;
  out.logarithmic = logarithmic;
  out.lo = std::min(from, to);
  out.hi = std::max(from, to);
  std::vector<YAML::Node> values;
  for (long i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    values.push_back(number_node(logarithmic ? std::exp(std::log(from) + f * (std::log(to) - std::log(from)))
                                             : from + f * (to - from)));
  }
  return values;
}

Axis read_axis(io::YamlMap& axis) {
  Axis a;
  const int modes = (axis.has("key") ? 1 : 0) + (axis.has("keys") ? 1 : 0) + (axis.has("scale") ? 1 : 0);
  if (modes != 1) {
    throw InputError(fmt::format("{} has {} of key/keys/scale (expected exactly one)", axis.where("key"), modes));
  }
  const auto string_list = [&](const std::string& key) {
    std::vector<std::string> out;
    const YAML::Node node = axis.raw(key);
    if (!node.IsSequence() || node.size() == 0) axis.fail(key, "not a non-empty list", "a list of dotted keys");
    for (const YAML::Node& k : node) {
      if (!k.IsScalar() || k.Scalar().empty()) axis.fail(key, "a list with a non-key element", "dotted keys");
      out.push_back(k.Scalar());
    }
    return out;
  };
  if (axis.has("key")) {
    a.keys = {axis.string("key")};
  } else if (axis.has("keys")) {
    a.keys = string_list("keys");
  } else {
    a.mode = AxisMode::kScale;
    a.keys = string_list("scale");
  }
  a.name = axis.string_or("name", a.keys.size() == 1 ? a.keys.front() : "");
  if (a.name.empty()) axis.fail("name", "missing", "a name for an axis over several keys");
  a.where = axis.where(axis.has("key") ? "key" : axis.has("keys") ? "keys" : "scale");
  if (axis.has("factors")) {
    a.factors = axis.numbers("factors", static_cast<int>(a.keys.size()));
    if (a.mode == AxisMode::kScale) axis.fail("factors", "given", "no factors on a scale axis (it multiplies)");
  } else {
    a.factors.assign(a.keys.size(), 1.0);
  }
  const int sources = (axis.has("values") ? 1 : 0) + (axis.has("range") ? 1 : 0) + (axis.has("log_range") ? 1 : 0);
  if (sources != 1) {
    throw InputError(fmt::format("{}: axis '{}' has {} of values/range/log_range (expected exactly one)",
                                 axis.where("values"), a.name, sources));
  }
  if (axis.has("values")) {
    const YAML::Node values = axis.raw("values");
    if (!values.IsSequence() || values.size() == 0) {
      axis.fail("values", values.IsSequence() ? "an empty list" : "not a list", "a non-empty list of values");
    }
    std::set<std::string> seen;
    for (const YAML::Node& v : values) {
      if (!v.IsScalar()) axis.fail("values", "a list with a non-scalar element", "scalars (numbers or names)");
      if (!seen.insert(v.Scalar()).second) axis.fail("values", "'" + v.Scalar() + "' twice", "distinct values");
      a.values.push_back(YAML::Clone(v));
    }
  } else {
    const bool logarithmic = axis.has("log_range");
    a.values = read_range(axis, logarithmic ? "log_range" : "range", logarithmic, a);
  }
  for (const YAML::Node& v : a.values) a.numeric = a.numeric && is_number(v);
  if ((a.mode == AxisMode::kScale || a.factors != std::vector<double>(a.keys.size(), 1.0)) && !a.numeric) {
    axis.fail("values", "not all numbers", "numbers on an axis that scales or has factors");
  }
  axis.finish();
  return a;
}

Finding read_finding(io::YamlMap& f, const SweepDefinition& d) {
  Finding out;
  out.kind = f.choice("kind", {"best", "threshold", "reference"});
  out.metric = f.string("metric");
  if (std::find(d.metrics.begin(), d.metrics.end(), out.metric) == d.metrics.end()) {
    f.fail("metric", "'" + out.metric + "'", "one of the sweep's metrics");
  }
  const auto is_axis = [&](const std::string& name) {
    for (const Axis& a : d.axes) {
      if (a.name == name) return true;
    }
    return false;
  };
  if (out.kind == "threshold") {
    out.below = f.number("below");
    const YAML::Node cost = f.raw("cost");
    if (!cost.IsSequence() || cost.size() == 0) f.fail("cost", "not a non-empty list", "a list of axis names");
    for (const YAML::Node& c : cost) {
      if (!c.IsScalar() || !is_axis(c.Scalar()))
        f.fail("cost", "'" + (c.IsScalar() ? c.Scalar() : "?") + "'", "axis names");
      out.cost.push_back(c.Scalar());
    }
  }
  const auto axis_values = [&](const std::string& key) {
    std::vector<std::pair<std::string, std::string>> out_values;
    io::YamlMap m = f.map(key);
    for (const auto& entry : m.node()) {
      const std::string name = entry.first.as<std::string>();
      if (!is_axis(name)) m.fail(name, "not an axis", "the name of an axis");
      const YAML::Node v = m.raw(name);
      if (!v.IsScalar()) m.fail(name, "not a scalar", "one of the axis' values");
      out_values.emplace_back(name, v.Scalar());
    }
    m.finish();
    return out_values;
  };
  if (out.kind == "reference") out.at = axis_values("at");
  if (f.has("where")) out.where = axis_values("where");
  f.finish();
  return out;
}

}  // namespace

void set_pipeline_field(Pipeline& p, const std::string& field, const YAML::Node& value, const std::string& where) {
  const std::string text = value.IsScalar() ? value.Scalar() : "(not a scalar)";
  const auto fail = [&](const std::string& expected) {
    throw InputError(fmt::format("{}: pipeline.{} is '{}' (expected {})", where, field, text, expected));
  };
  const auto boolean = [&] {
    if (text == "true") return true;
    if (text == "false") return false;
    fail("true or false");
    return false;
  };
  if (field == "vision") {
    if (text != "oracle" && text != "rendered") fail("oracle or rendered");
    p.vision = text;
  } else if (field == "calibrate") {
    p.calibrate = boolean();
  } else if (field == "fuse") {
    p.fuse = boolean();
  } else if (field == "filter") {
    const auto names = fusion::filter_names();
    if (std::find(names.begin(), names.end(), text) == names.end())
      fail(fmt::format("one of {}", fmt::join(names, ", ")));
    p.filter = text;
  } else if (field == "fuse_calibration") {
    if (text != "truth" && text != "estimated") fail("truth or estimated");
    p.fuse_calibration = text;
  } else if (field == "controllers") {
    if (text != "1" && text != "2") fail("1 or 2");
    p.controllers = text == "1" ? 1 : 2;
  } else {
    throw InputError(
        fmt::format("{}: unknown pipeline setting '{}' (expected one of vision, calibrate, fuse, "
                    "filter, fuse_calibration, controllers)",
                    where, field));
  }
}

SweepDefinition read_sweep(const std::string& path) {
  SweepDefinition d;
  d.file = path;
  d.text = io::read_file(path);
  io::YamlMap top = io::YamlMap::parse(d.text, path);
  d.name = top.string("name");
  d.question = top.string_or("question", "");
  d.scenario = std::filesystem::path(path).parent_path() / top.string("scenario");
  if (top.has("set")) {
    io::YamlMap set = top.map("set");
    std::vector<std::string> arguments;
    for (const auto& entry : set.node()) {
      const std::string key = entry.first.as<std::string>();
      YAML::Emitter e;
      e << YAML::Flow << set.raw(key);
      arguments.push_back(key + "=" + e.c_str());
    }
    set.finish();
    d.fixed = config::parse_overrides(arguments);
  }
  d.seed = static_cast<std::uint64_t>(top.integer("seed", 0));
  d.seeds = static_cast<int>(top.integer("seeds", 1, 1000));
  d.common_seeds = !top.has("seed_mode") || top.choice("seed_mode", {"common", "per_point"}) == "common";

  io::YamlMap pipeline = top.map("pipeline");
  for (const auto& entry : pipeline.node()) {
    const std::string field = entry.first.as<std::string>();
    set_pipeline_field(d.pipeline, field, pipeline.raw(field), pipeline.where(field));
  }
  pipeline.finish();

  const YAML::Node axes = top.raw("axes");
  if (!axes.IsSequence() || axes.size() == 0) top.fail("axes", "not a non-empty list", "a list of axes");
  for (io::YamlMap& axis : top.maps("axes")) d.axes.push_back(read_axis(axis));
  std::set<std::string> names;
  for (const Axis& a : d.axes) {
    if (!names.insert(a.name).second)
      throw InputError(fmt::format("{}: axis name '{}' twice (expected distinct)", a.where, a.name));
  }

  if (top.has("sampling")) {
    const YAML::Node s = top.raw("sampling");
    if (s.IsScalar() && s.Scalar() == "grid") {
      d.sampling = Sampling::kGrid;
    } else if (s.IsMap() && s.size() == 1 && (s["random"] || s["latin_hypercube"])) {
      io::YamlMap m = top.map("sampling");
      const bool random = m.has("random");
      d.sampling = random ? Sampling::kRandom : Sampling::kLatinHypercube;
      d.sample_count = static_cast<int>(m.integer(random ? "random" : "latin_hypercube", 1, 100000));
      m.finish();
    } else {
      top.fail("sampling", "not grid, {random: N} or {latin_hypercube: N}", "one of those");
    }
  }

  if (d.sampling == Sampling::kGrid) {
    // Refused by its size before any point is built (5 axes of 100 values would take
    // 10^10 points and all the memory there is to say so).
    constexpr double kMostPoints = 100000;
    double points = 1;
    std::string sizes;
    for (const Axis& a : d.axes) {
      points *= static_cast<double>(a.values.size());
      sizes += fmt::format("{}{}", sizes.empty() ? "" : " x ", a.values.size());
    }
    if (points > kMostPoints) {
      throw InputError(
          fmt::format("{}: the grid has {:.0f} points ({}; expected at most {:.0f}: fewer values, or "
                      "sampling: {{latin_hypercube: N}})",
                      top.where("axes"), points, sizes, kMostPoints));
    }
  }

  const YAML::Node metrics = top.raw("metrics");
  if (!metrics.IsSequence() || metrics.size() == 0)
    top.fail("metrics", "not a non-empty list", "a list of metric names");
  for (const YAML::Node& m : metrics) {
    const std::string name = m.IsScalar() ? m.Scalar() : "";
    const MetricInfo* info = find_metric(name);
    if (!info) {
      throw InputError(fmt::format("{}: unknown metric '{}' (expected one of: {})", top.where("metrics"), name,
                                   fmt::join(metric_names(), ", ")));
    }
    d.metrics.push_back(name);
  }
  if (top.has("findings")) {
    for (io::YamlMap& f : top.maps("findings")) d.findings.push_back(read_finding(f, d));
  }
  top.finish();
  // Every point must be a valid scenario and pipeline, and produce the metrics: check
  // them all now (cheap: no simulation), so a bad axis value fails before any run.
  for (const SweepPoint& point : make_points(d)) {
    check_point(d, point);
  }
  return d;
}

}  // namespace camstick::experiments::sweep
