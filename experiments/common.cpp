#include "experiments/common.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/io/relative_path.h"
#include "core/units.h"
#include "experiments/figures.h"
#include "experiments/run_cache.h"
#include "sim/noise.h"
#include "sim/scenario_overrides.h"

namespace camstick::experiments {

sim::Scenario load_scenario_for(const ReproduceOptions& options, const std::string& file_name) {
  sim::Scenario scenario = sim::load_scenario((options.scenario_dir / file_name).string(), options.overrides);
  if (options.seed) scenario.seed = *options.seed;
  if (options.max_datasets > 0 && scenario.dataset_count > options.max_datasets) {
    scenario.dataset_count = options.max_datasets;
    scenario.durations_s.resize(options.max_datasets);
  }
  if (options.max_duration_s > 0.0) {
    for (double& d : scenario.durations_s) d = std::min(d, options.max_duration_s);
  }
  return scenario;
}

std::string scenario_options_key(const ReproduceOptions& options) {
  std::string key =
      fmt::format("{}|{}|{}|{}", options.scenario_dir.string(), options.seed ? std::to_string(*options.seed) : "-",
                  options.max_duration_s, options.max_datasets);
  for (const config::Override& o : options.overrides) key += "|" + o.key + "=" + o.value;
  return key;
}

std::shared_ptr<const sim::SimulatedDataset> default_dataset(const ReproduceOptions& options,
                                                             const std::string& file_name, int index) {
  const auto make = [&] { return sim::simulate(load_scenario_for(options, file_name), index); };
  if (!options.cache) return std::make_shared<const sim::SimulatedDataset>(make());
  return options.cache->datasets.get(fmt::format("{}|{}|{}", scenario_options_key(options), file_name, index), make);
}

void progress(const ReproduceOptions& options, const std::string& id, const std::string& message) {
  if (options.progress) std::fprintf(stderr, "[%s] %s\n", id.c_str(), message.c_str());
}

std::string source_relative_path(const std::string& file) { return io::relative_if_below(file, CAMSTICK_SOURCE_DIR); }

std::string fixed(double value, int decimals) { return fmt::format("{:.{}f}", value, decimals); }

std::string Cited::operator()(const std::string& key, double value, int decimals) {
  json_[key] = value;
  return fixed(value, decimals);
}

std::string Cited::count(const std::string& key, long value) {
  json_[key] = value;
  return std::to_string(value);
}

std::string compared(double a, double b, int decimals, const std::string& less, const std::string& more) {
  if (fixed(a, decimals) == fixed(b, decimals)) return "equal to";
  return a < b ? less : more;
}

ScenarioFacts scenario_facts(const sim::Scenario& scenario) {
  ScenarioFacts facts{scenario.file,
                      scenario.name,
                      scenario.seed,
                      scenario.dataset_count,
                      scenario.durations_s,
                      scenario.rates.tracking_hz,
                      scenario.rates.camera_hz,
                      scenario.camera.width_px,
                      scenario.camera.height_px,
                      scenario.tracker_noise.kind,
                      std::nullopt,
                      std::nullopt};
  if (const auto noise = sim::make_tracker_noise(scenario)->gaussian()) {
    facts.tracker_noise_sigma_m = noise->translation_sigma_m;
    facts.tracker_noise_sigma_rad = noise->rotation_sigma_rad;
  }
  return facts;
}

nlohmann::json scenario_json(const ScenarioFacts& scenario) {
  nlohmann::json j{{"name", scenario.name},
                   {"seed", scenario.seed},
                   {"dataset_count", scenario.dataset_count},
                   {"durations_s", scenario.durations_s},
                   {"tracking_hz", scenario.tracking_hz},
                   {"camera_hz", scenario.camera_hz},
                   {"image_width_px", scenario.image_width_px},
                   {"image_height_px", scenario.image_height_px}};
  if (scenario.tracker_noise_sigma_m && scenario.tracker_noise_sigma_rad) {
    j["tracker_noise_mm"] = *scenario.tracker_noise_sigma_m * units::kMmPerM;
    j["tracker_noise_deg"] = *scenario.tracker_noise_sigma_rad * units::kDegPerRad;
  }
  return j;
}

TimeSeries deviation_series(const std::string& label, const std::vector<double>& t_s, const std::vector<double>& values,
                            double scale) {
  TimeSeries series{label, t_s, {}};
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= std::max<size_t>(1, values.size());
  series.values.reserve(values.size());
  for (double v : values) series.values.push_back((v - mean) * scale);
  return series;
}

std::string plot_deviation_over_time(const std::filesystem::path& out_dir, const std::string& png_name,
                                     const std::string& title, const std::vector<TimeSeries>& series) {
  std::string text = "series,t_s,value\n";
  for (size_t k = 0; k < series.size(); ++k) {
    for (size_t i = 0; i < series[k].t_s.size(); ++i) {
      fmt::format_to(std::back_inserter(text), "{},{:.6f},{:.9g}\n", k, series[k].t_s[i], series[k].values[i]);
    }
  }
  std::vector<std::string> arguments = {title};
  for (const TimeSeries& s : series) arguments.push_back(s.label);
  return draw_figure(out_dir, png_name, text, "deviation_over_time.py", arguments);
}

}  // namespace camstick::experiments
