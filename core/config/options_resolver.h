#pragma once
/// The options a command on a dataset runs with, resolved in one place for every section it
/// reads (`fusion:` for fuse and evaluate, `calibration:` for calibrate and evaluate):
/// 1. the section of the file the command names (`--fusion FILE`, `--scenario FILE`; the
///    file must hold it),
/// 2. else the section of the scenario the dataset embeds (a simulated dataset.yaml),
/// 3. else the built-in defaults;
/// then the command's `--set` overrides of that section (every key below it). The result
/// says where the options came from, in one set of labels:
///   "FILE" | "DATASET/dataset.yaml (embedded scenario)" | "built-in defaults",
/// each followed by " --set key=value" per override.
/// A scenario file outside a dataset (the experiments, the HIL) is read once by the
/// scenario's reader (sim/scenario.h: Scenario::fusion_options, calibration_options).
#include <string>
#include <vector>

#include "core/config/overrides.h"
#include "core/fusion/options.h"
#include "core/handeye/procedure.h"
#include "core/io/dataset.h"

namespace camstick::config {

/// What the command line asks for.
struct OptionsRequest {
  std::string file;                 ///< the file named on the command line; empty: none
  std::vector<Override> overrides;  ///< --set, every key below the section
};

template <class Options>
struct ResolvedOptions {
  Options options;
  std::string source;  ///< where they came from (the labels above)
};

/// The `fusion:` options of a command on `dataset`.
ResolvedOptions<fusion::FusionOptions> resolve_fusion_options(const OptionsRequest& request, const Dataset& dataset);

/// The `calibration:` options of a command on `dataset`.
ResolvedOptions<handeye::CalibrationOptions> resolve_calibration_options(const OptionsRequest& request,
                                                                         const Dataset& dataset);

}  // namespace camstick::config
