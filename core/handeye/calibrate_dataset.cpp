#include "core/handeye/calibrate_dataset.h"

#include "core/errors.h"
#include "core/handeye/options.h"

namespace camstick::handeye {

CalibrationOptions dataset_calibration_options(const Dataset& dataset) {
  // The embedded scenario was parsed (with dataset.yaml's lines) when the dataset loaded.
  const auto& scenario = dataset.metadata.scenario;
  if (!scenario || !scenario->section("calibration")) return CalibrationOptions{};
  return read_calibration_options(scenario->section("calibration"), scenario->source);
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
