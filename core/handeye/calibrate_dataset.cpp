#include "core/handeye/calibrate_dataset.h"

#include <yaml-cpp/yaml.h>

#include "core/errors.h"
#include "core/handeye/options.h"

namespace camstick::handeye {

CalibrationOptions dataset_calibration_options(const Dataset& dataset) {
  const std::string source = (dataset.directory / "dataset.yaml").string();
  YAML::Node metadata;
  try {
    metadata = YAML::Load(dataset.metadata_yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML (" + e.what() + ")");
  }
  if (!metadata.IsMap() || !metadata["scenario"] || !metadata["scenario"].IsScalar()) return CalibrationOptions{};
  YAML::Node scenario;
  try {
    scenario = YAML::Load(metadata["scenario"].as<std::string>());
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": key 'scenario' is not valid YAML (" + e.what() + ")");
  }
  if (!scenario.IsMap()) return CalibrationOptions{};
  return read_calibration_options(scenario["calibration"], source + " (embedded scenario)");
}

DatasetCalibration calibrate_dataset(const Dataset& dataset, const CalibrationOptions& options) {
  options.validate();
  DatasetCalibration out;
  out.samples = build_samples(dataset, options.samples);
  out.calibration = calibrate(out.samples.samples, options);
  out.agreement = camera_agreement(dataset.controller_1, dataset.controller_2, out.calibration.X(1),
                                   out.calibration.X(2), options.samples.max_tracking_gap_s);
  return out;
}

}  // namespace camstick::handeye
