#include "experiments/regress/regress_baseline.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/io/atomic_file.h"

namespace camstick::experiments::regress {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kStandardErrors = 3.0;
constexpr double kRelativeFloor = 0.01;
constexpr double kSpeedTolerance = 0.15;  // regress_baseline.h says why

}  // namespace

Baseline read_baseline(const std::string& path) {
  const std::string text = io::read_file(path);
  Json json;
  try {
    json = Json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON ({}) (expected a baseline written by camstick regress --update)",
                                 path, e.what()));
  }
  const std::string schema = json.is_object() && json.contains("schema") && json["schema"].is_string()
                                 ? json["schema"].get<std::string>()
                                 : "none";
  if (schema != kBaselineSchema) {
    throw InputError(
        fmt::format("{}: key 'schema' is '{}' (expected '{}'; write a new baseline with camstick regress "
                    "--update)",
                    path, schema, kBaselineSchema));
  }
  Baseline b;
  try {
    b.commit = json.value("commit", "");
    b.command = json.value("command", "");
    b.accuracy.seeds = json.at("seeds").get<int>();
    for (const auto& [name, q] : json.at("accuracy").items()) {
      Quantity quantity;
      quantity.unit = q.at("unit").get<std::string>();
      quantity.mean = q.at("mean").get<double>();
      quantity.std = q.at("std").get<double>();
      quantity.values = q.at("values").get<std::vector<double>>();
      b.accuracy.quantities[name] = quantity;
    }
    if (json.contains("speed")) {
      SpeedResult s;
      s.reference = json["speed"].at("reference").get<std::string>();
      for (const auto& [name, r] : json["speed"].at("ratios").items()) s.ratio[name] = r.get<double>();
      b.speed = s;
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed baseline ({}) (expected schema {})", path, e.what(), kBaselineSchema));
  }
  return b;
}

void write_baseline(const std::string& path, const Baseline& b) {
  Json json;
  json["schema"] = kBaselineSchema;
  json["commit"] = b.commit;
  json["command"] = b.command;
  json["seeds"] = b.accuracy.seeds;
  Json accuracy = Json::object();
  for (const auto& [name, q] : b.accuracy.quantities) {
    accuracy[name] = {{"unit", q.unit}, {"mean", q.mean}, {"std", q.std}, {"values", q.values}};
  }
  json["accuracy"] = accuracy;
  if (b.speed) {
    Json ratios = Json::object();
    for (const auto& [name, r] : b.speed->ratio) ratios[name] = r;
    json["speed"] = {{"reference", b.speed->reference}, {"ratios", ratios}};
  }
  io::write_file_atomically(path, json.dump(2) + "\n");
}

Comparison compare(const Baseline& baseline, const AccuracyResult& accuracy, const std::optional<SpeedResult>& speed) {
  Comparison c;
  const auto add = [&](Row row) {
    if (row.verdict == "REGRESSION") ++c.regressions;
    c.rows.push_back(std::move(row));
  };
  for (const auto& [name, now] : accuracy.quantities) {
    Row row{name, now.unit, "-", fmt::format("{:.4g}", now.mean), "-", "new"};
    const auto found = baseline.accuracy.quantities.find(name);
    if (found != baseline.accuracy.quantities.end()) {
      const Quantity& base = found->second;
      const double n = static_cast<double>(std::max<std::size_t>(2, base.values.size()));
      const double tolerance =
          std::max(kStandardErrors * base.std * std::sqrt(2.0 / n), kRelativeFloor * std::abs(base.mean));
      const double change = now.mean - base.mean;
      row.baseline = fmt::format("{:.4g} +- {:.2g}", base.mean, base.std);
      row.change = fmt::format("{:+.2f} %  (tol {:.2g})", base.mean != 0 ? 100.0 * change / base.mean : 0.0, tolerance);
      row.verdict = !std::isfinite(now.mean) ? "REGRESSION"
                    : change > tolerance     ? "REGRESSION"
                    : change < -tolerance    ? "improved"
                                             : "ok";
    }
    add(row);
  }
  for (const auto& [name, base] : baseline.accuracy.quantities) {
    if (!accuracy.quantities.count(name)) add({name, base.unit, fmt::format("{:.4g}", base.mean), "-", "-", "missing"});
  }
  if (speed) {
    for (const auto& [name, ratio] : speed->ratio) {
      Row row{"speed " + name, "x ref", "-", fmt::format("{:.4g}", ratio), "-", "new"};
      if (baseline.speed && baseline.speed->ratio.count(name)) {
        const double base = baseline.speed->ratio.at(name);
        row.baseline = fmt::format("{:.4g}", base);
        row.change = fmt::format("{:+.1f} %  (tol {:.0f} %)", 100.0 * (ratio / base - 1.0), 100.0 * kSpeedTolerance);
        row.verdict = ratio > base * (1.0 + kSpeedTolerance)   ? "REGRESSION"
                      : ratio < base / (1.0 + kSpeedTolerance) ? "improved"
                                                               : "ok";
      }
      add(row);
    }
  }
  return c;
}

std::string format_table(const Comparison& c) {
  std::size_t w[5] = {8, 4, 8, 3, 6};
  for (const Row& r : c.rows) {
    w[0] = std::max(w[0], r.name.size());
    w[1] = std::max(w[1], r.unit.size());
    w[2] = std::max(w[2], r.baseline.size());
    w[3] = std::max(w[3], r.now.size());
    w[4] = std::max(w[4], r.change.size());
  }
  std::string out = fmt::format("{:<{}}  {:<{}}  {:>{}}  {:>{}}  {:<{}}  {}\n", "quantity", w[0], "unit", w[1],
                                "baseline", w[2], "now", w[3], "change", w[4], "verdict");
  for (const Row& r : c.rows) {
    out += fmt::format("{:<{}}  {:<{}}  {:>{}}  {:>{}}  {:<{}}  {}\n", r.name, w[0], r.unit, w[1], r.baseline, w[2],
                       r.now, w[3], r.change, w[4], r.verdict);
  }
  return out;
}

}  // namespace camstick::experiments::regress
