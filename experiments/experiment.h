#pragma once
/// The named experiments that `camstick reproduce` runs (the paper's E1..E6 and the
/// ablations). Each is a run step that returns a plain struct of numbers (declared in the
/// experiment's header) and a report step that turns that struct alone into the section's
/// JSON and Markdown; it registers both with CAMSTICK_REGISTER_RUN_AND_REPORT. reproduce runs
/// them in id order and assembles paper_sim.md / paper_sim.json as docs/architecture.md states:
/// each experiment's JSON object holds "datasets" (one object per dataset, "id" from 1,
/// keys in snake case with a unit suffix) and "paper" (the paper's values, same keys).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/config/overrides.h"

namespace camstick::experiments {

class RunCache;  // experiments/run_cache.h

struct ReproduceOptions {
  std::filesystem::path scenario_dir = "scenarios";  ///< where the default scenarios live
  std::filesystem::path out_dir = "results";         ///< report, JSON, figures
  std::optional<std::uint64_t> seed;                 ///< overrides every scenario's seed when set
  std::set<std::string> only;                        ///< experiment ids to run; empty = all
  /// Shortens every dataset to at most this many seconds (0 = as in the scenario); for
  /// tests and quick looks, never for the committed results.
  double max_duration_s = 0.0;
  int max_datasets = 0;                     ///< at most this many datasets per scenario (0 = all)
  bool figures = true;                      ///< write PNG figures (needs /usr/bin/python3 with matplotlib)
  bool progress = true;                     ///< progress lines on stderr
  std::string command_line;                 ///< the command that started the run, for the report
  std::vector<config::Override> overrides;  ///< --set: applied to every scenario before it is read
  /// Experiments, and the datasets inside an experiment, run in parallel on this many
  /// threads each (0: the cores); same bytes for any.
  int jobs = 0;
  /// Set by reproduce(): the datasets and tables its experiments share (run_cache.h).
  /// Null when an experiment runs on its own: it then makes everything itself.
  std::shared_ptr<RunCache> cache;
};

struct ExperimentResult {
  std::string id;                      ///< "E1"
  std::string title;                   ///< one line
  nlohmann::json json;                 ///< {"datasets": [...], "paper": {...}, ...}
  std::string markdown;                ///< the experiment's section of paper_sim.md
  std::vector<std::string> scenarios;  ///< scenario files used
  std::vector<std::string> figures;    ///< PNG files written (relative to out_dir)
};

using ExperimentFunction = std::function<ExperimentResult(const ReproduceOptions&)>;

struct ExperimentEntry {
  std::string id;
  std::string title;
  ExperimentFunction run;
};

/// Experiment ids in the paper's reading order: by letter, then by number, then by suffix
/// (E1, E2, E2R, ..., E9, E10, U1, V1), not as text (which puts E10 after E1).
struct ExperimentIdOrder {
  bool operator()(const std::string& a, const std::string& b) const;
};
using ExperimentRegistry = std::map<std::string, ExperimentEntry, ExperimentIdOrder>;

/// All registered experiments, by id in ExperimentIdOrder.
const ExperimentRegistry& registered_experiments();

struct ExperimentRegistrar {
  ExperimentRegistrar(const std::string& id, const std::string& title, ExperimentFunction run);
};

/// Registers an experiment made of a run step, `XResult run(const ReproduceOptions&)`,
/// which simulates and computes, and a report step, `ExperimentResult report(const XResult&)`,
/// which turns the numbers into the section's JSON and Markdown: it runs report(run(options)).
#define CAMSTICK_REGISTER_RUN_AND_REPORT(id, title, run, report)                       \
  static const ::camstick::experiments::ExperimentRegistrar camstick_experiment_##run( \
      id, title, [](const ::camstick::experiments::ReproduceOptions& options) { return report(run(options)); })

}  // namespace camstick::experiments
