#pragma once
/// `camstick reproduce`: runs the registered experiments (all, or options.only) in id
/// order and writes options.out_dir/paper_sim.md (tables, ours beside the paper's),
/// paper_sim.json (the same numbers; top level: commit, command, seed, scenarios, and
/// one object per experiment id) and the figures.
#include <set>
#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace camstick::experiments {

struct ReproduceSummary {
  std::vector<ExperimentResult> results;
  std::filesystem::path markdown_path, json_path;
};

/// Runs the experiments; InputError for an unknown id in options.only.
ReproduceSummary reproduce(const ReproduceOptions& options);

/// Every registered experiment id but those in `skip` (for `reproduce --skip`, e.g. all
/// but the rendered E2R); InputError for an unknown id in `skip` or when none is left.
std::set<std::string> all_but(const std::vector<std::string>& skip);

}  // namespace camstick::experiments
