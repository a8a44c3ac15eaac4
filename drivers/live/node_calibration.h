#pragma once
/// The hand-eye calibration a live node (ROS 1 or ROS 2) fuses with, from its config's
/// `calibration` key. No key: the node runs, fuses nothing and says why in its
/// diagnostics (a recording session without a calibration yet). A path that does not
/// exist or does not parse is bad input: InputError at start (exit 2), never a node that
/// runs on "not fusing" because of a typo.
#include <optional>
#include <string>

#include "core/io/calibration_file.h"
#include "drivers/live/node_config.h"

namespace camstick::drivers {

struct NodeCalibration {
  std::optional<CalibrationFile> calibration;  ///< none when the config names no file
  std::string problem;                         ///< why the node does not fuse; empty when it does
};

/// Reads config.calibration; `source` names where the key came from, for the error.
NodeCalibration load_node_calibration(const NodeConfig& config, const std::string& source);

}  // namespace camstick::drivers
