#pragma once
/// The calibration of one dataset directory, as `camstick calibrate` runs it: samples at
/// the image stamps, the paper's procedure and the joint refinement, and the agreement
/// of the two controllers' camera poses over the whole tracking stream. Works on any
/// dataset (simulated or recorded); when the dataset holds its scenario (dataset.yaml's
/// `scenario:` text, as the simulator writes it), that scenario's `calibration:` section
/// gives the default options.
#include <optional>

#include "core/handeye/camera_agreement.h"
#include "core/handeye/procedure.h"
#include "core/handeye/sample.h"
#include "core/io/dataset.h"

namespace camstick::handeye {

struct DatasetCalibration {
  SampleSet samples;
  HandEyeCalibration calibration;
  CameraAgreement agreement;  ///< with the final X_1, X_2 over the measured tracking
};

/// The options of the `calibration:` section of the scenario embedded in dataset.yaml,
/// or the defaults when there is none (InputError naming dataset.yaml on a bad section).
CalibrationOptions dataset_calibration_options(const Dataset& dataset);

/// Calibrates the dataset (InputError / DegenerateInputError as the steps raise them).
DatasetCalibration calibrate_dataset(const Dataset& dataset, const CalibrationOptions& options);

}  // namespace camstick::handeye
