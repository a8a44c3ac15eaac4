#pragma once
/// U1, the paper's underwater datasets (Sec. 6.1, Fig. 10), as a run step and a report
/// step. The run step simulates a lawn-mower survey and a free 3D scan and scores the
/// pose per image that the causal filter and the offline smoother over it deliver (perfect
/// hand-eye; with the IMUs when the scenario has them) against the simulator's truth; the
/// report step tabulates them.
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"

namespace camstick::experiments {

/// One underwater dataset of U1: its scenario name, images and duration (s), and the
/// per-image error of the causal filter and of the RTS smoother over it against the truth
/// (mean and max translation in mm, mean rotation in deg), with the images either gave no
/// valid pose for. The filter is the best one the scenario's sensors allow: imu-eskf when
/// the scenario has IMUs (its `imu:` section), else eskf.
struct UnderwaterRow {
  int id = 0;  ///< from 1
  std::string scenario;
  std::string filter, smoother;  ///< "eskf" and "rts-eskf", or "imu-eskf" and "rts-imu-eskf"
  long images = 0;
  double duration_s = 0;
  double causal_mean_mm = 0, causal_max_mm = 0, causal_mean_deg = 0;
  double smoother_mean_mm = 0, smoother_max_mm = 0, smoother_mean_deg = 0;
  long invalid_images = 0;  ///< of the filter plus of the smoother
};

/// What U1 measured: the facts of paper_square.yaml (whose fusion parameters and tracker
/// it uses), the underwater scenario files, one row per dataset and the trajectory figures
/// written (relative to the output directory).
struct UnderwaterResult {
  ScenarioFacts square;
  std::vector<std::string> scenario_files;
  std::vector<UnderwaterRow> datasets;
  std::vector<std::string> figures;
};

UnderwaterResult run_underwater(const ReproduceOptions& options);

/// U1's JSON and Markdown from `result` alone.
ExperimentResult report_underwater(const UnderwaterResult& result);

}  // namespace camstick::experiments
