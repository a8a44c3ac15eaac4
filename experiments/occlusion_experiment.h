#pragma once
/// E7, occlusion of the physical tracker (issue 10), as a run step and a report step. The
/// run step simulates dataset 1 of lighthouse_square.yaml under several base-station
/// layouts (the scenario's own, the paper's rule broken by putting both stations behind
/// the operator, a diagonal pair, a single station) and measures, per controller, how
/// often and how long its tracker delivers no valid pose along the square; and it maps,
/// over a grid of stick positions across the tank (the square's height and attitude,
/// the operator walking with the stick), how many stations see at least the solver's
/// minimum number of diodes of the worse-seen controller. The report step writes the
/// table, the sentences and the maps.
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"
#include "experiments/figures.h"

namespace camstick::experiments {

/// One controller under one layout: the share of its tracking stamps (after its first
/// fix) without a valid pose (%), the outages (maximal runs of such stamps): count,
/// longest and mean (s).
struct ControllerOutages {
  double lost_percent = 0;
  long outages = 0;
  double longest_s = 0, mean_s = 0;
};

/// One layout: its name and stations (positions in W, m), what each controller lost, the
/// share of stamps with both lost (%), and the map: per grid cell the diodes of the
/// worse-seen controller in view of the stations (summed over stations), with the share
/// of cells where every station, or none, sees >= min_diodes diodes of both controllers. `refused` holds
/// the simulator's message when the layout is not usable (a station that sees nothing).
struct LayoutOutcome {
  std::string name;
  std::vector<Eigen::Vector3d> stations_W;
  ControllerOutages controller[2];
  double both_lost_percent = 0;
  std::vector<MapCell> map;
  double map_full_coverage_percent = 0;  ///< cells where every station sees both controllers
  double map_blind_percent = 0;          ///< cells where no station does
  double map_min_diodes = 0, map_mean_diodes = 0;  ///< diodes of the worse controller in view, over the map
  std::string refused;
};

struct OcclusionResult {
  std::string scenario_file;
  double duration_s = 0;
  double tracking_hz = 0;
  int min_diodes = 0;
  double grid_step_m = 0;
  std::vector<LayoutOutcome> layouts;
  std::vector<std::string> figures;  ///< relative to the output directory
};

OcclusionResult run_occlusion(const ReproduceOptions& options);

/// E7's JSON and Markdown from `result` alone.
ExperimentResult report_occlusion(const OcclusionResult& result);

}  // namespace camstick::experiments
