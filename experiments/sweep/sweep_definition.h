#pragma once
/// A sweep file (YAML, read strictly): a base scenario, fixed overrides, axes over dotted
/// scenario keys, how points are drawn from the axes, seeds per point, the pipeline run at
/// each point and the metrics collected. A point is a function of (base scenario + its
/// overrides, seed, code): see docs/architecture.md.
///
/// ```yaml
/// name: handeye_sets
/// question: Is the paper's 20 x 50 a good choice?
/// scenario: ../paper_handeye.yaml          # relative to the sweep file
/// set: {datasets.count: 1}                  # fixed overrides of every point (optional)
/// seed: 1                                   # the sweep's seed (sampling and run seeds)
/// seeds: 3                                  # runs per point
/// seed_mode: common                         # common (default) | per_point
/// pipeline: {vision: oracle, calibrate: true, fuse: false, filter: eskf,
///            fuse_calibration: truth, controllers: 2}
/// axes:
///   - {key: calibration.set_count, values: [5, 10, 20]}              # a list
///   - {name: noise_scale, scale: [tracker_noise.translation_sigma_m], # multiplies base values
///      log_range: {from: 0.5, to: 2, count: 3}}                      # or range: {from, to, count}
///   - {name: separation_m, keys: [stick.T_S_H1.t.1, stick.T_S_H2.t.1], factors: [0.5, -0.5],
///      values: [0.3, 0.526]}                                         # one value, several keys
///   - {key: pipeline.filter, values: [eskf, paper-ukf]}              # a pipeline setting
/// sampling: grid                      # grid (default) | {random: N} | {latin_hypercube: N}
/// metrics: [handeye_combined_mm, handeye_joint_mm]
/// findings:                           # sentences of the summary, computed from the numbers
///   - {kind: threshold, metric: handeye_joint_mm, below: 0.3, cost: [calibration.set_count, calibration.set_size]}
///     where: {noise_scale: 1}        # optional: only the points with these axis values
///   - {kind: reference, metric: handeye_combined_mm, at: {calibration.set_count: 20, calibration.set_size: 50}}
///   - {kind: best, metric: handeye_joint_mm}
/// ```
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/overrides.h"

namespace camstick::experiments::sweep {

/// How an axis' value reaches the scenario.
enum class AxisMode {
  kSet,    ///< each key gets value * factor (or the value itself when not a number)
  kScale,  ///< each key's base value (a number or a list of numbers) is multiplied by the value
};

struct Axis {
  std::string name;  ///< column name (defaults to the only key)
  AxisMode mode = AxisMode::kSet;
  std::vector<std::string> keys;   ///< dotted scenario keys, or pipeline.<setting>
  std::vector<double> factors;     ///< one per key (kSet with numbers); 1 by default
  std::vector<YAML::Node> values;  ///< the axis' values (scalars), in order
  bool numeric = true;             ///< every value is a number
  bool continuous = false;         ///< from a range: random sampling draws inside [lo, hi]
  bool logarithmic = false;        ///< log_range: random sampling is log-uniform
  double lo = 0.0, hi = 0.0;       ///< the range's ends (continuous axes)
  std::string where;               ///< "FILE:LINE: axis 'name'" for messages
};

enum class Sampling { kGrid, kRandom, kLatinHypercube };

/// The pipeline of a point; every field can also be an axis (key pipeline.<field>).
struct Pipeline {
  std::string vision = "oracle";           ///< oracle (the scenario's T_C_B noise) | rendered (render + detect)
  bool calibrate = false;                  ///< hand-eye calibration (core/handeye) and its errors
  bool fuse = false;                       ///< fusion (core/fusion) and its errors
  std::string filter = "eskf";             ///< filter name (core/fusion/filter_registry.h)
  std::string fuse_calibration = "truth";  ///< truth | estimated (the joint refinement's X_1, X_2)
  int controllers = 2;                     ///< 1: only controller 1's samples reach the filter; 2: both
};

struct Finding {
  std::string kind;  ///< best | threshold | reference
  std::string metric;
  double below = 0.0;                                      ///< threshold: the target value of the metric
  std::vector<std::string> cost;                           ///< threshold: axes whose product is the cost to minimise
  std::vector<std::pair<std::string, std::string>> at;     ///< reference: axis values compared
  std::vector<std::pair<std::string, std::string>> where;  ///< only points with these axis values
};

struct SweepDefinition {
  std::string file;  ///< the sweep file
  std::string text;  ///< its text (the fingerprint of every point)
  std::string name, question;
  std::filesystem::path scenario;       ///< base scenario path
  std::vector<config::Override> fixed;  ///< `set:` overrides
  std::uint64_t seed = 1;
  int seeds = 1;
  bool common_seeds = true;  ///< seed_mode common: run s of every point uses the same seed
  Pipeline pipeline;
  std::vector<Axis> axes;
  Sampling sampling = Sampling::kGrid;
  int sample_count = 0;  ///< random / latin_hypercube
  std::vector<std::string> metrics;
  std::vector<Finding> findings;
};

/// Reads and validates a sweep file: the base scenario with the fixed overrides and every
/// axis value must load through the strict scenario reader, each metric must exist and be
/// produced by the pipeline (InputError naming the key otherwise).
SweepDefinition read_sweep(const std::string& path);

/// Sets pipeline field `field` (the part after "pipeline.") from a YAML scalar (InputError
/// naming `where` for an unknown field or a bad value).
void set_pipeline_field(Pipeline& pipeline, const std::string& field, const YAML::Node& value,
                        const std::string& where);

}  // namespace camstick::experiments::sweep
