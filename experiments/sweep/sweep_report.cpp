#include "experiments/sweep/sweep_report.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "core/io/atomic_file.h"
#include "core/io/output_set.h"
#include "core/io/relative_path.h"
#include "core/system/spawn.h"
#include "core/version.h"
#include "experiments/figures.h"
#include "experiments/sweep/sweep_metrics.h"

namespace camstick::experiments::sweep {
namespace {

using Json = nlohmann::ordered_json;
/// values[point][metric][seed]; NaN where a run produced nothing.
using Table = std::vector<std::vector<std::vector<double>>>;

std::string num(double v) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.3g}", v);
}

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "nan"; }

bool same_value(const Axis& axis, const std::string& a, const std::string& b) {
  if (!axis.numeric) return a == b;
  try {
    const double x = std::stod(a), y = std::stod(b);
    return std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(x));
  } catch (const std::exception&) {
    return false;
  }
}

std::string unit_suffix(const std::string& metric) {
  const std::string& unit = find_metric(metric)->unit;
  return unit == "1" ? "" : " " + unit;
}

/// The mean over seeds of the per-seed average over `group` (points).
Interval group_interval(const Table& t, const std::vector<std::size_t>& group, std::size_t metric, int seeds) {
  std::vector<double> per_seed;
  for (int s = 0; s < seeds; ++s) {
    double sum = 0.0;
    long n = 0;
    for (std::size_t p : group) {
      const double v = t[p][metric][static_cast<std::size_t>(s)];
      if (std::isfinite(v)) {
        sum += v;
        ++n;
      }
    }
    per_seed.push_back(n ? sum / static_cast<double>(n) : std::nan(""));
  }
  return interval95(per_seed);
}

std::string interval_text(const Interval& i, const std::string& unit) {
  if (i.n == 0) return "n/a";
  if (i.n < 2) return fmt::format("{}{}", num(i.mean), unit);
  return fmt::format("{}{} [{}, {}]", num(i.mean), unit, num(i.low), num(i.high));
}

struct Context {
  const SweepDefinition& sweep;
  const std::vector<SweepPoint>& points;
  const Table& table;
  std::size_t metric_index(const std::string& name) const {
    return static_cast<std::size_t>(std::find(sweep.metrics.begin(), sweep.metrics.end(), name) -
                                    sweep.metrics.begin());
  }
  std::size_t axis_index(const std::string& name) const {
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      if (sweep.axes[a].name == name) return a;
    }
    return sweep.axes.size();
  }
  bool matches(const SweepPoint& p, const std::vector<std::pair<std::string, std::string>>& values) const {
    for (const auto& [name, value] : values) {
      const std::size_t a = axis_index(name);
      if (!same_value(sweep.axes[a], p.values[a], value)) return false;
    }
    return true;
  }
  std::string label(const SweepPoint& p, const std::vector<std::size_t>& axes) const {
    std::vector<std::string> parts;
    for (std::size_t a : axes) parts.push_back(sweep.axes[a].name + "=" + p.values[a]);
    return fmt::format("{}", fmt::join(parts, ", "));
  }
};

/// Groups of points that share the values of `axes`, in the order of their first point.
std::vector<std::vector<std::size_t>> groups_by(const Context& c, const std::vector<std::size_t>& axes,
                                                const std::vector<std::size_t>& candidates) {
  std::vector<std::vector<std::size_t>> groups;
  std::map<std::string, std::size_t> slot;
  for (std::size_t p : candidates) {
    std::string key;
    for (std::size_t a : axes) key += c.points[p].values[a] + '\x1f';
    const auto [it, inserted] = slot.emplace(key, groups.size());
    if (inserted) groups.emplace_back();
    groups[it->second].push_back(p);
  }
  return groups;
}

std::string finding_text(const Context& c, const Finding& f) {
  const std::size_t m = c.metric_index(f.metric);
  const std::string unit = unit_suffix(f.metric);
  std::vector<std::size_t> candidates;
  for (const SweepPoint& p : c.points) {
    if (c.matches(p, f.where)) candidates.push_back(p.index);
  }
  std::string scope;
  if (!f.where.empty()) {
    std::vector<std::string> parts;
    for (const auto& [name, value] : f.where) parts.push_back(name + "=" + value);
    scope = fmt::format(" (points with {})", fmt::join(parts, ", "));
  }
  if (candidates.empty()) return fmt::format("No point matches{}.", scope);
  std::vector<std::size_t> all_axes;
  for (std::size_t a = 0; a < c.sweep.axes.size(); ++a) all_axes.push_back(a);
  if (f.kind == "best") {
    std::size_t best = candidates.front();
    Interval best_i = group_interval(c.table, {best}, m, c.sweep.seeds);
    for (std::size_t p : candidates) {
      const Interval i = group_interval(c.table, {p}, m, c.sweep.seeds);
      if (i.n > 0 && (best_i.n == 0 || i.mean < best_i.mean)) {
        best = p;
        best_i = i;
      }
    }
    return fmt::format("The lowest mean {}{} is {} at {}.", f.metric, scope, interval_text(best_i, unit),
                       c.label(c.points[best], all_axes));
  }
  if (f.kind == "threshold") {
    std::vector<std::size_t> cost_axes;
    for (const std::string& name : f.cost) cost_axes.push_back(c.axis_index(name));
    std::optional<std::size_t> cheapest;
    double cheapest_cost = 0.0;
    Interval cheapest_i;
    long reaching = 0;
    for (std::size_t p : candidates) {
      const Interval i = group_interval(c.table, {p}, m, c.sweep.seeds);
      // Reached when the whole 95 % interval (the mean with one seed) is below the target.
      const double upper = i.n >= 2 ? i.high : i.mean;
      if (i.n == 0 || !(upper < f.below)) continue;
      ++reaching;
      double cost = 1.0;
      for (std::size_t a : cost_axes) cost *= std::stod(c.points[p].values[a]);
      if (!cheapest || cost < cheapest_cost) {
        cheapest = p;
        cheapest_cost = cost;
        cheapest_i = i;
      }
    }
    const std::string cost_name = fmt::format("{}", fmt::join(f.cost, " x "));
    if (!cheapest) {
      return fmt::format("No point{} has {} below {}{} with its 95 % interval ({} points tried).", scope, f.metric,
                         num(f.below), unit, candidates.size());
    }
    return fmt::format(
        "{} of {} points{} have {} below {}{} with their whole 95 % interval; the one with the "
        "smallest {} ({}) is {}: {}.",
        reaching, candidates.size(), scope, f.metric, num(f.below), unit, cost_name, num(cheapest_cost),
        c.label(c.points[*cheapest], all_axes), interval_text(cheapest_i, unit));
  }
  // reference: the groups over the axes named in `at`, averaged over the other axes.
  std::vector<std::size_t> at_axes;
  for (const auto& [name, value] : f.at) at_axes.push_back(c.axis_index(name));
  const auto groups = groups_by(c, at_axes, candidates);
  std::optional<Interval> reference;
  std::vector<std::pair<double, std::size_t>> ranking;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Interval i = group_interval(c.table, groups[g], m, c.sweep.seeds);
    if (i.n > 0) ranking.emplace_back(i.mean, g);
    if (c.matches(c.points[groups[g].front()], f.at)) reference = i;
  }
  std::sort(ranking.begin(), ranking.end());
  std::vector<std::string> at_parts;
  for (const auto& [name, value] : f.at) at_parts.push_back(name + "=" + value);
  if (!reference) return fmt::format("No point{} has {}.", scope, fmt::join(at_parts, ", "));
  std::size_t rank = 1;
  while (rank <= ranking.size() && ranking[rank - 1].first < reference->mean) ++rank;
  const auto& best_group = groups[ranking.front().second];
  const Interval best_i = group_interval(c.table, best_group, m, c.sweep.seeds);
  const bool others = at_axes.size() < c.sweep.axes.size();
  return fmt::format("At {}{}, {} is {}{}; it ranks {} of {} (lowest first); the lowest is {} at {}.",
                     fmt::join(at_parts, ", "), scope, f.metric, interval_text(*reference, unit),
                     others ? " (averaged over the other axes)" : "", rank, ranking.size(), interval_text(best_i, unit),
                     c.label(c.points[best_group.front()], at_axes));
}

std::string effect_text(const Context& c, std::size_t axis, std::size_t m) {
  std::vector<std::size_t> all(c.points.size());
  for (std::size_t p = 0; p < all.size(); ++p) all[p] = p;
  const auto groups = groups_by(c, {axis}, all);
  const std::string& metric = c.sweep.metrics[m];
  std::vector<std::string> parts;
  std::vector<double> means;
  for (const auto& g : groups) {
    const Interval i = group_interval(c.table, g, m, c.sweep.seeds);
    parts.push_back(fmt::format("{} at {}", num(i.mean), c.points[g.front()].values[axis]));
    means.push_back(i.mean);
  }
  std::string change;
  if (means.size() >= 2 && std::isfinite(means.front()) && std::isfinite(means.back()) && means.front() != 0.0) {
    change = fmt::format("; {:+.0f} % from the first to the last value", 100.0 * (means.back() / means.front() - 1.0));
  }
  return fmt::format("{}{} over {}: {}{}.", metric,
                     unit_suffix(metric).empty() ? "" : " [" + unit_suffix(metric).substr(1) + "]",
                     c.sweep.axes[axis].name, fmt::join(parts, ", "), change);
}

std::string pipeline_text(const Pipeline& p) {
  std::string text = fmt::format("vision {}", p.vision);
  if (p.calibrate) text += ", hand-eye calibration";
  if (p.fuse) {
    text += fmt::format(", fusion with {} from {} controller{} with the {} X_1, X_2", p.filter, p.controllers,
                        p.controllers == 1 ? "" : "s", p.fuse_calibration == "truth" ? "true" : "estimated");
  }
  return text;
}

}  // namespace

double student_t95(long dof) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return std::nan("");
  if (dof <= 30) return table[dof - 1];
  // Cornish-Fisher expansion about the normal quantile (error below 1e-3 beyond 30).
  const double z = 1.959964, d = static_cast<double>(dof);
  return z + (z * z * z + z) / (4.0 * d) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96.0 * d * d);
}

Interval interval95(const std::vector<double>& values) {
  Interval out;
  double sum = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) {
      sum += v;
      ++out.n;
    } else {
      ++out.missing;
    }
  }
  if (out.n == 0) {
    out.mean = out.low = out.high = out.std = std::nan("");
    return out;
  }
  out.mean = sum / static_cast<double>(out.n);
  double squares = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) squares += (v - out.mean) * (v - out.mean);
  }
  if (out.n < 2) {
    out.std = out.low = out.high = std::nan("");
    return out;
  }
  out.std = std::sqrt(squares / static_cast<double>(out.n - 1));
  const double half = student_t95(out.n - 1) * out.std / std::sqrt(static_cast<double>(out.n));
  out.low = out.mean - half;
  out.high = out.mean + half;
  return out;
}

namespace {

/// results.json: the sweep, then every point with its runs and the summary of each metric.
Json results_json(const SweepDefinition& sweep, const std::vector<SweepPoint>& points,
                  const std::vector<Json>& documents, const Table& table, const std::string& command_line,
                  const std::string& commit, const std::string& relative) {
  const std::size_t metrics = sweep.metrics.size();
  Json json;
  json["sweep"] = sweep.name;
  json["question"] = sweep.question;
  json["command"] = command_line;
  json["commit"] = commit;
  json["scenario"] = relative;
  json["seeds"] = sweep.seeds;
  json["seed_mode"] = sweep.common_seeds ? "common" : "per_point";
  json["pipeline"] = pipeline_text(sweep.pipeline);
  Json axes = Json::array();
  for (const Axis& a : sweep.axes) {
    axes.push_back({{"name", a.name}, {"keys", a.keys}, {"mode", a.mode == AxisMode::kScale ? "scale" : "set"}});
  }
  json["axes"] = axes;
  Json metric_list = Json::array();
  for (const std::string& m : sweep.metrics) {
    const MetricInfo& info = *find_metric(m);
    metric_list.push_back({{"name", m}, {"unit", info.unit}, {"description", info.description}});
  }
  json["metrics"] = metric_list;
  Json point_list = Json::array();
  for (std::size_t p = 0; p < points.size(); ++p) {
    Json doc = documents[p];
    doc.erase("sweep");
    doc.erase("fingerprint");
    Json stats = Json::object();
    for (std::size_t m = 0; m < metrics; ++m) {
      const Interval i = interval95(table[p][m]);
      const auto j = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
      stats[sweep.metrics[m]] = {
          {"n", i.n}, {"mean", j(i.mean)}, {"std", j(i.std)}, {"ci95_low", j(i.low)}, {"ci95_high", j(i.high)}};
    }
    doc["summary"] = stats;
    point_list.push_back(std::move(doc));
  }
  json["points"] = point_list;

  return json;
}

/// The plots' data: plots/effects.csv (per axis value: grid group means, else every point)
/// and plots/heat.csv (the first two axes of a grid; only the header otherwise).
std::pair<std::string, std::string> plot_data(const Context& c, const Table& table) {
  const SweepDefinition& sweep = c.sweep;
  const std::vector<SweepPoint>& points = c.points;
  const std::size_t metrics = sweep.metrics.size();
  std::string effects = "metric,unit,axis,numeric,logarithmic,value,mean,low,high\n";
  std::vector<std::size_t> all(points.size());
  for (std::size_t p = 0; p < all.size(); ++p) all[p] = p;
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    const Axis& axis = sweep.axes[a];
    const auto groups =
        sweep.sampling == Sampling::kGrid ? groups_by(c, {a}, all) : std::vector<std::vector<std::size_t>>();
    for (std::size_t m = 0; m < metrics; ++m) {
      const auto row = [&](const std::vector<std::size_t>& g) {
        const Interval i = group_interval(table, g, m, sweep.seeds);
        effects += fmt::format("{},{},{},{},{},{},{},{},{}\n", sweep.metrics[m], find_metric(sweep.metrics[m])->unit,
                               axis.name, axis.numeric ? 1 : 0, axis.logarithmic ? 1 : 0, points[g.front()].values[a],
                               csv_number(i.mean), csv_number(i.low), csv_number(i.high));
      };
      if (sweep.sampling == Sampling::kGrid) {
        for (const auto& g : groups) row(g);
      } else {
        for (std::size_t p : all) row({p});
      }
    }
  }
  std::string heat = "metric,x_axis,y_axis,x,y,mean\n";
  if (sweep.sampling == Sampling::kGrid && sweep.axes.size() >= 2) {
    for (const auto& g : groups_by(c, {0, 1}, all)) {
      for (std::size_t m = 0; m < metrics; ++m) {
        heat += fmt::format("{},{},{},{},{},{}\n", sweep.metrics[m], sweep.axes[0].name, sweep.axes[1].name,
                            points[g.front()].values[0], points[g.front()].values[1],
                            csv_number(group_interval(table, g, m, sweep.seeds).mean));
      }
    }
  }

  return {effects, heat};
}

}  // namespace

std::filesystem::path write_sweep_report(const SweepDefinition& sweep, const std::vector<SweepPoint>& points,
                                         const std::vector<Json>& documents, const SweepOptions& options) {
  const std::size_t metrics = sweep.metrics.size();
  Table table(points.size(),
              std::vector<std::vector<double>>(metrics, std::vector<double>(static_cast<size_t>(sweep.seeds))));
  for (std::size_t p = 0; p < points.size(); ++p) {
    const Json& runs = documents[p].at("runs");
    for (std::size_t s = 0; s < runs.size(); ++s) {
      for (std::size_t m = 0; m < metrics; ++m) {
        const Json& v = runs[s].at("metrics").at(sweep.metrics[m]);
        table[p][m][s] = v.is_number() ? v.get<double>() : std::nan("");
      }
    }
  }
  const Context c{sweep, points, table};
  const std::string commit = git_commit();
  // The scenario relative to the source tree, so that the outputs do not name the machine.
  const std::string relative = io::relative_if_below(sweep.scenario, CAMSTICK_SOURCE_DIR);

  // CSV: one row per point and seed.
  std::string csv = "point,seed_index,seed";
  for (const Axis& a : sweep.axes) csv += "," + a.name;
  for (const std::string& m : sweep.metrics) csv += "," + m;
  csv += "\n";
  for (std::size_t p = 0; p < points.size(); ++p) {
    const Json& runs = documents[p]["runs"];
    for (std::size_t s = 0; s < runs.size(); ++s) {
      csv += fmt::format("{},{},{}", p, s, runs[s]["seed"].get<std::uint64_t>());
      for (const std::string& v : points[p].values) csv += "," + v;
      for (std::size_t m = 0; m < metrics; ++m) csv += "," + csv_number(table[p][m][s]);
      csv += "\n";
    }
  }

  // JSON: the sweep, then every point with its runs and summary.
  const Json json = results_json(sweep, points, documents, table, options.command_line, commit, relative);

  // Markdown.
  std::string md = fmt::format("# Sweep {}\n\n", sweep.name);
  if (!sweep.question.empty()) md += fmt::format("Question: {}\n\n", sweep.question);
  std::vector<std::string> fixed;
  for (const config::Override& o : sweep.fixed) fixed.push_back(fmt::format("`{}={}`", o.key, o.value));
  md += fmt::format(
      "Generated by `{}` at commit `{}` (camstick {}); the same bytes for any --jobs, any number of mpirun ranks and "
      "after --resume. Base scenario `{}`{}; pipeline: {}; {} point{} ({}), {} seed{} each ({}); every run simulates "
      "dataset 1 of the point's scenario with its seed.\n\n",
      options.command_line, commit, version(), relative,
      fixed.empty() ? "" : fmt::format(" with {}", fmt::join(fixed, ", ")), pipeline_text(sweep.pipeline),
      points.size(), points.size() == 1 ? "" : "s",
      sweep.sampling == Sampling::kGrid     ? "grid"
      : sweep.sampling == Sampling::kRandom ? fmt::format("random sampling, seed {}", sweep.seed)
                                            : fmt::format("Latin-hypercube sampling, seed {}", sweep.seed),
      sweep.seeds, sweep.seeds == 1 ? "" : "s",
      sweep.common_seeds ? "common seeds: run k of every point uses the same seed" : "seeds per point");
  md +=
      "Intervals are 95 % Student-t intervals over the seeds (mean +- t(0.975, n-1) s / sqrt(n)); with several "
      "axes, a value 'at' an axis value is the mean over the points of the other axes, its interval over the "
      "seeds of that mean.\n\n";
  if (!sweep.findings.empty()) {
    md += "## Findings\n\n";
    for (const Finding& f : sweep.findings) md += "- " + finding_text(c, f) + "\n";
    md += "\n";
  }
  if (sweep.sampling == Sampling::kGrid) {
    md += "## Each axis' effect\n\n";
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      for (std::size_t m = 0; m < metrics; ++m) md += "- " + effect_text(c, a, m) + "\n";
    }
    md += "\n";
  }
  md += "## Metrics\n\n";
  for (const std::string& m : sweep.metrics) {
    const MetricInfo& info = *find_metric(m);
    md += fmt::format("- `{}` ({}): {}\n", m, info.unit == "1" ? "dimensionless" : info.unit, info.description);
  }
  md += "\n## Points (mean [95 % interval] over the seeds)\n\n|";
  for (const Axis& a : sweep.axes) md += " " + a.name + " |";
  for (const std::string& m : sweep.metrics) md += " " + m + " |";
  md += "\n|";
  for (std::size_t k = 0; k < sweep.axes.size() + metrics; ++k) md += "---|";
  md += "\n";
  for (std::size_t p = 0; p < points.size(); ++p) {
    md += "|";
    for (const std::string& v : points[p].values) md += " " + v + " |";
    for (std::size_t m = 0; m < metrics; ++m) md += " " + interval_text(interval95(table[p][m]), "") + " |";
    md += "\n";
  }

  // Plot data: per axis value (grid: group means; sampled: every point) and the heat map.
  const auto [effects, heat] = plot_data(c, table);

  // One output set: the report files appear together; the point files written during
  // the run are kept in it (they are what --resume reads).
  io::OutputSet set(options.out_dir, options.command_line, sweep_output_rules(sweep));
  set.keep_existing([](const std::string& relative) { return relative.rfind("points/", 0) == 0; });
  set.write("results.csv", csv);
  set.write("results.json", json.dump(1) + "\n");
  if (options.plots) {
    md += "\n## Plots\n\n";
    set.write("plots/effects.csv", effects);
    const bool heat_map = heat.find('\n') + 1 < heat.size();
    if (heat_map) set.write("plots/heat.csv", heat);
    run_plot_script(
        {std::string(CAMSTICK_SOURCE_DIR) + "/experiments/sweep/plot_sweep.py", set.path("plots").string(), sweep.name},
        fmt::format("plots of sweep {} (plot_sweep.py)", sweep.name));
    for (const std::string& m : sweep.metrics) {
      md += fmt::format("- `plots/{}.png`: {} against each axis (95 % error bars)\n", m, m);
      if (heat_map)
        md += fmt::format("- `plots/heat_{}.png`: {} over {} and {}\n", m, m, sweep.axes[0].name, sweep.axes[1].name);
    }
  }
  set.write("summary.md", md);
  set.commit();
  return options.out_dir / "summary.md";
}

}  // namespace camstick::experiments::sweep
