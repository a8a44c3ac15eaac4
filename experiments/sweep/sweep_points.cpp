#include "experiments/sweep/sweep_points.h"

#include <fmt/format.h>

#include <cmath>
#include <numeric>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "experiments/sweep/sweep_metrics.h"
#include "render/scenario_scene.h"
#include "sim/scenario_overrides.h"

namespace camstick::experiments::sweep {
namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A stream of uniform numbers in [0, 1) from a seed (splitmix64: the same on every
/// platform and standard library, unlike std::uniform_real_distribution).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : state_(seed) {}
  double next() {
    state_ = splitmix64(state_);
    return static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

std::string number_text(double v) { return fmt::format("{}", v); }

/// The value of an axis at a fraction u in [0, 1): inside the range for a continuous axis,
/// else one of the listed values.
std::string axis_value_at(const Axis& axis, double u) {
  if (axis.continuous) {
    const double v = axis.logarithmic ? std::exp(std::log(axis.lo) + u * (std::log(axis.hi) - std::log(axis.lo)))
                                      : axis.lo + u * (axis.hi - axis.lo);
    return number_text(v);
  }
  const auto i =
      std::min(axis.values.size() - 1, static_cast<std::size_t>(u * static_cast<double>(axis.values.size())));
  return axis.values[i].Scalar();
}

/// The node at a dotted path of `root` (null when absent).
YAML::Node lookup(const YAML::Node& root, const std::string& key) {
  YAML::Node node;
  node.reset(root);
  size_t start = 0;
  while (node && start <= key.size()) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    YAML::Node child;
    if (node.IsSequence()) {
      const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
      if (!index || std::stoul(part) >= node.size()) return YAML::Node();
      child.reset(node[std::stoul(part)]);
    } else if (node.IsMap()) {
      child.reset(node[part]);
    } else {
      return YAML::Node();
    }
    node.reset(child);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

/// Base value of `key` times `factor`, as YAML text (a number or a flow list of numbers).
std::string scaled(const YAML::Node& base, const Axis& axis, const std::string& key, double factor) {
  const YAML::Node node = lookup(base, key);
  const auto number = [&](const YAML::Node& n) {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(
          fmt::format("{}: scale key '{}' is not a number in the base scenario (expected numbers)", axis.where, key));
    }
  };
  if (node && node.IsScalar()) return number_text(number(node) * factor);
  if (node && node.IsSequence()) {
    std::vector<std::string> parts;
    for (const YAML::Node& n : node) parts.push_back(number_text(number(n) * factor));
    return fmt::format("[{}]", fmt::join(parts, ", "));
  }
  throw InputError(
      fmt::format("{}: scale key '{}' is not in the base scenario (expected a key with a value to "
                  "multiply)",
                  axis.where, key));
}

YAML::Node base_document(const SweepDefinition& sweep) {
  const std::string text = io::read_file(sweep.scenario);
  return YAML::Load(config::overridden_text(text, sweep.fixed, sweep.scenario.string()));
}

SweepPoint build_point(const SweepDefinition& sweep, const YAML::Node& base, std::size_t index,
                       std::vector<std::string> values) {
  SweepPoint p;
  p.index = index;
  p.values = std::move(values);
  p.overrides = sweep.fixed;
  p.pipeline = sweep.pipeline;
  for (size_t a = 0; a < sweep.axes.size(); ++a) {
    const Axis& axis = sweep.axes[a];
    const std::string& value = p.values[a];
    for (size_t k = 0; k < axis.keys.size(); ++k) {
      const std::string& key = axis.keys[k];
      if (key.rfind("pipeline.", 0) == 0) {
        set_pipeline_field(p.pipeline, key.substr(9), YAML::Node(value), axis.where);
        continue;
      }
      std::string text = value;
      if (axis.mode == AxisMode::kScale) {
        text = scaled(base, axis, key, std::stod(value));
      } else if (axis.factors[k] != 1.0) {
        text = number_text(std::stod(value) * axis.factors[k]);
      }
      // An axis key set by `set:` as well is the axis' (the later override wins).
      std::erase_if(p.overrides, [&](const config::Override& o) { return o.key == key; });
      p.overrides.push_back({key, text});
    }
  }
  return p;
}

}  // namespace

std::vector<SweepPoint> make_points(const SweepDefinition& sweep) {
  const YAML::Node base = base_document(sweep);
  std::vector<SweepPoint> points;
  const size_t axes = sweep.axes.size();
  if (sweep.sampling == Sampling::kGrid) {
    size_t total = 1;
    for (const Axis& a : sweep.axes) total *= a.values.size();
    for (size_t i = 0; i < total; ++i) {
      std::vector<std::string> values(axes);
      size_t rest = i;
      for (size_t a = axes; a-- > 0;) {
        const auto& v = sweep.axes[a].values;
        values[a] = v[rest % v.size()].Scalar();
        rest /= v.size();
      }
      points.push_back(build_point(sweep, base, i, std::move(values)));
    }
    return points;
  }
  const size_t n = static_cast<size_t>(sweep.sample_count);
  Uniform uniform(splitmix64(sweep.seed ^ 0x5EEDULL));
  std::vector<std::vector<double>> u(axes, std::vector<double>(n));
  for (size_t a = 0; a < axes; ++a) {
    if (sweep.sampling == Sampling::kRandom) {
      for (double& x : u[a]) x = uniform.next();
    } else {
      // Latin hypercube: stratum s of n gets one draw; a Fisher-Yates shuffle pairs the
      // strata of different axes at random.
      std::vector<size_t> strata(n);
      std::iota(strata.begin(), strata.end(), 0);
      for (size_t i = n; i-- > 1;) std::swap(strata[i], strata[static_cast<size_t>(uniform.next() * (i + 1))]);
      for (size_t i = 0; i < n; ++i)
        u[a][i] = (static_cast<double>(strata[i]) + uniform.next()) / static_cast<double>(n);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    std::vector<std::string> values(axes);
    for (size_t a = 0; a < axes; ++a) values[a] = axis_value_at(sweep.axes[a], u[a][i]);
    points.push_back(build_point(sweep, base, i, std::move(values)));
  }
  return points;
}

std::uint64_t run_seed(const SweepDefinition& sweep, std::size_t point_index, int seed_index) {
  const std::uint64_t s = splitmix64(sweep.seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(seed_index + 1));
  // Scenario seeds are read as non-negative YAML integers: keep them below 2^62.
  if (sweep.common_seeds) return s >> 2;
  return splitmix64(s ^ (0xD1B54A32D192ED03ULL * static_cast<std::uint64_t>(point_index + 1))) >> 2;
}

sim::Scenario point_scenario(const SweepDefinition& sweep, const SweepPoint& point, std::uint64_t seed) {
  std::vector<config::Override> overrides = point.overrides;
  std::erase_if(overrides, [](const config::Override& o) { return o.key == "seed"; });
  overrides.push_back({"seed", std::to_string(seed)});
  return sim::load_scenario(sweep.scenario.string(), overrides);
}

void check_point(const SweepDefinition& sweep, const SweepPoint& point) {
  std::vector<std::string> label;
  for (size_t a = 0; a < sweep.axes.size(); ++a) label.push_back(sweep.axes[a].name + "=" + point.values[a]);
  try {
    const sim::Scenario scenario = point_scenario(sweep, point, run_seed(sweep, point.index, 0));
    if (point.pipeline.vision == "rendered") render::make_render_scene(scenario);
    if (point.pipeline.fuse && point.pipeline.fuse_calibration == "estimated" && !point.pipeline.calibrate) {
      throw InputError(
          "pipeline.fuse_calibration is 'estimated' without pipeline.calibrate (expected calibrate: "
          "true, or fuse_calibration: truth)");
    }
    for (const std::string& name : sweep.metrics) {
      const std::string missing = missing_stage(*find_metric(name), point.pipeline);
      if (!missing.empty()) {
        throw InputError(fmt::format("metric '{}' needs {} (expected a pipeline that produces it)", name, missing));
      }
    }
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: point {} ({}): {}", sweep.file, point.index, fmt::join(label, ", "), e.what()));
  }
}

}  // namespace camstick::experiments::sweep
