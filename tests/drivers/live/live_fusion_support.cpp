#include "tests/drivers/live/live_fusion_support.h"

#include "core/fusion/fusion_yaml.h"

namespace camstick::drivers::testing {

LiveFusionCase live_fusion_case(const sim::Scenario& scenario, const sim::SimulatedDataset& simulated,
                                const Dataset& dataset, const std::string& filter) {
  LiveFusionCase c;
  c.config.filter = filter;
  c.config.fusion = scenario.fusion_options;
  c.config.fusion.history_size = 500;
  c.calibration.T_H1_C = simulated.T_H1_C;
  c.calibration.T_H2_C = simulated.T_H2_C;
  c.offline = fusion::fuse_dataset(dataset, c.calibration, c.config.fusion, filter, false);
  return c;
}

}  // namespace camstick::drivers::testing
