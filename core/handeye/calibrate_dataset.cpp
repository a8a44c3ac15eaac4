#include "core/handeye/calibrate_dataset.h"

#include "core/errors.h"
#include "core/handeye/options.h"

namespace camstick::handeye {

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
