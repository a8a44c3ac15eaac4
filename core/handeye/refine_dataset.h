#pragma once
/// `camstick refine` on a dataset directory: the recording refinement
/// (recording_refinement.h) fed from the dataset's tracking, target observations (with
/// vision/target_in_camera_covariance.csv when present), images and IMU streams, started
/// from and tied to a calibration file, and the refined calibration file it writes: the
/// calibration schema (core/io/calibration_file.h: X_1, X_2, T_W_B, each with its
/// covariance, and the camera time offset with its variance) followed by a `summary`
/// mapping (the prior, what moved, the fit, every count by reason).
#include <filesystem>
#include <optional>
#include <string>

#include "core/fusion/options.h"
#include "core/handeye/recording_refinement.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset.h"

namespace camstick::handeye {

/// The options for `dataset`: `fusion` gives the tracker's error model and the gyro
/// noise (apply_fusion_noise; `fusion_name` names their source), the `calibration: refine:`
/// mapping of the scenario the dataset embeds the rest (defaults without one).
RecordingRefinementOptions dataset_refinement_options(const Dataset& dataset, const fusion::FusionOptions& fusion,
                                                      const std::string& fusion_name);

/// The prior from a calibration file (`name` names it in messages): X_1, X_2 with their
/// covariances and its time offset, if any, as d_0. A file without a covariance needs
/// explicit per-axis sigmas (m, deg) for it; without them, InputError naming the file and
/// the key.
RefinementPrior refinement_prior(const CalibrationFile& calibration, const std::string& name,
                                 std::optional<double> prior_translation_sigma_m = std::nullopt,
                                 std::optional<double> prior_rotation_sigma_deg = std::nullopt);

struct DatasetRefinement {
  RecordingRefinement result;
  RefinementPrior prior;
  long target_observations = 0;  ///< in vision/target_in_camera.tum
  bool observation_covariances = false;  ///< read from vision/target_in_camera_covariance.csv
};

/// Refines. InputError "DATASET: the target is seen in none of ...: nothing to refine from"
/// when there is no target observation; others as refine_from_recording raises them.
DatasetRefinement refine_dataset(const Dataset& dataset, const RefinementPrior& prior,
                                 const RecordingRefinementOptions& options);

/// The refined calibration in the calibration-file schema (`method` free text).
CalibrationFile to_calibration_file(const DatasetRefinement& refinement, const std::string& method);

/// The file's text: io::format_calibration of it and the summary mapping.
std::string format_refined_file(const DatasetRefinement& refinement, const std::string& method);

/// A human-readable summary (several lines) for the terminal.
std::string refinement_summary_text(const DatasetRefinement& refinement);

}  // namespace camstick::handeye
