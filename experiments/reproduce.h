#pragma once
/// `camstick reproduce`: runs the registered experiments (all, or options.only) in id
/// order and writes options.out_dir/paper_sim.md (tables, ours beside the paper's),
/// paper_sim.json (the same numbers; top level: commit, command, seed, scenarios, and
/// one object per experiment id) and the figures.
#include "experiments/experiment.h"

namespace camstick::experiments {

struct ReproduceSummary {
  std::vector<ExperimentResult> results;
  std::filesystem::path markdown_path, json_path;
};

/// Runs the experiments; InputError for an unknown id in options.only.
ReproduceSummary reproduce(const ReproduceOptions& options);

}  // namespace camstick::experiments
