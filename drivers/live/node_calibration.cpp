#include "drivers/live/node_calibration.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/errors.h"

namespace camstick::drivers {

NodeCalibration load_node_calibration(const NodeConfig& config, const std::string& source) {
  NodeCalibration out;
  if (config.calibration.empty()) {
    out.problem = "no calibration file (parameter 'calibration'): not fusing";
    return out;
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(config.calibration, error)) {
    throw InputError(
        fmt::format("{}: calibration: {} is not a file (expected the handeye.yaml camstick calibrate "
                    "writes; leave the key out to run without fusing)",
                    source, config.calibration));
  }
  out.calibration = io::read_calibration(config.calibration);  // malformed: InputError naming the file
  return out;
}

}  // namespace camstick::drivers
