#pragma once
/// The calibration of one dataset directory, as `camstick calibrate` runs it: samples at
/// the image stamps, the paper's procedure and the joint refinement, and the agreement
/// of the two controllers' camera poses over the whole tracking stream. Works on any
/// dataset (simulated or recorded); its options come from core/config/options_resolver.h
/// (the dataset's embedded scenario gives the defaults of a simulated one).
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

/// Calibrates the dataset (InputError / DegenerateInputError as the steps raise them).
DatasetCalibration calibrate_dataset(const Dataset& dataset, const CalibrationOptions& options);

}  // namespace camstick::handeye
