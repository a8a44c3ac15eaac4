#pragma once
// The set-up the live-fusion tests share: the node's configuration for a filter with a
// scenario's fusion section, the simulation's true calibration, and `camstick fuse`'s
// answers on the same dataset, the reference the live answers must equal.
#include <string>

#include "core/fusion/dataset_fusion.h"
#include "core/io/calibration_file.h"
#include "drivers/live/node_config.h"
#include "sim/scenario.h"
#include "sim/simulator.h"

namespace camstick::drivers::testing {

struct LiveFusionCase {
  NodeConfig config;              ///< `filter`, the scenario's `fusion:` and 500 past states for late images
  CalibrationFile calibration;    ///< the simulation's true T_H1_C, T_H2_C
  fusion::DatasetFusion offline;  ///< fuse_dataset on `dataset` with both
};

LiveFusionCase live_fusion_case(const sim::Scenario& scenario, const sim::SimulatedDataset& simulated,
                                const Dataset& dataset, const std::string& filter);

}  // namespace camstick::drivers::testing
