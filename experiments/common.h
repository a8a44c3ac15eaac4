#pragma once
/// Shared pieces of the experiments: loading a default scenario under the reproduce
/// options, progress lines, number formatting for the Markdown tables, and the
/// deviation-over-time figure of the paper (value over time with a 1-sigma band).
#include <filesystem>
#include <memory>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "sim/scenario.h"
#include "sim/simulator.h"

namespace camstick::experiments {

/// Loads options.scenario_dir / file_name and applies the options: seed override,
/// max_duration_s (shortens every dataset) and max_datasets.
sim::Scenario load_scenario_for(const ReproduceOptions& options, const std::string& file_name);

/// The options that change what load_scenario_for loads (scenario directory, seed,
/// max_duration_s, max_datasets, --set overrides) as text: part of every cache key, so an
/// experiment that runs with modified options never gets another's dataset.
std::string scenario_options_key(const ReproduceOptions& options);

/// Dataset `index` of the default scenario `file_name` as load_scenario_for loads it,
/// with its IMU streams: simulated once per reproduce run and shared by every experiment
/// that reads it unmodified (options.cache), or simulated here when there is no cache.
std::shared_ptr<const sim::SimulatedDataset> default_dataset(const ReproduceOptions& options,
                                                            const std::string& file_name, int index);

/// One progress line on stderr ("[E1] dataset 2/5 ..."), when options.progress.
void progress(const ReproduceOptions& options, const std::string& id, const std::string& message);

/// `file` relative to the source tree when it lies inside it ("scenarios/paper_square.yaml"),
/// else as given: what reports name, so that they do not name the machine they ran on.
std::string source_relative_path(const std::string& file);

/// Fixed-point text of a number for the tables ("1.29").
std::string fixed(double value, int decimals = 2);

/// Formats a number for a sentence of the report and records it in the result under
/// json[key], so that every number of the prose is in the JSON (the number check).
class Cited {
 public:
  explicit Cited(nlohmann::json& json) : json_(json) {}
  /// fixed(value, decimals), recorded as json[key] = value.
  std::string operator()(const std::string& key, double value, int decimals = 2);
  /// The same for a count.
  std::string count(const std::string& key, long value);

 private:
  nlohmann::json& json_;
};

/// The word for how `a` compares with `b` at the printed precision (`decimals`):
/// `less` when a < b, `more` when a > b, "equal to" when they print the same.
std::string compared(double a, double b, int decimals, const std::string& less = "below",
                     const std::string& more = "above");

/// The facts of a loaded scenario that a report step cites, so that a report needs no
/// scenario file: its path and name, seed, dataset count and durations (s), the tracking
/// and image rates (Hz), the image size (px) and the tracker noise model's kind with its
/// per-axis sigmas (m, rad) when it is Gaussian.
struct ScenarioFacts {
  std::string file;  ///< path it was loaded from
  std::string name;
  std::uint64_t seed = 0;
  int dataset_count = 0;
  std::vector<double> durations_s;  ///< one per dataset (s)
  double tracking_hz = 0.0, camera_hz = 0.0;
  int image_width_px = 0, image_height_px = 0;
  std::string tracker_noise_kind;  ///< `tracker_noise:` profile or type
  std::optional<double> tracker_noise_sigma_m, tracker_noise_sigma_rad;  ///< per axis, when Gaussian
};

/// The facts of `scenario` (as loaded, with the reproduce options applied).
ScenarioFacts scenario_facts(const sim::Scenario& scenario);

/// The scenario's parameters the reports cite: name, seed, dataset count, durations,
/// rates, and the tracker noise per axis (mm, deg) when it is Gaussian.
nlohmann::json scenario_json(const ScenarioFacts& scenario);

/// One curve of a deviation-over-time figure.
struct TimeSeries {
  std::string label;           ///< e.g. "distance deviation [mm]"
  std::vector<double> t_s;     ///< time (s)
  std::vector<double> values;  ///< deviation from the mean, in the unit of the label
};

/// The series (values - mean(values)) * scale over t_s: a deviation from the mean in
/// report units (scale units::kMmPerM or units::kDegPerRad), as the deviation-over-time figures draw it.
TimeSeries deviation_series(const std::string& label, const std::vector<double>& t_s,
                            const std::vector<double>& values, double scale);

/// Writes `out_dir/png_name` with one panel per series: the values over time, a gray
/// 1-sigma band (sample std of the values) and a zero line, like the paper's figures.
/// The data goes to `out_dir/<png stem>.csv` beside it; the plot is drawn by
/// experiments/plots/deviation_over_time.py with /usr/bin/python3 (matplotlib). Throws
/// std::runtime_error when the plot fails. Returns png_name.
std::string plot_deviation_over_time(const std::filesystem::path& out_dir, const std::string& png_name,
                                     const std::string& title, const std::vector<TimeSeries>& series);

}  // namespace camstick::experiments
